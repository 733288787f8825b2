// A run stopped by SIGTERM writes a checkpoint; one killed outright (SIGKILL: no handler, no
// final checkpoint) has its last periodic one (output.checkpoint_every). Either way --resume
// continues it to the same final state as an uninterrupted run (same thread count); the frames
// written after the checkpoint are dropped and written again.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "io/frame_reader.hpp"
#include "run_support.hpp"

using namespace wetmix::testing;
namespace fs = std::filesystem;

namespace {

const std::string kCase = (source_dir() / "cases/quickstart/case.toml").string();

void sleep_ms(int ms) {
  std::this_thread::sleep_for(std::chrono::milliseconds(ms));
}

// Starts `wetmix run` into DIR/cut in the background, waits (up to MAX_WAIT_MS) for FILE in it
// to exist, sends SIGNAL and waits for the process to end.
void interrupted_run(const fs::path& dir, const std::string& sets, const char* file, int signal,
                     int max_wait_ms) {
  const std::string cmd = wetmix_exe().string() + " run " + kCase + " --output '" +
                          (dir / "cut").string() + "'" + sets + " 2>/dev/null & echo $! > '" +
                          (dir / "pid").string() + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  sleep_ms(300);
  std::ifstream pid_file(dir / "pid");
  pid_t pid = 0;
  pid_file >> pid;
  for (int waited = 0; waited < max_wait_ms && !fs::exists(dir / "cut" / file); waited += 25)
    sleep_ms(25);
  ::kill(pid, signal);
  for (int k = 0; k < 400 && ::kill(pid, 0) == 0; ++k) sleep_ms(50);
}

// The last frames of DIR/full and DIR/cut hold the same particles bit for bit.
void expect_same_final_state(const fs::path& dir) {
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

void run_full_then_interrupt_and_resume(const std::string& name, const std::string& sets,
                                        const char* wait_for, int signal, int max_wait_ms) {
  const auto dir = scratch_dir(name);
  fs::create_directories(dir);
  ASSERT_EQ(run_wetmix("run " + kCase + " --output '" + (dir / "full").string() + "'" + sets, dir)
                .exit_code,
            0);
  interrupted_run(dir, sets, wait_for, signal, max_wait_ms);
  ASSERT_TRUE(fs::exists(dir / "cut" / "checkpoint.h5"));
  ASSERT_FALSE(fs::exists(dir / "cut" / "summary.json")) << "the run ended before the signal";
  const auto r = run_wetmix(
      "run " + kCase + " --output '" + (dir / "cut").string() + "' --resume" + sets, dir);
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  expect_same_final_state(dir);
}

}  // namespace

TEST(Resume, SigtermThenResumeEqualsUninterrupted) {
  run_full_then_interrupt_and_resume(
      "resume",
      " --quiet --threads 1 --set simulation.duration=0.5 --set fill.sand.start=0.05 "
      "--set output.every=0.05 --set render.enabled=false",
      "particles.xdmf", SIGTERM, 10000);
}

TEST(Resume, SigkillAfterPeriodicCheckpointThenResumeEqualsUninterrupted) {
  run_full_then_interrupt_and_resume(
      "resume_kill",
      " --quiet --threads 1 --set simulation.duration=0.6 --set fill.sand.start=0.05 "
      "--set output.every=0.05 --set output.checkpoint_every=0.1 --set render.enabled=false",
      "checkpoint.h5", SIGKILL, 30000);
}

// A run carried across sessions keeps only some of its frames (scripts/thin_frames.py, used by
// scripts/long_run.sh): resumed from the thinned file it ends in the same state, and the frames
// it appends follow the kept ones.
TEST(Resume, ThinnedFramesThenResumeEqualsUninterrupted) {
  const std::string sets =
      " --quiet --threads 1 --set simulation.duration=0.5 --set fill.sand.start=0.05 "
      "--set output.every=0.05 --set output.checkpoint_every=0.2 --set render.enabled=false";
  const auto dir = scratch_dir("resume_thinned");
  fs::create_directories(dir);
  ASSERT_EQ(run_wetmix("run " + kCase + " --output '" + (dir / "full").string() + "'" + sets, dir)
                .exit_code,
            0);
  interrupted_run(dir, sets, "checkpoint.h5", SIGTERM, 30000);  // past t = 0.2 s: 5 frames
  ASSERT_FALSE(fs::exists(dir / "cut" / "summary.json")) << "the run ended before the signal";
  const fs::path frames = dir / "cut" / "particles.h5";
  const std::string thin =
      "/usr/bin/python3 '" + (source_dir() / "scripts/thin_frames.py").string() + "' '" +
      frames.string() + "' '" + (dir / "thin.h5").string() + "' --every 0.2 > /dev/null";
  ASSERT_EQ(std::system(thin.c_str()), 0) << thin;
  const std::size_t before = wetmix::io::FrameReader(dir / "cut").frame_count();
  fs::rename(dir / "thin.h5", frames);
  const std::size_t kept = wetmix::io::FrameReader(dir / "cut").frame_count();
  ASSERT_LT(kept, before);
  const auto r = run_wetmix(
      "run " + kCase + " --output '" + (dir / "cut").string() + "' --resume" + sets, dir);
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const wetmix::io::FrameReader full(dir / "full"), cut(dir / "cut");
  const auto a = full.read(full.frame_count() - 1), b = cut.read(cut.frame_count() - 1);
  EXPECT_EQ(a.time, b.time);
  ASSERT_EQ(a.positions.size(), b.positions.size());
  for (std::size_t i = 0; i < a.positions.size(); ++i) {
    ASSERT_EQ(a.positions[i], b.positions[i]) << "particle " << a.ids[i];
    ASSERT_EQ(a.velocities[i], b.velocities[i]) << "particle " << a.ids[i];
  }
  // The frames dropped before the checkpoint are not written again: the thinned ones stay.
  EXPECT_EQ(cut.frame_count(), full.frame_count() - (before - kept));
  for (std::size_t k = 1; k < cut.frame_count(); ++k)
    EXPECT_LT(cut.read(k - 1).time, cut.read(k).time);
}

// lost_particles = "remove": the ball thrown out of the domain is dropped and counted in
// summary.json, and the count lives in the checkpoint (a resume of the finished run, which
// starts from its final checkpoint, reports it again).
TEST(Resume, RemovedParticlesAreCountedAndTheCountSurvivesAResume) {
  const auto dir = scratch_dir("lost");
  fs::create_directories(dir);
  const fs::path case_file = dir / "case.toml";
  std::ofstream(case_file) << two_balls_case("lost_particles = \"remove\"", "0.01");
  const std::string run =
      "run '" + case_file.string() + "' --quiet --output '" + (dir / "out").string() + "'";
  auto r = run_wetmix(run, dir);
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  auto s = read_json(dir / "out" / "summary.json");
  EXPECT_EQ(s["status"], "completed");
  EXPECT_EQ(s["particles"], 1);  // 0.02 m at 5 m/s: out after 4 ms
  EXPECT_EQ(s["particles_removed"], 1);
  EXPECT_EQ(s["particles_removed_by_material"]["ball"], 1);
  r = run_wetmix(run + " --resume", dir);
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  s = read_json(dir / "out" / "summary.json");
  EXPECT_EQ(s["particles"], 1);
  EXPECT_EQ(s["particles_removed"], 1);
}
