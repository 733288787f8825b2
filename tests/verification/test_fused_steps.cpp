// Simulation::run does each step's closing half kick in the next step's opening
// pass (docs/model.md, "Time integration"). Invariant: the particles' state after
// run(n) is that of n calls of step(), bit for bit, however n is cut into calls,
// and a state the guard rejects is named the same way (particle, time, message).
#include <gtest/gtest.h>

#include <cstring>
#include <optional>
#include <random>

#include "dem_fixture.hpp"

using namespace wetmix;
using namespace wetmix::testing;

namespace {

const core::Material kPebble = material("pebble", 2 * 1e8 * 1.35, 0.35, 2680.0);  // G softened

// Pebble grains with friction and rolling friction (`rolling_model`) on `threads`
// threads, a floor and a wall at x = pusher_x moving in at 0.2 m/s.
core::Simulation floor_and_pusher(const std::string& rolling_model, int threads, double pusher_x,
                                  const std::optional<Eigen::AlignedBox3d>& domain,
                                  bool remove_outside) {
  const std::vector<core::Material> mats{kPebble};
  core::SimulationConfig cfg;
  cfg.dt = 0.2 * core::rayleigh_time(0.0025, 2680, 1e8, 0.35);
  cfg.threads = threads;
  cfg.domain = domain;
  cfg.remove_outside = remove_outside;
  core::Simulation sim(
      mats,
      pair_table(mats, effects({"hertz_mindlin", "rolling_friction"}), Contact{0.5, 0.5, 0.1},
                 {{"rolling_friction", {{"model", rolling_model}}}}),
      cfg);
  sim.add_wall(std::make_unique<core::PlaneWall>("floor", 0, Vec3::Zero(), Vec3::UnitZ()));
  sim.add_wall(std::make_unique<core::PlaneWall>("pusher", 0, Vec3(pusher_x, 0, 0), -Vec3::UnitX(),
                                                 Vec3(-0.2, 0, 0)));
  return sim;
}

// A pile of grains of two sizes thrown onto a floor against a wall moving in, with
// friction and rolling friction: contacts form and break, the list is rebuilt; with
// `removal` the grains that cross x = 0.045 m leave the domain and are removed.
core::Simulation pile(const std::string& rolling_model, int threads, bool removal) {
  std::optional<Eigen::AlignedBox3d> domain;
  if (removal) domain = Eigen::AlignedBox3d(Vec3(-1, -1, -1), Vec3(0.045, 1, 1));
  auto sim = floor_and_pusher(rolling_model, threads, 0.06, domain, removal);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 392; ++k) {
    const double r = k % 3 == 0 ? 0.004 : 0.0025;
    const Vec3 x(0.005 + 0.0083 * (k % 7), 0.005 + 0.0083 * (k / 7 % 7), 0.005 + 0.0083 * (k / 49));
    sim.add_particle(x, r, 0, Vec3(0, 0, -1.0) + 0.3 * Vec3(u(rng), u(rng), u(rng)),
                     20.0 * Vec3(u(rng), u(rng), u(rng)));
  }
  return sim;
}

// `steps` steps through one run() call (fused) or one step() call each.
void advance(core::Simulation& sim, bool fused, int steps) {
  if (fused)
    sim.run(steps);
  else
    for (int s = 0; s < steps; ++s) sim.step();
}

// Whether two arrays of vectors hold the same bits (±0 and NaN payloads included).
bool same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

void expect_same_state(core::Simulation& a, core::Simulation& b, const std::string& what) {
  const auto &p = a.particles(), &q = b.particles();
  EXPECT_EQ(a.step_count(), b.step_count()) << what;
  EXPECT_EQ(a.time(), b.time()) << what;
  EXPECT_EQ(p.id, q.id) << what;
  EXPECT_TRUE(same_bits(p.position, q.position)) << what;
  EXPECT_TRUE(same_bits(p.velocity, q.velocity)) << what;
  EXPECT_TRUE(same_bits(p.omega, q.omega)) << what;
  EXPECT_TRUE(same_bits(p.force, q.force)) << what;
  EXPECT_TRUE(same_bits(p.torque, q.torque)) << what;
  EXPECT_EQ(a.contact_count(), b.contact_count()) << what;
  EXPECT_EQ(a.rebuild_count(), b.rebuild_count()) << what;
}

}  // namespace

TEST(FusedSteps, RunEqualsStepByStepBitForBit) {
  for (const char* model : {"type_a", "cdt"})
    for (int threads : {1, 2}) {
      const bool removal = threads == 2 && std::string(model) == "cdt";
      const std::string what = std::string(model) + ", " + std::to_string(threads) + " threads" +
                               (removal ? ", removal" : "");
      auto stepped = pile(model, threads, removal), fused = pile(model, threads, removal),
           cut = pile(model, threads, removal);
      for (int s = 0; s < 8000; ++s) stepped.step();
      fused.run(8000);
      for (std::uint64_t n : {1, 7, 1, 491, 4500, 3000}) cut.run(n);
      expect_same_state(stepped, fused, what + ", run(8000)");
      expect_same_state(stepped, cut, what + ", run in six calls");
      // The pile did what the test needs: contacts with history, rebuilds, spin.
      EXPECT_GT(stepped.contact_count(), 20u) << what;
      EXPECT_GT(stepped.rebuild_count(), 3u) << what;
      if (removal) {
        EXPECT_GT(stepped.removed_count(), 50u) << what;
      }
      // The kick reads only the rolling terms the table makes (kick.hpp): the other
      // array must have stayed +0, bit for bit.
      const auto& p = stepped.particles();
      if (std::string(model) == "type_a") {
        EXPECT_TRUE(same_bits(p.rolling_torque, std::vector<Vec3>(p.size(), Vec3::Zero())));
      } else {
        const std::vector<double> zeros(p.size(), 0.0);
        EXPECT_EQ(std::memcmp(p.rolling_resistance.data(), zeros.data(), p.size() * sizeof(double)),
                  0);
      }
    }
}

// A grain thrown out of the domain fails the closing check of a step in the middle of
// a run: run() names it as the step loop does, at the same time and step.
TEST(FusedSteps, RejectedStateIsNamedAsByStep) {
  std::string messages[2];
  std::uint64_t steps_at[2] = {0, 0};
  for (int fused = 0; fused < 2; ++fused) {
    const std::vector<core::Material> mats{kPebble};
    core::SimulationConfig cfg;
    cfg.dt = 0.2 * core::rayleigh_time(0.0025, 2680, 1e8, 0.35);
    cfg.threads = 2;
    cfg.domain = Eigen::AlignedBox3d(Vec3(-0.01, -0.01, -0.01), Vec3(0.07, 0.07, 0.03));
    core::Simulation sim(mats, pair_table(mats, effects({"hertz_mindlin"}), Contact{0.5, 0.5}),
                         cfg);
    sim.add_wall(std::make_unique<core::PlaneWall>("floor", 0, Vec3::Zero(), Vec3::UnitZ()));
    for (int k = 0; k < 49; ++k)
      sim.add_particle(Vec3(0.005 + 0.0085 * (k % 7), 0.005 + 0.0085 * (k / 7), 0.0024), 0.0025, 0);
    sim.add_particle(Vec3(0.03, 0.03, 0.02), 0.0025, 0, Vec3(0, 0, 2.0));  // out at ~5 ms
    try {
      advance(sim, fused, 20000);
    } catch (const core::InstabilityError& e) {
      messages[fused] = e.what();
      steps_at[fused] = sim.step_count();
      EXPECT_EQ(e.particle_id, 49u);
    }
  }
  ASSERT_FALSE(messages[0].empty()) << "the grain must leave the domain";
  EXPECT_NE(messages[0].find("left the domain"), std::string::npos) << messages[0];
  EXPECT_EQ(messages[0], messages[1]);
  EXPECT_EQ(steps_at[0], steps_at[1]);
  EXPECT_GT(steps_at[0], 100u);  // in the middle of the run, not at its first step
}

namespace {

// A lattice of 16 × 16 columns of 10 grains 0.1 mm apart on a floor, stirred, and
// a layer of 256 above it thrown up at 2 m/s (out of the domain at z = 0.07 m, all at
// one step, when `escape`): 2 816 grains, so that each part's force pass runs
// in several segments and, on two threads, the second part's lowest particles wait
// for the first part's spills.
core::Simulation bed(int threads, bool escape) {
  std::optional<Eigen::AlignedBox3d> domain;
  if (escape) domain = Eigen::AlignedBox3d(Vec3(-0.01, -0.01, -0.01), Vec3(0.1, 0.1, 0.07));
  auto sim = floor_and_pusher("cdt", threads, 0.085, domain, false);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 2560; ++k) {
    const Vec3 x(0.003 + 0.0051 * (k % 16), 0.003 + 0.0051 * (k / 16 % 16),
                 0.0026 + 0.0051 * (k / 256));
    sim.add_particle(x, 0.0025, 0, 0.2 * Vec3(u(rng), u(rng), u(rng)),
                     10.0 * Vec3(u(rng), u(rng), u(rng)));
  }
  for (int k = 0; k < 256; ++k)
    sim.add_particle(Vec3(0.003 + 0.0051 * (k % 16), 0.003 + 0.0051 * (k / 16), 0.057), 0.0025, 0,
                     Vec3(0, 0, 2.0));
  return sim;
}

}  // namespace

// The force pass drifts each segment of particles as soon as their forces are
// complete (Simulation::part_forces), and the particles that receive spills after
// the barrier: the same bits as step() by step(), on one to three threads (three
// parts: spills from two parts into one range), with walls and rebuilds.
TEST(FusedSteps, RunEqualsStepByStepAcrossSegments) {
  for (int threads : {1, 2, 3}) {
    auto stepped = bed(threads, false), fused = bed(threads, false);
    for (int s = 0; s < 1500; ++s) stepped.step();
    fused.run(1500);
    expect_same_state(stepped, fused, std::to_string(threads) + " threads");
    EXPECT_GT(stepped.contact_count(), 500u);
    EXPECT_GT(stepped.rebuild_count(), 1u);
  }
}

// 256 grains leave the domain at one step, spread over the segments and parts of the
// pass: run() names the one step() names (the lowest index the closing check rejects).
TEST(FusedSteps, LowestRejectedGrainIsNamedAcrossSegments) {
  for (int threads : {1, 2}) {
    std::string messages[2];
    for (int fused = 0; fused < 2; ++fused) {
      auto sim = bed(threads, true);
      try {
        advance(sim, fused, 5000);
      } catch (const core::InstabilityError& e) {
        messages[fused] = e.what();
      }
    }
    ASSERT_FALSE(messages[0].empty()) << "the thrown grains must leave the domain";
    EXPECT_NE(messages[0].find("left the domain"), std::string::npos) << messages[0];
    EXPECT_EQ(messages[0], messages[1]) << threads << " threads";
  }
}
