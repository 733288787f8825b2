// A plane wall skips the grains it has proven far from (PlaneWall::far_outside): a floor
// moving towards a grain at rest must still reach it at the step its distance drops below
// the radius, after many skins of travel (every epoch expires the proof); a grain behind the
// plane, or beside a plane moving away, is never touched.
#include <gtest/gtest.h>

#include "dem_fixture.hpp"

using namespace wetmix;
using namespace wetmix::testing;

namespace {

const core::Material kGlass = material("glass", 7.0e10, 0.25, 2500.0);

struct FirstTouch {
  double time = -1.0;      // force time of the first step with a wall force, s
  double expected = -1.0;  // first force time with z − v t < R
};

// A floor at z = 0 moving along +z at `speed` towards a 2.5 mm grain at rest at `height`.
FirstTouch floor_rising_to(double height, double speed) {
  const std::vector<core::Material> mats{kGlass};
  core::SimulationConfig cfg;
  cfg.gravity = Vec3::Zero();
  cfg.dt = 1e-5;
  const double radius = 0.0025;
  core::Simulation sim(mats, pair_table(mats, effects({"hertz_mindlin"}), Contact{}), cfg);
  sim.add_particle(Vec3(0.01, -0.02, height), radius, 0);
  sim.add_wall(std::make_unique<core::PlaneWall>("floor", 0, Vec3::Zero(), Vec3::UnitZ(),
                                                 Vec3(0.0, 0.0, speed)));
  FirstTouch out;
  for (int s = 0; s < 20000 && out.time < 0.0; ++s) {
    sim.step();
    const double t = sim.time();
    if (out.expected < 0.0 && height - speed * t < radius) out.expected = t;
    if (sim.particles().force[0].z() != 0.0) out.time = t;
  }
  return out;
}

}  // namespace

// 17.5 mm of gap, skin 1.5 mm (0.6 R): the grain is far at the start and the proof expires
// a dozen times before the floor arrives.
TEST(PlaneWall, RisingFloorReachesAGrainItHadSkipped) {
  const FirstTouch touch = floor_rising_to(0.020, 0.5);
  ASSERT_GT(touch.expected, 0.0);
  EXPECT_NEAR(touch.time, touch.expected, 1.01e-5);  // the same step (one step of round-off)
}

TEST(PlaneWall, GrainsBehindOrReceding) {
  const std::vector<core::Material> mats{kGlass};
  core::SimulationConfig cfg;
  cfg.gravity = Vec3::Zero();
  cfg.dt = 1e-5;
  core::Simulation sim(mats, pair_table(mats, effects({"hertz_mindlin"}), Contact{}), cfg);
  sim.add_particle(Vec3(0.0, 0.0, -0.05), 0.0025, 0);  // behind the plane, beyond its 15 mm
  sim.add_particle(Vec3(0.0, 0.0, 0.004), 0.0025, 0);  // in front, the plane leaving it
  sim.add_wall(std::make_unique<core::PlaneWall>("floor", 0, Vec3::Zero(), Vec3::UnitZ(),
                                                 Vec3(0.0, 0.0, -0.5)));
  for (int s = 0; s < 3000; ++s) {
    sim.step();
    for (std::size_t i = 0; i < 2; ++i) ASSERT_EQ(sim.particles().force[i].z(), 0.0);
  }
}
