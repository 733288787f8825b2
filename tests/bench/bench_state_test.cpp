// The bench state (bench/bench_state.hpp) carries a simulation's particles exactly: written and
// read back it is the captured state bit for bit, and the one made from a checkpoint by
// scripts/bench_state_from_checkpoint.py is the state captured at the checkpoint's moment (ids
// sorted, as after the core's spatial sort array order and id order differ).
#include "bench_state.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "checkpoint_scene.hpp"
#include "io/checkpoint.hpp"
#include "io_test_support.hpp"

using namespace wetmix;
using namespace wetmix::testing;

namespace {

const Eigen::AlignedBox3d kBox(core::Vec3(-0.05, -0.05, -0.01), core::Vec3(0.11, 0.11, 0.2));

// Three layers poured onto the floor and stepped until they touch and spin: ids and array
// order differ after the rebuilds' sort.
std::unique_ptr<core::Simulation> settled_scene() {
  auto sim = empty_scene(1);
  pour(*sim, 3, 7);
  sim->run(3000);
  return sim;
}

void expect_same_state(const bench::BenchState& a, const bench::BenchState& b, double density_tol) {
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.types, b.types);
  EXPECT_EQ(a.box.min(), b.box.min());
  EXPECT_EQ(a.box.max(), b.box.max());
  ASSERT_EQ(a.position.size(), b.position.size());
  for (std::size_t i = 0; i < a.position.size(); ++i) {
    EXPECT_EQ(a.position[i], b.position[i]) << "particle " << i;
    EXPECT_EQ(a.velocity[i], b.velocity[i]) << "particle " << i;
    EXPECT_EQ(a.omega[i], b.omega[i]) << "particle " << i;
    EXPECT_EQ(a.radius[i], b.radius[i]) << "particle " << i;
    EXPECT_EQ(a.material[i], b.material[i]) << "particle " << i;
    EXPECT_NEAR(a.density[i], b.density[i], density_tol * a.density[i]) << "particle " << i;
  }
}

}  // namespace

TEST(BenchState, WrittenAndReadBackIsTheCapturedState) {
  TempDir dir;
  auto sim = settled_scene();
  const bench::BenchState captured = bench::capture_state(*sim, kBox);
  // Into a folder not made yet, as build/bench_states/ on a fresh build.
  const auto file = dir.path() / "bench_states" / "state.data";
  bench::write_state(captured, file);
  expect_same_state(captured, bench::read_state(file), 0.0);
}

TEST(BenchState, FromACheckpointIsTheStateCapturedThen) {
  TempDir dir;
  auto sim = settled_scene();
  // The sort has moved the particles: array order is not id order.
  const auto& id = sim->particles().id;
  ASSERT_FALSE(std::is_sorted(id.begin(), id.end()));
  io::write_checkpoint(dir.path() / "checkpoint.h5", *sim, io::RunState{"fp", {}});
  std::ofstream(dir.path() / "case.toml")
      << "[simulation]\ndomain = [[-0.05, -0.05, -0.01], [0.11, 0.11, 0.2]]\n";
  const std::string cmd =
      "/usr/bin/python3 '" WETMIX_SOURCE_DIR "/scripts/bench_state_from_checkpoint.py' '" +
      (dir.path() / "checkpoint.h5").string() + "' '" + (dir.path() / "state.data").string() +
      "' --case '" + (dir.path() / "case.toml").string() + "' > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  // The density is m / (4/3 π R³) in both, in Python and in C++: equal to round-off.
  expect_same_state(bench::capture_state(*sim, kBox), bench::read_state(dir.path() / "state.data"),
                    1e-14);
}
