// A grain added during a run (a pour) must not disturb the others: no contact's
// history may advance twice in one step, and the new grain falls freely until it
// touches something.
#include <gtest/gtest.h>

#include <cmath>

#include "dem_fixture.hpp"

using namespace wetmix;
using namespace wetmix::testing;

namespace {

constexpr double kR = 0.05, kDt = 4e-6;
constexpr int kSteps = 3000;
const Vec3 kFar(2.0, 0.0, 2.0);  // metres from the stack: it touches nothing for kSteps

// Two glass spheres stacked on a floor, the top one pushed sideways and spun, so
// the floor and the pair both carry tangential springs that are still changing.
core::Simulation sliding_stack() {
  const core::Material glass = material("glass", 5.0e10, 0.3, 2600.0);
  const std::vector<core::Material> mats{glass};
  core::SimulationConfig cfg;
  cfg.dt = kDt;
  cfg.threads = 1;
  core::Simulation sim(mats, pair_table(mats, effects({"hertz_mindlin"}), Contact{0.5, 0.5}), cfg);
  sim.add_wall(std::make_unique<core::PlaneWall>("floor", 0, Vec3::Zero(), Vec3::UnitZ()));
  sim.add_particle(Vec3(0, 0, 0.9999 * kR), kR, 0);
  sim.add_particle(Vec3(0, 0, 2.9997 * kR), kR, 0, Vec3(0.02, 0.0, 0.0), Vec3(0.0, 0.0, 3.0));
  return sim;
}

std::size_t index_of(const core::ParticleStore& p, std::uint32_t id) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.id[i] == id) return i;
  ADD_FAILURE() << "no particle with id " << id;
  return 0;
}

void expect_close(const Vec3& a, const Vec3& b, double scale, const char* what) {
  EXPECT_LE((a - b).norm(), 1e-12 * scale)
      << what << ": " << a.transpose() << " vs " << b.transpose();
}

}  // namespace

// Inserting a far grain halfway changes nothing for the stack: before the fix the
// insertion re-evaluated every force, advancing each tangential spring by
// v_t·dt a second time (the stack's velocities then differed by ~1e-8 relative).
TEST(Insertion, FarGrainLeavesTheOthersUnchanged) {
  auto alone = sliding_stack();
  auto poured = sliding_stack();
  alone.run(kSteps);
  poured.run(kSteps / 2);
  const double t_add = poured.time();
  const auto added = poured.add_particle(kFar, kR, 0);
  poured.run(kSteps / 2);
  ASSERT_EQ(poured.particles().size(), 3u);
  const auto& a = alone.particles();
  const auto& p = poured.particles();
  for (std::uint32_t id : {0u, 1u}) {
    const std::size_t i = index_of(a, id), j = index_of(p, id);
    expect_close(a.position[i], p.position[j], kR, "position");
    expect_close(a.velocity[i], p.velocity[j], a.velocity[i].norm() + 1e-3, "velocity");
    expect_close(a.omega[i], p.omega[j], a.omega[i].norm() + 1e-3, "spin");
  }
  // The new grain falls freely; velocity Verlet is exact under constant
  // acceleration: z = z0 − g t²/2, v = −g t.
  const std::size_t k = index_of(p, added);
  const double t = poured.time() - t_add, g = 9.81;
  EXPECT_NEAR(p.position[k].z(), kFar.z() - 0.5 * g * t * t, 1e-11);
  EXPECT_NEAR(p.velocity[k].z(), -g * t, 1e-12);
  EXPECT_NEAR(p.position[k].x(), kFar.x(), 1e-15);
}
