// The resume contract: run N steps, checkpoint, run N more; a fresh simulation
// loaded from the checkpoint and run N steps holds bit-identical arrays
// (memcmp), with 1 and with 2 threads. Wiping the loaded contact history makes
// the runs differ, so the comparison does see the history.
#include "io/checkpoint.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <sstream>

#include "checkpoint_scene.hpp"
#include "io/state_bytes.hpp"
#include "io_test_support.hpp"

using namespace wetmix;
using namespace wetmix::testing;

namespace {

// 5000 steps (34 ms) put the lowest layer on the floor with ~35 touching pairs.
constexpr std::uint64_t kSteps = 5000;

template <class T>
bool same_bytes(const std::vector<T>& x, const std::vector<T>& y) {
  return x.size() == y.size() &&
         (x.empty() || std::memcmp(x.data(), y.data(), x.size() * sizeof(T)) == 0);
}

// States hold padding (a bool before a double): compare their packed leaves.
template <class Get>
std::vector<std::uint8_t> packed(std::size_t n, Get state_of) {
  std::vector<std::uint8_t> bytes;
  for (std::size_t k = 0; k < n; ++k) {
    const auto& s = state_of(k);
    const std::size_t at = bytes.size();
    bytes.resize(at + io::packed_size(s));
    io::pack(s, bytes.data() + at);
  }
  return bytes;
}

void expect_identical(core::Simulation& a, core::Simulation& b) {
  EXPECT_EQ(a.time(), b.time());
  EXPECT_EQ(a.step_count(), b.step_count());
  const auto &p = a.particles(), &q = b.particles();
  EXPECT_TRUE(same_bytes(p.position, q.position));
  EXPECT_TRUE(same_bytes(p.velocity, q.velocity));
  EXPECT_TRUE(same_bytes(p.omega, q.omega));
  EXPECT_TRUE(same_bytes(p.velocity_predicted, q.velocity_predicted));
  EXPECT_TRUE(same_bytes(p.omega_predicted, q.omega_predicted));
  EXPECT_TRUE(same_bytes(p.force, q.force));
  EXPECT_TRUE(same_bytes(p.torque, q.torque));
  EXPECT_TRUE(same_bytes(p.rolling_torque, q.rolling_torque));
  EXPECT_TRUE(same_bytes(p.rolling_resistance, q.rolling_resistance));
  EXPECT_TRUE(same_bytes(p.radius, q.radius));
  EXPECT_TRUE(same_bytes(p.mass, q.mass));
  EXPECT_TRUE(same_bytes(p.inertia, q.inertia));
  EXPECT_TRUE(same_bytes(p.inv_mass, q.inv_mass));
  EXPECT_TRUE(same_bytes(p.inv_inertia, q.inv_inertia));
  EXPECT_TRUE(same_bytes(p.material, q.material));
  EXPECT_TRUE(same_bytes(p.id, q.id));
  EXPECT_EQ(p.next_id, q.next_id);
  const auto &l = a.pair_list(), &m = b.pair_list();
  EXPECT_TRUE(same_bytes(l.pairs, m.pairs));
  EXPECT_TRUE(same_bytes(l.holds_state, m.holds_state));
  EXPECT_EQ(packed(l.size(), [&](std::size_t k) { return l.history.get(k); }),
            packed(m.size(), [&](std::size_t k) { return m.history.get(k); }));
  const auto &s = a.wall_slots(), &t = b.wall_slots();
  ASSERT_EQ(s.size(), t.size());
  for (std::size_t k = 0; k < s.size(); ++k) {
    EXPECT_EQ(s[k].wall, t[k].wall);
    EXPECT_EQ(std::memcmp(s[k].normal.data(), t[k].normal.data(), sizeof(core::Vec3)), 0);
  }
  EXPECT_EQ(packed(s.size(), [&](std::size_t k) { return s[k].state; }),
            packed(t.size(), [&](std::size_t k) { return t[k].state; }));
  EXPECT_TRUE(same_bytes(a.reference_positions(), b.reference_positions()));
}

std::size_t wall_contacts(core::Simulation& sim) {
  std::size_t n = 0;
  for (const auto& slot : sim.wall_slots()) n += slot.wall >= 0;
  return n;
}

class CheckpointResume : public ::testing::TestWithParam<int> {};

}  // namespace

TEST_P(CheckpointResume, ContinuesBitIdentically) {
  const int threads = GetParam();
  TempDir dir;
  const auto path = dir.path() / "checkpoint.h5";
  auto uninterrupted = empty_scene(threads);
  pour(*uninterrupted, 3, 5);
  uninterrupted->run(kSteps);
  ASSERT_GT(uninterrupted->contact_count(), 30u) << "the scene must have particle contacts";
  ASSERT_GT(wall_contacts(*uninterrupted), 30u) << "and floor contacts";

  std::mt19937_64 rng(42);
  rng.discard(1000);
  std::ostringstream rng_text;
  rng_text << rng;
  const io::RunState run{"fp-A",
                         {{"next_output_time", 0.1 + 0.2},
                          {"frame_index", 3.0},
                          {"fill_progress", 0.625},
                          {"rng", rng_text.str()}}};
  io::write_checkpoint(path, *uninterrupted, run);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "checkpoint.h5.tmp"));
  const auto rebuilds = uninterrupted->rebuild_count();
  uninterrupted->run(kSteps);
  EXPECT_GT(uninterrupted->rebuild_count(), rebuilds) << "resume must cross a list rebuild";

  auto resumed = empty_scene(threads);
  io::RunState loaded{"fp-A", {}};
  io::load_checkpoint(path, *resumed, loaded);
  EXPECT_EQ(loaded.values, run.values);
  EXPECT_EQ(resumed->step_count(), kSteps);
  resumed->run(kSteps);
  expect_identical(*uninterrupted, *resumed);

  auto forgetful = empty_scene(threads);
  io::load_checkpoint(path, *forgetful, loaded);
  auto& forgotten = forgetful->pair_list().history;
  forgotten.assign(forgotten.size());
  forgetful->run(kSteps);
  EXPECT_FALSE(same_bytes(uninterrupted->particles().position, forgetful->particles().position))
      << "losing the tangential springs must change the trajectory";
}

// Grains poured after the checkpoint (a fill at a rate) join both runs the same way: the
// checkpoint leaves out the predicted velocities, which no force reads before the next drift
// sets them, so an insertion must not evaluate forces (that would read them). A layer of 100
// grains ~10 mm above the settled bed, falling onto it.
TEST_P(CheckpointResume, AGrainPouredAfterTheResumeContinuesBitIdentically) {
  const int threads = GetParam();
  TempDir dir;
  const auto path = dir.path() / "checkpoint.h5";
  auto add_layer = [](core::Simulation& sim) {
    for (int y = 0; y < 10; ++y)
      for (int x = 0; x < 10; ++x)
        sim.add_particle(core::Vec3(0.006 * x, 0.006 * y, 0.03), 0.0024, (x + y) % 2,
                         core::Vec3(0.0, 0.0, -0.5));
  };
  auto uninterrupted = empty_scene(threads);
  pour(*uninterrupted, 3, 5);
  uninterrupted->run(kSteps);
  io::write_checkpoint(path, *uninterrupted, io::RunState{"fp-A", {}});
  add_layer(*uninterrupted);
  const double t_pour = uninterrupted->time();
  uninterrupted->run(kSteps);
  // The layer landed: some new grain is no longer in free fall, v_z = −0.5 m/s − g t.
  const auto& p = uninterrupted->particles();
  const double free_fall = -0.5 - 9.81 * (uninterrupted->time() - t_pour);
  int landed = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    landed += p.id[i] >= 300 && std::abs(p.velocity[i].z() - free_fall) > 1e-3;
  ASSERT_GT(landed, 10);

  auto resumed = empty_scene(threads);
  io::RunState loaded{"fp-A", {}};
  io::load_checkpoint(path, *resumed, loaded);
  add_layer(*resumed);
  resumed->run(kSteps);
  expect_identical(*uninterrupted, *resumed);
}

INSTANTIATE_TEST_SUITE_P(Threads, CheckpointResume, ::testing::Values(1, 2),
                         [](const auto& param_info) {
                           return std::to_string(param_info.param) + "_threads";
                         });
