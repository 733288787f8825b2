// A run stopped by SIGTERM writes a checkpoint; --resume continues it to the same
// final state as an uninterrupted run (same thread count).
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "io/frame_reader.hpp"
#include "run_support.hpp"

using namespace wetmix::testing;
namespace fs = std::filesystem;

TEST(Resume, SigtermThenResumeEqualsUninterrupted) {
  const auto dir = scratch_dir("resume");
  fs::create_directories(dir);
  const std::string sets =
      " --quiet --threads 1 --set simulation.duration=0.5 --set fill.sand.start=0.05 "
      "--set output.every=0.05 --set render.enabled=false";
  const auto c = (source_dir() / "cases/quickstart/case.toml").string();
  ASSERT_EQ(
      run_wetmix("run " + c + " --output '" + (dir / "full").string() + "'" + sets, dir).exit_code,
      0);

  // Interrupted: start in the background, SIGTERM once the first frames exist.
  const std::string cmd = wetmix_exe().string() + " run " + c + " --output '" +
                          (dir / "cut").string() + "'" + sets + " 2>/dev/null & echo $! > '" +
                          (dir / "pid").string() + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  std::ifstream pid_file(dir / "pid");
  pid_t pid = 0;
  pid_file >> pid;
  for (int k = 0; k < 200 && !fs::exists(dir / "cut" / "particles.xdmf"); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ::kill(pid, SIGTERM);
  for (int k = 0; k < 400 && ::kill(pid, 0) == 0; ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(fs::exists(dir / "cut" / "checkpoint.h5"));
  const auto r =
      run_wetmix("run " + c + " --output '" + (dir / "cut").string() + "' --resume" + sets, dir);
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;

  const wetmix::io::FrameReader full(dir / "full"), cut(dir / "cut");
  const auto a = full.read(full.frame_count() - 1), b = cut.read(cut.frame_count() - 1);
  ASSERT_EQ(a.positions.size(), b.positions.size());
  EXPECT_EQ(a.time, b.time);
  for (std::size_t i = 0; i < a.positions.size(); ++i) {
    ASSERT_EQ(a.positions[i], b.positions[i]) << "particle " << a.ids[i];
    ASSERT_EQ(a.velocities[i], b.velocities[i]) << "particle " << a.ids[i];
  }
}

// A run killed outright (SIGKILL: no handler, no final checkpoint) resumes from its last
// periodic checkpoint (output.checkpoint_every) to the same final state; the frames written
// after that checkpoint are dropped and written again.
TEST(Resume, SigkillAfterPeriodicCheckpointThenResumeEqualsUninterrupted) {
  const auto dir = scratch_dir("resume_kill");
  fs::create_directories(dir);
  const std::string sets =
      " --quiet --threads 1 --set simulation.duration=0.6 --set fill.sand.start=0.05 "
      "--set output.every=0.05 --set output.checkpoint_every=0.1 --set render.enabled=false";
  const auto c = (source_dir() / "cases/quickstart/case.toml").string();
  ASSERT_EQ(
      run_wetmix("run " + c + " --output '" + (dir / "full").string() + "'" + sets, dir).exit_code,
      0);

  const std::string cmd = wetmix_exe().string() + " run " + c + " --output '" +
                          (dir / "cut").string() + "'" + sets + " 2>/dev/null & echo $! > '" +
                          (dir / "pid").string() + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  std::ifstream pid_file(dir / "pid");
  pid_t pid = 0;
  pid_file >> pid;
  for (int k = 0; k < 1200 && !fs::exists(dir / "cut" / "checkpoint.h5"); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  ::kill(pid, SIGKILL);
  for (int k = 0; k < 400 && ::kill(pid, 0) == 0; ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(fs::exists(dir / "cut" / "checkpoint.h5"));
  ASSERT_FALSE(fs::exists(dir / "cut" / "summary.json")) << "the run ended before the kill";
  const auto r =
      run_wetmix("run " + c + " --output '" + (dir / "cut").string() + "' --resume" + sets, dir);
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;

  const wetmix::io::FrameReader full(dir / "full"), cut(dir / "cut");
  ASSERT_EQ(full.frame_count(), cut.frame_count());
  const auto a = full.read(full.frame_count() - 1), b = cut.read(cut.frame_count() - 1);
  ASSERT_EQ(a.positions.size(), b.positions.size());
  EXPECT_EQ(a.time, b.time);
  for (std::size_t i = 0; i < a.positions.size(); ++i) {
    ASSERT_EQ(a.positions[i], b.positions[i]) << "particle " << a.ids[i];
    ASSERT_EQ(a.velocities[i], b.velocities[i]) << "particle " << a.ids[i];
  }
}
