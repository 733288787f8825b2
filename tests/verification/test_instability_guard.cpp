// The instability guard (issue 4, deliverable 3): a non-finite state or a speed above the limit
// stops the step with an InstabilityError naming the particle, the time and the likely cause
// (leaving the domain: test_lost_particles.cpp). The step tests every particle with a fast
// filter (Simulation::StateFilter) and only then names the culprit (check_state): each fault
// below is one the filter must not let through.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dem_fixture.hpp"

using namespace wetmix;
using namespace wetmix::testing;

namespace {

const core::Material kSand = material("sand", 2 * 1e8 * 1.25, 0.25, 2500.0);  // paper Table 5
constexpr double kR = 0.0025;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

core::Simulation make_sim(double dt) {
  const std::vector<core::Material> mats{kSand};
  core::SimulationConfig cfg;
  cfg.dt = dt;
  cfg.gravity = Vec3::Zero();
  return core::Simulation(mats, pair_table(mats, effects({"hertz_mindlin"}), Contact{0.5, 0.5}),
                          cfg);
}

// The first InstabilityError within STEPS steps, or one with time -1 if none came.
core::InstabilityError first_error(core::Simulation& sim, int steps) {
  try {
    sim.run(steps);
  } catch (const core::InstabilityError& e) {
    return e;
  }
  return core::InstabilityError("none", ~0u, -1.0);
}

}  // namespace

// Two grains filled 20 % of a radius into each other: Hertz (eq. 1) pushes them apart at
// 4 × 10⁵ m/s², so a 1 ms step throws them past the 200 m/s limit at once; a step below
// 0.2 Rayleigh times (physics.md §6) parts them at a few m/s.
TEST(InstabilityGuard, OverlappingFillWithAHugeStepStopsOnTheSpeedLimit) {
  for (double dt : {1e-3, 2e-6}) {
    core::Simulation sim = make_sim(dt);
    sim.add_particle(Vec3(0.0, 0.0, 0.0), kR, 0);
    sim.add_particle(Vec3(2 * kR - 0.2 * kR, 0.0, 0.0), kR, 0);
    const auto e = first_error(sim, 2000);
    if (dt > 1e-4) {
      EXPECT_LE(e.particle_id, 1u);
      EXPECT_DOUBLE_EQ(e.time, dt);  // the first step
      EXPECT_NE(std::string(e.what()).find("speed above the limit"), std::string::npos);
      EXPECT_NE(std::string(e.what()).find("time step too large"), std::string::npos);
    } else {
      EXPECT_EQ(e.time, -1.0) << e.what();
      // Energy (invariant): the Hertz energy stored in the overlap, 8/15 E* sqrt(R*) δ^5/2,
      // bounds the two grains' kinetic energy m v² once they part; damping takes some.
      const double delta = 0.2 * kR, estar = e_star(kSand, kSand);
      const double stored = 8.0 / 15.0 * estar * std::sqrt(0.5 * kR) * std::pow(delta, 2.5);
      const double v_max = std::sqrt(stored / sphere_mass(kR, 2500.0));  // 9.3 m/s
      for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_LT(sim.particles().velocity[i].norm(), v_max);
        EXPECT_GT(sim.particles().velocity[i].norm(), 0.1 * v_max);
      }
    }
  }
}

// A NaN in one grain's spin alone (its position and velocity stay finite, so nothing else
// notices) is named at the first step, before anything moves: the step checks the initial
// state once, and then every closing kick (StateFilter).
TEST(InstabilityGuard, NonFiniteSpinIsNamed) {
  core::Simulation sim = make_sim(2e-6);
  sim.add_particle(Vec3(0.0, 0.0, 0.0), kR, 0, Vec3(0.1, 0.0, 0.0));
  sim.add_particle(Vec3(0.05, 0.0, 0.0), kR, 0);
  sim.add_particle(Vec3(0.0, 0.05, 0.0), kR, 0, Vec3::Zero(), Vec3(kNaN, 0.0, 0.0));
  const auto e = first_error(sim, 10);
  EXPECT_EQ(e.particle_id, 2u);
  EXPECT_EQ(e.time, 0.0);
  EXPECT_NE(std::string(e.what()).find("non-finite state"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("the initial state"), std::string::npos) << e.what();
}

// A NaN velocity at the start is named too, before the drift carries it into a position
// and the neighbour grid's cell index (a float-to-integer cast of NaN is undefined).
TEST(InstabilityGuard, NonFiniteInitialVelocityIsNamed) {
  core::Simulation sim = make_sim(2e-6);
  sim.add_particle(Vec3(0.0, 0.0, 0.0), kR, 0);
  sim.add_particle(Vec3(0.05, 0.0, 0.0), kR, 0, Vec3(0.0, kNaN, 0.0));
  const auto e = first_error(sim, 10);
  EXPECT_EQ(e.particle_id, 1u);
  EXPECT_EQ(e.time, 0.0);
  EXPECT_EQ(sim.step_count(), 0u);
  EXPECT_NE(std::string(e.what()).find("non-finite state"), std::string::npos) << e.what();
}

// At the limit itself the run goes on; just above it, it stops.
TEST(InstabilityGuard, SpeedLimitIsInclusive) {
  for (double v : {200.0, 200.5}) {
    core::Simulation sim = make_sim(1e-6);
    sim.add_particle(Vec3(0.0, 0.0, 0.0), kR, 0, Vec3(v, 0.0, 0.0));
    const auto e = first_error(sim, 3);
    if (v > 200.0)
      EXPECT_EQ(e.particle_id, 0u);
    else
      EXPECT_EQ(e.time, -1.0) << e.what();
  }
}
