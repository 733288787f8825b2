// How `wetmix run` ends besides completing (issue 4, "Runs"): a particle leaving the domain
// under lost_particles = "fail" stops it with exit 1, a message naming the particle, its time
// and the likely cause, after a checkpoint and a summary with status "failed"; a bed whose
// kinetic energy per particle fell below `settle` ends it early with status "settled".
#include <gtest/gtest.h>

#include <fstream>

#include "run_support.hpp"

using namespace wetmix::testing;
namespace fs = std::filesystem;

namespace {

// Two balls, no gravity: the second flies off at 5 m/s from x = 0.03 m, 0.02 m from the
// domain's face (out after 4 ms); the first stays at rest.
std::string two_balls(const std::string& simulation_extra) {
  return R"(name = "two_balls"
[simulation]
duration = 0.02
timestep = 1.0e-6
gravity = [0.0, 0.0, 0.0]
threads = 1
domain = [[-0.05, -0.05, -0.05], [0.05, 0.05, 0.05]]
)" + simulation_extra +
         R"(
[[materials]]
name = "ball"
density = 2500.0
shear_modulus = 1.0e8
poisson_ratio = 0.25
[[interactions]]
materials = ["ball", "ball"]
restitution = 0.5
static_friction = 0.3
[[particles]]
material = "ball"
diameter = 0.01
position = [0.0, 0.0, 0.0]
velocity = [0.0, 0.0, 0.0]
[[particles]]
material = "ball"
diameter = 0.01
position = [0.03, 0.0, 0.0]
velocity = [5.0, 0.0, 0.0]
[output]
every = 0.001
)";
}

RunResult run_case_text(const fs::path& dir, const std::string& text) {
  fs::create_directories(dir);
  std::ofstream(dir / "case.toml") << text;
  return run_wetmix("run '" + (dir / "case.toml").string() + "' --quiet --output '" +
                        (dir / "out").string() + "'",
                    dir);
}

}  // namespace

TEST(RunEndings, AParticleLeavingTheDomainFailsTheRunAfterACheckpoint) {
  const auto dir = scratch_dir("ending_lost");
  const auto r = run_case_text(dir, two_balls(""));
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
      dir, two_balls("lost_particles = \"remove\"\n"
                     "settle = { kinetic_energy_per_particle = 1.0e-12, after = 0.005 }"));
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const auto s = read_json(dir / "out" / "summary.json");
  EXPECT_EQ(s["status"], "settled");
  EXPECT_EQ(s["particles"], 1);
  EXPECT_GE(s["time"].get<double>(), 0.005 - 1e-9);
  EXPECT_LT(s["time"].get<double>(), 0.005 + 1.5e-6);
  EXPECT_TRUE(fs::exists(dir / "out" / "checkpoint.h5"));
}
