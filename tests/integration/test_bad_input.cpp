// Bad input through the real command line: one message naming file, line and
// key, exit code 2, nothing written.
#include <gtest/gtest.h>
#include <unistd.h>

#include "run_support.hpp"

using namespace wetmix::testing;
namespace fs = std::filesystem;

namespace {

// The corpus files carry their overrides as "# set: PATH=VALUE" header lines.
std::string overrides_of(const fs::path& file) {
  std::ifstream in(file);
  std::string line, out;
  while (std::getline(in, line) && line.rfind("#", 0) == 0)
    if (line.rfind("# set: ", 0) == 0) out += " --set '" + line.substr(7) + "'";
  return out;
}

}  // namespace

TEST(BadInput, EveryCorpusCaseExitsTwoWithOneLineAndWritesNothing) {
  const auto corpus = source_dir() / "tests" / "case" / "bad_cases";
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(corpus)) {
    if (entry.path().extension() != ".toml") continue;
    const auto dir = scratch_dir("bad");
    const auto out = dir / "out";
    const auto r = run_wetmix("run '" + entry.path().string() + "' --quiet --output '" +
                                  out.string() + "'" + overrides_of(entry.path()),
                              dir);
    EXPECT_EQ(r.exit_code, 2) << entry.path() << ": " << r.stderr_text;
    // The case file, or the particle CSV it names (also in the corpus folder).
    EXPECT_NE(r.stderr_text.find(corpus.string()), std::string::npos)
        << "names the file: " << r.stderr_text;
    EXPECT_EQ(std::count(r.stderr_text.begin(), r.stderr_text.end(), '\n'), 1) << r.stderr_text;
    EXPECT_FALSE(fs::exists(out)) << "nothing written for " << entry.path();
    fs::remove_all(dir);
    ++checked;
  }
  EXPECT_GE(checked, 30);
}

TEST(BadInput, UnknownOverrideExitsTwo) {
  const auto dir = scratch_dir("override");
  const auto r =
      run_wetmix("run " + (source_dir() / "cases/quickstart/case.toml").string() +
                     " --set materials.granite.density=1 --output '" + (dir / "out").string() + "'",
                 dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.stderr_text.find("--set"), std::string::npos) << r.stderr_text;
}
