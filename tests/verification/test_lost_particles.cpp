// Particles that leave simulation.domain: by default the run stops (InstabilityError naming the
// particle); with remove_outside they are dropped at the next step and counted per material,
// and the particles that stay behave exactly as if the leavers had never been there (their
// contact history and wall-contact slots follow them through the compaction).
#include <gtest/gtest.h>

#include <map>

#include "dem_fixture.hpp"

using namespace wetmix;
using namespace wetmix::testing;

namespace {

const core::Material kSand = material("sand", 2 * 1e8 * 1.25, 0.25, 2500.0);  // paper Table 5
const core::Material kPebble = material("pebble", 2 * 1e8 * 1.25, 0.25, 2650.0);
constexpr double kR = 0.0025;
// A wet-grain cohesion (paper eq. 10) strong enough to keep the pair bonded: its equilibrium
// overlap, where k π R* δ equals the Hertz force 4/3 E* sqrt(R*) δ^1.5 (eq. 1), is
// δ = (3π k sqrt(R*) / (4 E*))² ≈ 39 µm for R* = R/2, E* = 1.33e8 Pa.
constexpr double kK = 1e7;
constexpr double kBond = 3.9e-5;

core::Simulation make_sim(bool remove_outside) {
  const std::vector<core::Material> mats{kSand, kPebble};
  core::SimulationConfig cfg;
  cfg.dt = 2e-6;
  cfg.domain = Eigen::AlignedBox3d(Vec3(-0.05, -0.05, -0.01), Vec3(0.05, 0.05, 0.05));
  cfg.remove_outside = remove_outside;
  core::Simulation sim(
      mats,
      pair_table(mats, effects({"hertz_mindlin", "linear_cohesion"}), Contact{0.5, 0.5, 0.0, kK}),
      cfg);
  sim.add_wall(std::make_unique<core::PlaneWall>("floor", 0, Vec3::Zero(), Vec3::UnitZ()));
  return sim;
}

// Grains that stay: one sliding on the floor (a wall slot with tangential history) and a
// bonded pair on the floor sheared past each other (pair history), each with one pair contact
// at most, so that their force sums do not depend on the order of the pair list.
void add_stayers(core::Simulation& sim) {
  sim.add_particle(Vec3(0.0, 0.0, 0.999 * kR), kR, 0, Vec3(0.05, 0.0, 0.0));
  sim.add_particle(Vec3(0.02, 0.02, 0.999 * kR), kR, 0, Vec3(0.0, 0.03, 0.0));
  sim.add_particle(Vec3(0.02 + 2 * kR - kBond, 0.02, 0.999 * kR), kR, 1, Vec3(0.0, -0.01, 0.0));
}

// Grains that leave at different times, sideways and upwards: ids follow the stayers'.
void add_leavers(core::Simulation& sim) {
  sim.add_particle(Vec3(-0.04, 0.0, 0.01), kR, 0, Vec3(-2.0, 0.0, 0.0));
  sim.add_particle(Vec3(0.0, -0.03, 0.02), kR, 1, Vec3(0.0, -1.0, 0.0));
  sim.add_particle(Vec3(0.03, 0.03, 0.03), kR, 1, Vec3(0.0, 0.0, 3.0));
}

std::map<std::uint32_t, std::pair<Vec3, Vec3>> state_by_id(const core::Simulation& sim) {
  std::map<std::uint32_t, std::pair<Vec3, Vec3>> out;
  const auto& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i) out[p.id[i]] = {p.position[i], p.velocity[i]};
  return out;
}

}  // namespace

TEST(LostParticles, ByDefaultLeavingTheDomainStopsTheRun) {
  core::Simulation sim = make_sim(false);
  add_stayers(sim);
  add_leavers(sim);
  try {
    sim.run(20000);
    FAIL() << "no particle left the domain";
  } catch (const core::InstabilityError& e) {
    EXPECT_EQ(e.particle_id, 3u);  // the fastest leaver: 0.01 m at 2 m/s, t ≈ 5 ms
    EXPECT_NEAR(e.time, 0.005, 1e-4);
    EXPECT_NE(std::string(e.what()).find("left the domain"), std::string::npos);
  }
}

// The leavers are removed and counted by material; the stayers' trajectories (floor friction,
// pair contact with history) are bit-identical to a run that never had the leavers.
TEST(LostParticles, RemovedParticlesAreCountedAndTheRestIsUntouched) {
  core::Simulation with = make_sim(true), without = make_sim(true);
  add_stayers(with);
  add_leavers(with);
  add_stayers(without);
  const std::uint64_t steps = 20000;  // 40 ms: every leaver is out by 30 ms
  with.run(steps);
  without.run(steps);
  ASSERT_EQ(with.particles().size(), 3u);
  EXPECT_EQ(with.removed_count(), 3u);
  EXPECT_EQ(with.removed_by_material()[0], 1u);
  EXPECT_EQ(with.removed_by_material()[1], 2u);
  EXPECT_EQ(without.removed_count(), 0u);
  EXPECT_EQ(with.contact_count(), 1u);  // the pair is still bonded: its history was carried
  const auto a = state_by_id(with), b = state_by_id(without);
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [id, s] : b) {
    ASSERT_TRUE(a.count(id)) << "stayer " << id << " was removed";
    EXPECT_EQ(a.at(id).first, s.first) << "position of " << id;
    EXPECT_EQ(a.at(id).second, s.second) << "velocity of " << id;
  }
  // The floor friction acted (the slider slowed down), so the wall slot was in use throughout.
  EXPECT_LT(a.at(0).second.x(), 0.05);
}
