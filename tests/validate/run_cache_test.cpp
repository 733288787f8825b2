// The run cache key: FNV-1a test vectors, and the key changes exactly when an input changes.
#include "validate/run_cache.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

using namespace wetmix::validate;
namespace fs = std::filesystem;

namespace {

struct TempCase {
  fs::path dir =
      fs::temp_directory_path() / ("wetmix_validate_cache_" + std::to_string(::getpid()));
  fs::path case_file = dir / "case.toml";
  TempCase() {
    fs::create_directories(dir);
    fs::copy_file(fs::path(WETMIX_SOURCE_DIR) / "tests/validate/data/bounce/case.toml", case_file,
                  fs::copy_options::overwrite_existing);
  }
  ~TempCase() { fs::remove_all(dir); }
};

}  // namespace

TEST(ValidateRunCache, FnvTestVectors) {
  // FNV-1a 64 of "" is the offset basis; of "a" it is 0xaf63dc4c8601ec8c (the FNV test suite).
  EXPECT_EQ(hex16(fnv1a64("")), "cbf29ce484222325");
  EXPECT_EQ(hex16(fnv1a64("a")), "af63dc4c8601ec8c");
  EXPECT_EQ(fnv1a64("ab"), fnv1a64("b", fnv1a64("a")));  // continuing a hash
}

TEST(ValidateRunCache, KeyFollowsEveryInput) {
  TempCase t;
  const RunInputs base{t.case_file, {"interactions.ball-ball.restitution=0.5"}, "exe1"};
  const std::string key = cache_key(base);
  EXPECT_EQ(cache_key(base), key);  // deterministic
  RunInputs other = base;
  other.overrides = {"interactions.ball-ball.restitution=0.6"};
  EXPECT_NE(cache_key(other), key);
  other = base;
  other.executable_hash = "exe2";
  EXPECT_NE(cache_key(other), key);
  std::ofstream(t.case_file, std::ios::app) << "\n# a comment changes the text\n";
  EXPECT_NE(cache_key(base), key);
}

TEST(ValidateRunCache, KeyFollowsMeshContent) {
  TempCase t;
  const fs::path mesh = fs::path(WETMIX_SOURCE_DIR) / "tests/case/data/tetra.stl";
  fs::copy_file(mesh, t.dir / "tetra.stl");
  std::ofstream(t.case_file, std::ios::app)
      << "\n[[bodies]]\nname = \"block\"\nmesh = \"tetra.stl\"\nmaterial = \"ball\"\n"
         "transform = { translate = [0.0, 0.0, -1.0] }\n";
  const RunInputs inputs{t.case_file, {}, "exe"};
  const std::string key = cache_key(inputs);
  std::ofstream(t.dir / "tetra.stl", std::ios::app) << "\n";  // same geometry, other bytes
  EXPECT_NE(cache_key(inputs), key);
}

TEST(ValidateRunCache, FindsTheExecutableFromTheEnvironment) {
  ::setenv("WETMIX_EXE", "/bin/sh", 1);
  EXPECT_EQ(find_wetmix(), fs::path("/bin/sh"));
  ::unsetenv("WETMIX_EXE");
}
