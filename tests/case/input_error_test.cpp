// InputError formats the one-line message the app prints.
#include "case/input_error.hpp"

#include <gtest/gtest.h>

namespace wetmix::casefile {
namespace {

TEST(InputError, FileLineKeyMessage) {
  const InputError e("case.toml", 12, "materials[sand].density", "must be > 0 (got 0)");
  EXPECT_STREQ(e.what(), "case.toml:12: materials[sand].density: must be > 0 (got 0)");
  EXPECT_EQ(e.file(), "case.toml");
  EXPECT_EQ(e.line(), 12);
  EXPECT_EQ(e.key(), "materials[sand].density");
  EXPECT_EQ(e.message(), "must be > 0 (got 0)");
}

TEST(InputError, OverrideReplacesTheLine) {
  const InputError e("case.toml", 0, "simulation.duration", "must be > 0 (got -1)",
                     "simulation.duration");
  EXPECT_STREQ(e.what(),
               "case.toml: --set simulation.duration: simulation.duration: must be > 0 (got -1)");
}

TEST(InputError, StaysOnOneLine) {
  const InputError e("case.toml", 3, "", "invalid TOML: first\nsecond");
  EXPECT_STREQ(e.what(), "case.toml:3: invalid TOML: first second");
}

}  // namespace
}  // namespace wetmix::casefile
