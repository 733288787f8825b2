// scripts/compare_checkpoints.py, the check a long run's COMMIT moves on by (long_runs/):
// equal files pass, a run state differing only in wall_seconds passes, and a spin whose only
// difference is the sign of a zero — what the first branchless rolling guard changed
// (docs/performance.md, round 13) — fails, as does any other changed value.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <fstream>

#include "run_support.hpp"

using namespace wetmix::testing;
namespace fs = std::filesystem;

namespace {

// Writes a checkpoint-shaped file: attributes, particles/omega (JSON, so -0.0 stays -0.0)
// and the run state's JSON text. Arguments: path, omega, state, version.
const char* kWriter = R"(import json, sys, h5py, numpy as np
path, omega, state, version = sys.argv[1:]
with h5py.File(path, "w") as f:
    f.attrs["time"] = 6.5
    f.attrs["wetmix_version"] = version
    f["particles/omega"] = np.array(json.loads(omega), dtype="f8")
    f["run/text_values"] = np.array([state], dtype=h5py.string_dtype())
)";

void write_checkpoint(const fs::path& p, const std::string& omega, const std::string& state,
                      const std::string& version = "0.1.0") {
  fs::create_directories(p.parent_path());
  const fs::path py = p.parent_path() / "write_checkpoint.py";
  std::ofstream(py) << kWriter;
  const std::string cmd = "/usr/bin/python3 '" + py.string() + "' '" + p.string() + "' '" + omega +
                          "' '" + state + "' '" + version + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
}

// The script's exit code on A and B.
int compare(const fs::path& a, const fs::path& b) {
  const std::string cmd = "/usr/bin/python3 '" +
                          (source_dir() / "scripts/compare_checkpoints.py").string() + "' '" +
                          a.string() + "' '" + b.string() + "' > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST(CompareCheckpoints, EqualButForVersionAndWallSecondsPasses) {
  const fs::path dir = scratch_dir("compare_checkpoints_equal");
  write_checkpoint(dir / "a.h5", "[[0.0, 1.5, -2.0]]", R"({"wall_seconds": 10.0, "frame": 3})");
  write_checkpoint(dir / "b.h5", "[[0.0, 1.5, -2.0]]", R"({"wall_seconds": 12.5, "frame": 3})",
                   "0.1.1");
  EXPECT_EQ(compare(dir / "a.h5", dir / "b.h5"), 0);
}

TEST(CompareCheckpoints, SignOfAZeroOrAnyValueFails) {
  const fs::path dir = scratch_dir("compare_checkpoints_differ");
  write_checkpoint(dir / "a.h5", "[[0.0, 1.5, -2.0]]", R"({"frame": 3})");
  write_checkpoint(dir / "zero.h5", "[[-0.0, 1.5, -2.0]]", R"({"frame": 3})");
  write_checkpoint(dir / "value.h5", "[[0.0, 1.5, -2.0000000000000004]]", R"({"frame": 3})");
  write_checkpoint(dir / "state.h5", "[[0.0, 1.5, -2.0]]", R"({"frame": 4})");
  EXPECT_EQ(compare(dir / "a.h5", dir / "zero.h5"), 1);  // numerically equal, not bit-equal
  EXPECT_EQ(compare(dir / "a.h5", dir / "value.h5"), 1);
  EXPECT_EQ(compare(dir / "a.h5", dir / "state.h5"), 1);
  EXPECT_EQ(compare(dir / "a.h5", dir / "missing.h5"), 2);
}
