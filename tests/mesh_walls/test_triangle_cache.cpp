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
  std::uint64_t blade_epochs = 0;  // the first at the set-up, then one per drift limit
  std::uint64_t removed = 0;       // grains that left the domain (`removing`)
  std::size_t far_from_blade = 0;  // particles the blade called far at the end
};

// `rest_steps` > 0: the blade stays at rest for that many steps, then turns
// (the state at the end of the rest goes to `at_rest`). `removing`: grains of
// two sizes, those falling past the blade below z = -0.022 m removed (the walls' caches then follow
// the removal as well as the sort at each rebuild).
Outcome stir(bool cache, int threads, int rest_steps = 0, Outcome* at_rest = nullptr,
             bool removing = false) {
  SimSetup setup;
  setup.effect_names = {"hertz_mindlin", "rolling_friction"};
  setup.contact = Contact{0.3, 0.5};
  const auto base = make_sim(setup);
  core::SimulationConfig cfg = base.config();
  cfg.threads = threads;
  if (removing) {
    cfg.domain = Eigen::AlignedBox3d(Vec3(-1.0, -1.0, -0.022), Vec3(1.0, 1.0, 1.0));
    cfg.remove_outside = true;
  }
  core::Simulation run(base.materials(), base.pair_table(), cfg);
  // Half a step past the rest's last step, so that its last pose is still the first.
  add_stirred_box(run, rest_steps > 0 ? (rest_steps + 0.5) * cfg.dt : 0.0);
  for (const auto& w : run.walls()) dynamic_cast<core::MeshWall&>(*w).use_triangle_cache(cache);
  // Grains on a loose lattice above the blade, thrown down onto it.
  for (int k = 0; k < 300; ++k) {
    const Vec3 x(-0.039 + 0.0065 * (k % 13), -0.039 + 0.0065 * (k / 13 % 13),
                 -0.01 + 0.0065 * (k / 169));
    run.add_particle(x, removing && k % 3 == 0 ? 1.3 * kSandRadius : kSandRadius, 0,
                     Vec3(0, 0, -0.8));
  }
  auto outcome = [&run] {
    Outcome o;
    const auto& p = run.particles();
    // By id, over all the grains ever added (removed ones stay at zero).
    std::size_t ids = 0;
    for (std::size_t i = 0; i < p.size(); ++i) ids = std::max<std::size_t>(ids, p.id[i] + 1);
    o.position.assign(ids, Vec3::Zero());
    o.velocity.assign(ids, Vec3::Zero());
    o.omega.assign(ids, Vec3::Zero());
    for (std::size_t i = 0; i < p.size(); ++i) {
      o.position[p.id[i]] = p.position[i];
      o.velocity[p.id[i]] = p.velocity[i];
      o.omega[p.id[i]] = p.omega[i];
    }
    o.loads = run.wall_loads();
    o.rebuilds = run.rebuild_count();
    o.blade_epochs = run.walls()[1]->epoch();
    o.removed = run.removed_count();
    for (std::size_t i = 0; i < p.size(); ++i) o.far_from_blade += run.walls()[1]->far_from(i);
    return o;
  };
  if (rest_steps > 0) {
    run.run(rest_steps);
    if (at_rest) *at_rest = outcome();
  }
  run.run(3000 - rest_steps);
  return outcome();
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
  // The skipping is exercised: the turning blade ends epochs (more than there were
  // rebuilds), and grains away from it were called far.
  EXPECT_GT(cached.blade_epochs, cached.rebuilds);
  EXPECT_GT(cached.far_from_blade, 0u);
  EXPECT_EQ(fresh.far_from_blade, 0u);  // without the cache nothing is claimed
}

TEST(MeshWallTriangleCache, SameTrajectoriesOnTwoThreads) {
  expect_identical(stir(false, 2), stir(true, 2));
}

// A body at rest when its epoch begins ends the epoch as soon as it moves
// (MeshWall::kRestingDrift), so its far claims may reach only a skin beyond
// the search: the blade rests while the grains land on it, then turns among them.
TEST(MeshWallTriangleCache, BodyStartingToTurnAmongGrainsItCalledFar) {
  Outcome fresh_rest, cached_rest;
  const Outcome fresh = stir(false, 1, 1500, &fresh_rest);
  const Outcome cached = stir(true, 1, 1500, &cached_rest);
  expect_identical(fresh_rest, cached_rest);
  expect_identical(fresh, cached);
  // At rest the blade ends no epoch: the set-up's lasts through every rebuild.
  EXPECT_GT(cached_rest.rebuilds, 1u);
  EXPECT_EQ(cached_rest.blade_epochs, 1u);
  // The grains lie on the blade when it starts, and it then ends epochs.
  EXPECT_GT(fresh_rest.loads[1].force.norm(), 0.0);
  EXPECT_GT(cached.blade_epochs, cached_rest.blade_epochs + 5);
}

// Grains of two sizes flung out of the domain: the caches follow each removal and
// sort (a cache, or a far claim, on the wrong grain would change its contacts).
TEST(MeshWallTriangleCache, SameTrajectoriesWhileGrainsAreRemoved) {
  const Outcome fresh = stir(false, 1, 0, nullptr, true);
  const Outcome cached = stir(true, 1, 0, nullptr, true);
  EXPECT_GT(fresh.removed, 10u);
  EXPECT_EQ(fresh.removed, cached.removed);
  expect_identical(fresh, cached);
  EXPECT_GT(cached.far_from_blade, 0u);
}

TEST(MeshWallTriangleCache, BodyStartingToTurnOnTwoThreads) {
  expect_identical(stir(false, 2, 1500), stir(true, 2, 1500));
}

// The rule itself: a grain 2.5 skins clear of a plate (beyond its radius) is
// called far by the plate at rest, not by the same plate moving (a skin of its
// own drift in an epoch, twice); 3.5 skins clear, by both.
TEST(MeshWallTriangleCache, FarClaimsReachASkinAtRestThreeMoving) {
  const double skin = 0.0015, r = kSandRadius;
  for (const bool moving : {false, true}) {
    geometry::MotionTimeline motion;
    if (moving) motion.add(geometry::Translate{.velocity = Vec3(0.0, 0.0, 1e-3)});
    auto wall = mesh_wall(square_plate(0.05, 4), motion);
    wall->update(0.1);  // mid-motion (at its start the twist may still be zero)
    wall->reset_particles(2, skin);
    core::WallHit hits[4];
    EXPECT_EQ(wall->find_for(0, Vec3(0.001, 0.002, 1e-4 + r + 2.5 * skin), r, 0.0, hits, 4), 0);
    EXPECT_EQ(wall->find_for(1, Vec3(0.001, 0.002, 1e-4 + r + 3.5 * skin), r, 0.0, hits, 4), 0);
    EXPECT_EQ(wall->far_from(0), !moving) << (moving ? "moving" : "at rest");
    EXPECT_TRUE(wall->far_from(1)) << (moving ? "moving" : "at rest");
  }
}

// Why a resting body's epoch must end as soon as it moves: a grain 1.2 skins
// clear of a plate at rest is called far; the plate then rises 0.9 skin (less
// than a moving body's epoch allows) and the grain sinks 0.4 skin (less than the
// half skin of the list's rule): they touch, so the claim must be gone.
TEST(MeshWallTriangleCache, FarClaimOfABodyAtRestEndsWhenItMoves) {
  const double skin = 0.0015, r = kSandRadius;
  geometry::MotionTimeline motion;
  motion.add(
      geometry::Translate{.velocity = Vec3(0.0, 0.0, 0.9 * skin), .start = 1.0, .stop = 2.0});
  auto wall = mesh_wall(square_plate(0.05, 4), motion);
  wall->update(0.0);
  wall->reset_particles(1, skin);
  core::WallHit hits[4];
  const Vec3 x0(0.001, 0.002, r + 1.2 * skin);
  ASSERT_EQ(wall->find_for(0, x0, r, 0.0, hits, 4), 0);
  ASSERT_TRUE(wall->far_from(0));
  wall->update(2.0);
  const bool claimed = wall->far_from(0);
  EXPECT_EQ(wall->find_for(0, x0 - Vec3(0.0, 0.0, 0.4 * skin), r, 0.0, hits, 4), 1);
  EXPECT_FALSE(claimed);  // a claim still standing would have skipped that contact
}

// A plate at rest (z = 0) that has called sand grain 0, at x, far.
std::unique_ptr<core::MeshWall> plate_at_rest_claiming(const Vec3& x, double skin) {
  auto wall = mesh_wall(square_plate(0.05, 4));
  wall->update(0.0);
  wall->reset_particles(1, skin);
  core::WallHit hits[4];
  EXPECT_EQ(wall->find_for(0, x, kSandRadius, 0.0, hits, 4), 0);
  EXPECT_TRUE(wall->far_from(0));
  return wall;
}

// A far claim passes a rebuild only while the new reference lies within half a
// skin of where it was gathered: a grain 1.2 skins clear of a plate at rest,
// called far, sinks 0.49 skin in every list (within the Verlet rule). Whenever
// the claim stands after a rebuild, the grain must stay clear through the next
// list (it may move half a skin more); the third list would reach the plate.
TEST(MeshWallTriangleCache, FarClaimPassesARebuildOnlyWithinHalfASkin) {
  const double skin = 0.0015, r = kSandRadius;
  Vec3 x(0.001, 0.002, r + 1.2 * skin);
  const auto wall = plate_at_rest_claiming(x, skin);
  const std::vector<std::uint32_t> same{0};
  const std::vector<double> radii{r};
  std::vector<bool> kept;
  for (int list = 1; list <= 3; ++list) {
    x.z() -= 0.49 * skin;
    std::uint32_t far = 0;
    const std::vector<Vec3> at{x};
    wall->renumber_particles({same, at, radii, 0.0, skin, &far, 1u << 3});
    kept.push_back(far != 0);
    EXPECT_EQ(far != 0, wall->far_from(0)) << "list " << list;
    if (far != 0) {
      EXPECT_GT(x.z() - r - 0.5 * skin, 0.0) << "list " << list;
    }
  }
  EXPECT_EQ(kept, (std::vector<bool>{true, false, false}));
}

// A moving body's claim passes a rebuild while the grain, in the body's frame,
// lies within half a skin of where it was asked: a grain 3.5 skins clear of a
// plate that rises (the grain still) is claimed, kept after the plate rose 0.4
// skin, dropped after 0.9 (both within the epoch's skin of drift).
TEST(MeshWallTriangleCache, FarClaimOfAMovingBodyPassesWithinHalfASkinOfItsFrame) {
  const double skin = 0.0015, r = kSandRadius, speed = 1e-3;
  geometry::MotionTimeline motion;
  motion.add(geometry::Translate{.velocity = Vec3(0.0, 0.0, speed)});
  auto wall = mesh_wall(square_plate(0.05, 4), motion);
  wall->update(0.1);
  wall->reset_particles(1, skin);
  core::WallHit hits[4];
  const Vec3 x(0.001, 0.002, 0.1 * speed + r + 3.5 * skin);
  ASSERT_EQ(wall->find_for(0, x, r, 0.0, hits, 4), 0);
  ASSERT_TRUE(wall->far_from(0));
  const std::uint64_t epoch = wall->epoch();
  const std::vector<std::uint32_t> same{0};
  const std::vector<Vec3> at{x};
  const std::vector<double> radii{r};
  for (const double rise : {0.4, 0.9}) {
    wall->update(0.1 + rise * skin / speed);
    ASSERT_EQ(wall->epoch(), epoch) << rise;
    std::uint32_t far = 0;
    wall->renumber_particles({same, at, radii, 0.0, skin, &far, 1u});
    EXPECT_EQ(far != 0, rise < 0.5) << rise;
    EXPECT_EQ(wall->far_from(0), rise < 0.5) << rise;
  }
  // Asked afresh, 2.6 skins clear: no contact, and too near for a moving body's claim.
  EXPECT_EQ(wall->find_for(0, x, r, 0.0, hits, 4), 0);
  EXPECT_FALSE(wall->far_from(0));
}

// The caches follow their particles through a renumbering: after two grains
// swap indices (and a third joins), each finds what Embree finds for it.
TEST(MeshWallTriangleCache, CachesFollowTheirParticles) {
  const double skin = 0.0015, r = kSandRadius;
  auto wall = mesh_wall(square_plate(0.05, 4));
  wall->update(0.0);
  wall->reset_particles(2, skin);
  const Vec3 touching(0.001, 0.002, 0.9 * r), clear(0.02, 0.01, r + 2.0 * skin);
  core::WallHit hits[4], fresh[4];
  ASSERT_EQ(wall->find_for(0, touching, r, 0.0, hits, 4), 1);
  ASSERT_EQ(wall->find_for(1, clear, r, 0.0, hits, 4), 0);
  ASSERT_TRUE(wall->far_from(1));
  std::uint32_t far[3] = {0, 0, 0};
  const Vec3 joining(-0.01, 0.0, 0.95 * r);
  const std::vector<std::uint32_t> order{1, 2, 0};
  const std::vector<Vec3> positions{clear, joining, touching};
  const std::vector<double> radii{r, r, r};
  wall->renumber_particles({order, positions, radii, 0.0, skin, far, 1u});
  EXPECT_EQ(far[0], 1u);  // the clear grain's claim, now at index 0
  EXPECT_EQ(far[1] | far[2], 0u);
  EXPECT_TRUE(wall->far_from(0));
  EXPECT_FALSE(wall->far_from(2));
  const Vec3 at[3] = {clear, joining, touching};
  for (int k = 0; k < 3; ++k) {
    const int n = wall->find_for(k, at[k], r, 0.0, hits, 4);
    ASSERT_EQ(n, wall->find(at[k], r, 0.0, fresh, 4)) << k;
    for (int h = 0; h < n; ++h) {
      EXPECT_EQ(hits[h].normal, fresh[h].normal);
      EXPECT_EQ(hits[h].distance, fresh[h].distance);
    }
  }
}

// A cache answers only for grains it was gathered for: the far claim of a sand
// grain does not pass to a larger grain renumbered onto its index.
TEST(MeshWallTriangleCache, FarClaimDoesNotPassToALargerGrain) {
  const double skin = 0.0015, r = kSandRadius;
  const Vec3 x(0.001, 0.002, r + 1.2 * skin);
  const auto wall = plate_at_rest_claiming(x, skin);
  const std::vector<std::uint32_t> same{0};
  const std::vector<Vec3> at{x};
  for (const double radius : {r, 1.3 * r}) {
    std::uint32_t far = 0;
    wall->renumber_particles({same, at, {radius}, 0.0, skin, &far, 1u});
    EXPECT_EQ(far, radius == r ? 1u : 0u) << radius;
  }
}
