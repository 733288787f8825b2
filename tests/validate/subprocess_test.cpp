// Child processes: exit codes, the log, and environment defaults that give way to the user's.
#include "validate/subprocess.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace wetmix::validate;
namespace fs = std::filesystem;

namespace {

std::string read_all(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

const fs::path kLog =
    fs::temp_directory_path() / ("wetmix_subprocess_" + std::to_string(::getpid()) + ".log");

}  // namespace

TEST(ValidateSubprocess, ExitCodeAndLog) {
  EXPECT_EQ(run_command({{"/bin/sh", "-c", "echo out; echo err >&2; exit 3"}, kLog}), 3);
  EXPECT_EQ(read_all(kLog), "out\nerr\n");
  EXPECT_EQ(run_command({{"/nonexistent/program"}, kLog}), 127);
  fs::remove(kLog);
}

TEST(ValidateSubprocess, EnvironmentDefaultsGiveWayToTheParents) {
  const Command cmd{
      {"/bin/sh", "-c", "echo \"$WETMIX_TEST_POLICY\""}, kLog, {"WETMIX_TEST_POLICY=PASSIVE"}};
  ::unsetenv("WETMIX_TEST_POLICY");
  ASSERT_EQ(run_command(cmd), 0);
  EXPECT_EQ(read_all(kLog), "PASSIVE\n");  // the default, as the parent has none
  ::setenv("WETMIX_TEST_POLICY", "ACTIVE", 1);
  ASSERT_EQ(run_command(cmd), 0);
  EXPECT_EQ(read_all(kLog), "ACTIVE\n");  // the user's own setting wins
  ::unsetenv("WETMIX_TEST_POLICY");
  fs::remove(kLog);
}
