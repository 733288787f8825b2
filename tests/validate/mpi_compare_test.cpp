// `mpirun -n 2 wetmix compare` (issue #7, design.md "More than one machine") over the bounce
// study: the two ranks share the 8 runs, rank 0 alone writes the outputs and the ledger row, and
// the comparison equals the serial one (the runs are deterministic for a seed and one thread).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "validate/ledger.hpp"

namespace fs = std::filesystem;
using wetmix::validate::read_ledger;

namespace {

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int count_of(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

struct BounceCopy {
  fs::path dir = fs::temp_directory_path() / ("wetmix_mpi_bounce_" + std::to_string(::getpid()));
  BounceCopy() {
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path data = fs::path(WETMIX_SOURCE_DIR) / "tests/validate/data/bounce";
    for (const char* f : {"case.toml", "measurements.csv", "study.toml"})
      fs::copy_file(data / f, dir / f);
  }
  ~BounceCopy() { fs::remove_all(dir); }
  int compare(const std::string& launcher, const std::string& out) const {
    const std::string cmd = launcher + " " WETMIX_EXE " compare " + (dir / "study.toml").string() +
                            " --output " + (dir / out).string() + " > " +
                            (dir / (out + ".log")).string() + " 2>&1";
    return std::system(cmd.c_str());
  }
};

}  // namespace

TEST(ValidateMpiCompare, TwoRanksShareTheRunsAndMatchTheSerialCompare) {
  BounceCopy b;
  ASSERT_EQ(b.compare("", "serial"), 0) << read_text(b.dir / "serial.log");
  ASSERT_EQ(b.compare(WETMIX_MPIRUN " --allow-run-as-root --oversubscribe -n 2", "mpi"), 0)
      << read_text(b.dir / "mpi.log");
  const std::string log = read_text(b.dir / "mpi.log");
  // 8 runs (4 restitutions × 2 seeds), 4 on each rank.
  EXPECT_EQ(count_of(log, "rank 0/2: run"), 4) << log;
  EXPECT_EQ(count_of(log, "rank 1/2: run"), 4) << log;
  EXPECT_EQ(count_of(log, "compare: 4 points"), 1) << log;  // rank 0 alone reports
  EXPECT_EQ(read_text(b.dir / "mpi/comparison.csv"), read_text(b.dir / "serial/comparison.csv"));
  const auto serial = nlohmann::json::parse(std::ifstream(b.dir / "serial/summary.json"));
  const auto mpi = nlohmann::json::parse(std::ifstream(b.dir / "mpi/summary.json"));
  EXPECT_EQ(mpi["rmse"], serial["rmse"]);
  EXPECT_EQ(mpi["failing_points"], serial["failing_points"]);
  EXPECT_EQ(read_ledger(b.dir / "ledger.csv").size(), 2u);  // one row per compare, not per rank
}
