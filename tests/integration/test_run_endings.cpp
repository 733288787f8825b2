// How `wetmix run` ends besides completing (issue 4, "Runs"): a particle leaving the domain
// under lost_particles = "fail" stops it with exit 1, a message naming the particle, its time
// and the likely cause, after a checkpoint and a summary with status "failed"; a bed whose
// kinetic energy per particle fell below `settle` ends it early with status "settled"; SIGINT
// stops it with a checkpoint and exit 130, after progress lines on stderr.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "run_support.hpp"

using namespace wetmix::testing;
namespace fs = std::filesystem;

namespace {

RunResult run_case_text(const fs::path& dir, const std::string& text) {
  fs::create_directories(dir);
  std::ofstream(dir / "case.toml") << text;
  return run_wetmix("run '" + (dir / "case.toml").string() + "' --quiet --output '" +
                        (dir / "out").string() + "'",
                    dir);
}

std::string text_of(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void sleep_ms(int ms) {
  std::this_thread::sleep_for(std::chrono::milliseconds(ms));
}

}  // namespace

TEST(RunEndings, AParticleLeavingTheDomainFailsTheRunAfterACheckpoint) {
  const auto dir = scratch_dir("ending_lost");
  const auto r = run_case_text(dir, two_balls_case(""));
  EXPECT_EQ(r.exit_code, 1) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("particle 1 at t = 0.004"), std::string::npos) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("left the domain"), std::string::npos) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("likely cause"), std::string::npos) << r.stderr_text;
  EXPECT_TRUE(fs::exists(dir / "out" / "checkpoint.h5"));
  const auto s = read_json(dir / "out" / "summary.json");
  EXPECT_EQ(s["status"], "failed");
  // x = 0.03 + 5 t passes 0.05 at t = 4 ms, the 4000th step of 1 µs (round-off may make it
  // the next one).
  EXPECT_GE(s["steps"].get<int>(), 4000);
  EXPECT_LE(s["steps"].get<int>(), 4001);
}

// With gravity off and the flying ball removed the kinetic energy is zero, but the run
// may end only from `after` on: the first step at or past 5 ms.
TEST(RunEndings, ASettledBedEndsTheRunEarly) {
  const auto dir = scratch_dir("ending_settled");
  const auto r = run_case_text(
      dir, two_balls_case("lost_particles = \"remove\"\n"
                          "settle = { kinetic_energy_per_particle = 1.0e-12, after = 0.005 }"));
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const auto s = read_json(dir / "out" / "summary.json");
  EXPECT_EQ(s["status"], "settled");
  EXPECT_EQ(s["particles"], 1);
  EXPECT_GE(s["time"].get<double>(), 0.005 - 1e-9);
  EXPECT_LT(s["time"].get<double>(), 0.005 + 1.5e-6);
  EXPECT_TRUE(fs::exists(dir / "out" / "checkpoint.h5"));
}

// The quickstart, not quiet: a progress line (simulated time, steps/s, time left) every two
// seconds of wall time; SIGINT after the first one.
TEST(RunEndings, SigintAfterAProgressLineStopsWithACheckpointAndExit130) {
  const auto dir = scratch_dir("ending_sigint");
  fs::create_directories(dir);
  const std::string run = wetmix_exe().string() + " run '" +
                          (source_dir() / "cases/quickstart/case.toml").string() + "' --output '" +
                          (dir / "out").string() + "' --threads 1 --set render.enabled=false";
  const fs::path err = dir / "stderr.txt", pid_file = dir / "pid", rc_file = dir / "rc";
  const std::string cmd = "sh -c \"" + run + " 2> '" + err.string() + "' & echo \\$! > '" +
                          pid_file.string() + "'; wait \\$!; echo \\$? > '" + rc_file.string() +
                          "'\" > /dev/null 2>&1 &";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  for (int k = 0; k < 600 && text_of(err).find(" left ") == std::string::npos; ++k) sleep_ms(50);
  const std::string progress = text_of(err);
  pid_t pid = 0;
  std::ifstream(pid_file) >> pid;
  ASSERT_GT(pid, 0);
  ::kill(pid, SIGINT);  // also when the checks below fail: no run is left behind
  EXPECT_NE(progress.find(" left "), std::string::npos) << "no progress line in 30 s: " << progress;
  EXPECT_NE(progress.find(" steps/s "), std::string::npos) << progress;
  EXPECT_NE(progress.find("t = "), std::string::npos) << progress;
  for (int k = 0; k < 400 && !fs::exists(rc_file); ++k) sleep_ms(50);
  int rc = -1;
  std::ifstream(rc_file) >> rc;
  EXPECT_EQ(rc, 130) << text_of(err);
  EXPECT_NE(text_of(err).find("stopped by signal 2"), std::string::npos) << text_of(err);
  EXPECT_TRUE(fs::exists(dir / "out" / "checkpoint.h5"));
  EXPECT_FALSE(fs::exists(dir / "out" / "summary.json"));
}
