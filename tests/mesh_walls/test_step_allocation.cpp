// A step that does not rebuild the neighbour list allocates nothing (issue 9:
// "no allocation in the step loop"): grains stirred by a turning blade in a
// closed box, over a floor plane, through the SIMD pair batch and through the
// one-contact path, on one and on two threads. Counted by replacing the global
// operator new in this test executable (tests/allocation_counter.hpp). A
// rebuild may grow a list past its largest size so far: steps with a rebuild
// are counted apart and only reported (here a few allocations in 29 rebuilds,
// while the bed still settles).
#include <gtest/gtest.h>

#include <cmath>

#include "../allocation_counter.hpp"
#include "mesh_wall_fixture.hpp"

using namespace wetmix;
using namespace wetmix::testing;

namespace {

struct Counted {
  long quiet_steps = 0, quiet_allocations = 0;  // steps without a rebuild
  long rebuild_steps = 0, rebuild_allocations = 0;
};

core::Simulation stirred_box(int threads, bool batched) {
  SimSetup setup;
  setup.effect_names = {"hertz_mindlin", "rolling_friction"};
  setup.contact = Contact{0.3, 0.5, 0.1};
  const auto base = make_sim(setup);
  core::SimulationConfig cfg = base.config();
  cfg.threads = threads;
  cfg.batched_contacts = batched;
  core::Simulation run(base.materials(), base.pair_table(), cfg);
  add_stirred_box(run);
  // A floor under the box that no grain reaches: asked, proven far, skipped.
  run.add_wall(plane_wall(Vec3(0, 0, -0.2), Vec3::UnitZ()));
  // Grains on a lattice 0.01 mm apart resting on the box's floor, none inside
  // the blade: gravity closes the gaps within the warm-up.
  const double gap = 2 * kSandRadius + 1e-5;
  for (int k = 0; k < 17 * 17 * 3; ++k) {
    const Vec3 x(-0.04 + gap * (k % 17), -0.04 + gap * (k / 17 % 17),
                 -0.05 + kSandRadius + gap * (k / 289));
    if (std::abs(x.y()) < 0.003 + kSandRadius && std::abs(x.x()) < 0.04 + kSandRadius) continue;
    run.add_particle(x, kSandRadius, 0);
  }
  return run;
}

Counted count_steps(core::Simulation& run, int warmup, int steps) {
  run.run(warmup);  // grows every list, cache and scratch buffer
  Counted c;
  for (int s = 0; s < steps; ++s) {
    const std::uint64_t rebuilds = run.rebuild_count();
    const long before = allocation_count.load();
    run.step();
    const long made = allocation_count.load() - before;
    if (run.rebuild_count() == rebuilds)
      ++c.quiet_steps, c.quiet_allocations += made;
    else
      ++c.rebuild_steps, c.rebuild_allocations += made;
  }
  return c;
}

void expect_quiet_steps_allocate_nothing(int threads, bool batched) {
  core::Simulation run = stirred_box(threads, batched);
  const Counted c = count_steps(run, 1500, 1500);
  // The window must hold both kinds of step, grains at walls and touching pairs.
  ASSERT_GT(c.quiet_steps, 1000);
  ASSERT_GT(c.rebuild_steps, 0);
  EXPECT_GT(run.contact_count(), 100u);
  EXPECT_EQ(c.quiet_allocations, 0) << "over " << c.quiet_steps << " steps without a rebuild";
  std::printf(
      "threads %d %s: %ld steps without a rebuild, %ld allocations; %ld rebuilds, %ld "
      "allocations\n",
      threads, batched ? "batched" : "one contact at a time", c.quiet_steps, c.quiet_allocations,
      c.rebuild_steps, c.rebuild_allocations);
}

}  // namespace

TEST(StepAllocation, BatchedOneThread) {
  expect_quiet_steps_allocate_nothing(1, true);
}
TEST(StepAllocation, BatchedTwoThreads) {
  expect_quiet_steps_allocate_nothing(2, true);
}
TEST(StepAllocation, OneContactPathOneThread) {
  expect_quiet_steps_allocate_nothing(1, false);
}
