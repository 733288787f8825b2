// MeshWall's per-particle triangle cache changes nothing: grains stirred by a
// turning blade in a closed box follow bit for bit the trajectories they follow
// when every step asks Embree afresh (the cache only skips the BVH walk, and the
// far-wall skipping of Wall::far_from only the particles that cannot reach a
// body within the body's epoch), on one and on two threads.
#include <gtest/gtest.h>

#include "mesh_wall_fixture.hpp"

using namespace wetmix;
using namespace wetmix::testing;

namespace {

struct Outcome {
  std::vector<Vec3> position, velocity, omega;  // by particle id
  std::vector<core::WallLoad> loads;
  std::uint64_t rebuilds = 0;
  std::uint64_t blade_epochs = 0;  // started by the blade's turning or by rebuilds
  std::size_t far_from_blade = 0;  // particles the blade called far at the end
};

Outcome stir(bool cache, int threads) {
  SimSetup setup;
  setup.effect_names = {"hertz_mindlin", "rolling_friction"};
  setup.contact = Contact{0.3, 0.5};
  const auto base = make_sim(setup);
  core::SimulationConfig cfg = base.config();
  cfg.threads = threads;
  core::Simulation run(base.materials(), base.pair_table(), cfg);
  add_stirred_box(run);
  for (const auto& w : run.walls()) dynamic_cast<core::MeshWall&>(*w).use_triangle_cache(cache);
  // Grains on a loose lattice above the blade, thrown down onto it.
  for (int k = 0; k < 300; ++k) {
    const Vec3 x(-0.039 + 0.0065 * (k % 13), -0.039 + 0.0065 * (k / 13 % 13),
                 -0.01 + 0.0065 * (k / 169));
    run.add_particle(x, kSandRadius, 0, Vec3(0, 0, -0.8));
  }
  run.run(3000);
  Outcome o;
  const auto& p = run.particles();
  o.position.resize(p.size());
  o.velocity.resize(p.size());
  o.omega.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    o.position[p.id[i]] = p.position[i];
    o.velocity[p.id[i]] = p.velocity[i];
    o.omega[p.id[i]] = p.omega[i];
  }
  o.loads = run.wall_loads();
  o.rebuilds = run.rebuild_count();
  o.blade_epochs = run.walls()[1]->epoch();
  for (std::size_t i = 0; i < p.size(); ++i) o.far_from_blade += run.walls()[1]->far_from(i);
  return o;
}

void expect_identical(const Outcome& a, const Outcome& b) {
  ASSERT_EQ(a.position.size(), b.position.size());
  for (std::size_t i = 0; i < a.position.size(); ++i) {
    ASSERT_EQ(a.position[i], b.position[i]) << "particle " << i;
    ASSERT_EQ(a.velocity[i], b.velocity[i]) << "particle " << i;
    ASSERT_EQ(a.omega[i], b.omega[i]) << "particle " << i;
  }
  for (std::size_t w = 0; w < a.loads.size(); ++w) {
    EXPECT_EQ(a.loads[w].force, b.loads[w].force);
    EXPECT_EQ(a.loads[w].torque, b.loads[w].torque);
  }
  EXPECT_EQ(a.rebuilds, b.rebuilds);
}

}  // namespace

TEST(MeshWallTriangleCache, SameTrajectoriesAsFreshQueries) {
  const Outcome fresh = stir(false, 1);
  const Outcome cached = stir(true, 1);
  expect_identical(fresh, cached);
  // The run does exercise the walls: the blade carries load, grains were rebuilt around.
  EXPECT_GT(fresh.loads[1].force.norm(), 0.0);
  EXPECT_GT(fresh.rebuilds, 3u);
  // The skipping is exercised: the turning blade ends epochs of its own (more than
  // the rebuilds), and grains away from it were called far.
  EXPECT_GT(cached.blade_epochs, cached.rebuilds);
  EXPECT_GT(cached.far_from_blade, 0u);
  EXPECT_EQ(fresh.far_from_blade, 0u);  // without the cache nothing is claimed
}

TEST(MeshWallTriangleCache, SameTrajectoriesOnTwoThreads) {
  expect_identical(stir(false, 2), stir(true, 2));
}
