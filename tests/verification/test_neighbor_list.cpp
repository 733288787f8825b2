// The Verlet list against brute force: every pair closer than R_i + R_j + extra is listed exactly
// once, oriented lower id first, and no other pair is; for a bidisperse cloud like the mixer's
// (5 mm sand, 12 mm pebbles), clustered and with a stray grain far away (the grid's cell count is
// bounded), on one and two threads. The history carrier hands each pair's state to the same two
// ids after the particles are reordered. The pairs come in blocks of PairList::kBlock lower
// indices, in block order (the force loop's partition needs it), the pairs touching at the build
// first within each block, each group by lower index; the same list on any thread count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "core/neighbor_list.hpp"

using namespace wetmix;
using core::Vec3;

namespace {

core::ParticleStore bidisperse_cloud(unsigned seed, bool stray) {
  core::ParticleStore s;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 3000; ++k) {
    const double r = u(rng) < 0.1 ? 0.006 : 0.0025;
    // Denser near the origin: cells of very different occupancy.
    const double scale = u(rng) < 0.5 ? 0.05 : 0.15;
    s.add(Vec3(scale * u(rng), scale * u(rng), 0.1 * u(rng)), r, 2500.0, r > 0.003 ? 1 : 0);
  }
  if (stray) s.add(Vec3(40.0, -25.0, 3.0), 0.0025, 2500.0, 0);
  return s;
}

using IdPair = std::pair<std::uint32_t, std::uint32_t>;

std::set<IdPair> brute_force(const core::ParticleStore& s, double extra) {
  std::set<IdPair> out;
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      const double cut = s.radius[i] + s.radius[j] + extra;
      if ((s.position[i] - s.position[j]).squaredNorm() < cut * cut)
        out.insert({std::min(s.id[i], s.id[j]), std::max(s.id[i], s.id[j])});
    }
  return out;
}

// Cells sized for the pebbles, as Simulation::rebuild sizes them (2 R_max + extra).
void expect_exact_list(bool stray, int threads, double cell_radius) {
  core::ParticleStore s = bidisperse_cloud(11, stray);
  const double extra = 0.0015;
  const std::set<IdPair> expected = brute_force(s, extra);
  core::NeighborGrid grid;
  grid.sort(s, 2.0 * cell_radius + extra);
  core::PairList list;
  grid.build_pairs(s, extra, threads, list);
  std::set<IdPair> listed;
  std::uint32_t block = 0, last_lower = 0;
  bool touching = true;
  std::size_t touching_count = 0;
  for (const auto& [a, b] : list.pairs) {
    const std::uint32_t lower = std::min(a, b);
    ASSERT_GE(lower / core::PairList::kBlock, block) << "blocks out of order";
    if (lower / core::PairList::kBlock > block)
      block = lower / core::PairList::kBlock, touching = true, last_lower = 0;
    const double r = s.radius[a] + s.radius[b];
    const bool now = (s.position[a] - s.position[b]).squaredNorm() < r * r;
    ASSERT_TRUE(touching || !now) << "a touching pair after the block's apart ones";
    if (touching && !now) touching = false, last_lower = 0;
    ASSERT_GE(lower, last_lower) << "a group not ordered by lower index";
    last_lower = lower;
    touching_count += now;
    ASSERT_LT(s.id[a], s.id[b]) << "pair not oriented lower id first";
    ASSERT_TRUE(listed.insert({s.id[a], s.id[b]}).second) << "pair listed twice";
  }
  EXPECT_GT(touching_count, 100u);  // both groups are exercised
  EXPECT_LT(touching_count + 100, list.size());
  core::PairList other;
  grid.build_pairs(s, extra, threads == 1 ? 2 : 1, other);
  EXPECT_EQ(other.pairs, list.pairs) << "the list depends on the thread count";
  EXPECT_GT(expected.size(), 3000u);  // a dense cloud: the test has pairs to find
  EXPECT_EQ(listed, expected);
}

}  // namespace

TEST(NeighborList, BidisperseCloudMatchesBruteForce) {
  expect_exact_list(false, 1, 0.006);
}
TEST(NeighborList, BidisperseCloudWithStrayGrainMatchesBruteForceOnTwoThreads) {
  expect_exact_list(true, 2, 0.006);
}

// Continuous sizes (no two radii equal).
TEST(NeighborList, PolydisperseCloudMatchesBruteForce) {
  core::ParticleStore s;
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 2000; ++k)
    s.add(Vec3(0.1 * u(rng), 0.1 * u(rng), 0.05 * u(rng)), 0.001 + 0.006 * u(rng), 2500.0, 0);
  const double extra = 0.001;
  const std::set<IdPair> expected = brute_force(s, extra);
  core::NeighborGrid grid;
  grid.sort(s, 2.0 * 0.007 + extra);
  core::PairList list;
  grid.build_pairs(s, extra, 2, list);
  std::set<IdPair> listed;
  for (const auto& [a, b] : list.pairs) listed.insert({s.id[a], s.id[b]});
  EXPECT_EQ(listed.size(), list.size()) << "a pair listed twice";
  EXPECT_EQ(listed, expected);
}

// A bar of sand long along y (a mixer's charge along its shaft): the sort makes the longest
// extent vary slowest, so the particles come in order of their y cell, and a cut between two
// index ranges (the threads' parts) crosses the bar's smallest section; the list stays exact.
TEST(NeighborList, SortPutsTheLongestExtentSlowest) {
  core::ParticleStore s;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 3000; ++k)
    s.add(Vec3(0.06 * u(rng), 0.5 * u(rng), 0.04 * u(rng)), 0.0025, 2500.0, 0);
  const double extra = 0.0015, cell = 2 * 0.0025 + extra;
  const std::set<IdPair> expected = brute_force(s, extra);
  core::NeighborGrid grid;
  grid.sort(s, cell);
  double y_min = s.position[0].y();
  for (const auto& x : s.position) y_min = std::min(y_min, x.y());
  const auto y_cell = [&](std::size_t i) { return std::floor((s.position[i].y() - y_min) / cell); };
  for (std::size_t i = 1; i < s.size(); ++i)
    ASSERT_LE(y_cell(i - 1), y_cell(i)) << "particle " << i << " out of y order";
  core::PairList list;
  grid.build_pairs(s, extra, 2, list);
  std::set<IdPair> listed;
  for (const auto& [a, b] : list.pairs) listed.insert({s.id[a], s.id[b]});
  EXPECT_EQ(listed, expected);
}

// Each pair gets a state naming its two ids; after a reorder and a new build, every pair found
// again carries the state of its own two ids, and new pairs start empty.
TEST(NeighborList, HistoryFollowsTheIdsThroughAReorder) {
  core::ParticleStore s = bidisperse_cloud(5, false);
  const double extra = 0.0015, cell = 2 * 0.006 + extra;
  core::NeighborGrid grid;
  grid.sort(s, cell);
  core::PairList list;
  grid.build_pairs(s, extra, 1, list);
  list.history.assign(list.size());
  list.holds_state.assign(list.size(), 0);
  const auto tag = [](std::uint32_t a, std::uint32_t b) { return 1e-3 * a + 1e-9 * b; };
  std::size_t kept = 0;
  for (std::size_t p = 0; p < list.size(); ++p) {
    if (p % 3 == 0) continue;  // a third of the listed pairs are not in contact
    const auto [a, b] = list.pairs[p];
    std::get<0>(list.history.at(p)).spring.x() = tag(s.id[a], s.id[b]);
    list.holds_state[p] = 1;
    ++kept;
  }
  core::HistoryCarrier carrier;
  carrier.save(s, list);
  for (auto& x : s.position) x += 0.0005 * Vec3::Random();  // move, then sort again
  grid.sort(s, cell);
  grid.build_pairs(s, extra, 2, list);
  carrier.restore(s, list, 2);
  std::size_t restored = 0;
  for (std::size_t p = 0; p < list.size(); ++p) {
    if (!list.holds_state[p]) {
      EXPECT_EQ(std::get<0>(list.history.at(p)).spring.x(), 0.0);
      continue;
    }
    const auto [a, b] = list.pairs[p];
    EXPECT_EQ(std::get<0>(list.history.at(p)).spring.x(), tag(s.id[a], s.id[b]));
    ++restored;
  }
  EXPECT_GT(restored, kept / 2);  // most contacts survive a 0.5 mm jiggle
  EXPECT_LE(restored, kept);
}

// The history's columns (one array per effect) hold each pair's whole States: what
// set() wrote comes back from get() after the arrays grow, column by column, and
// reset() empties every column of that pair only.
TEST(PairHistory, HoldsEachPairsStatesAcrossColumns) {
  using States = models::Effects::States;
  auto tagged = [](double t) {
    States s{};
    std::get<0>(s).spring = Vec3(t, 2 * t, 3 * t);
    std::get<2>(s) = {true, 4 * t};
    std::get<3>(s).spring_torque = Vec3(5 * t, 6 * t, 7 * t);
    return s;
  };
  auto same = [](const States& a, const States& b) {
    return std::get<0>(a).spring == std::get<0>(b).spring &&
           std::get<2>(a).formed == std::get<2>(b).formed &&
           std::get<2>(a).contact_force == std::get<2>(b).contact_force &&
           std::get<3>(a).spring_torque == std::get<3>(b).spring_torque;
  };
  core::PairHistory h;
  h.assign(3);
  for (std::size_t p = 0; p < 3; ++p) h.set(p, tagged(1.0 + p));
  h.resize(1000);  // reallocates every column
  for (std::size_t p = 0; p < 3; ++p) EXPECT_TRUE(same(h.get(p), tagged(1.0 + p))) << p;
  EXPECT_TRUE(same(h.get(999), States{}));
  EXPECT_EQ(h.column<0>()[1].spring, Vec3(2.0, 4.0, 6.0));  // the batch's view of pair 1
  h.reset(1);
  EXPECT_TRUE(same(h.get(1), States{}));
  EXPECT_TRUE(same(h.get(0), tagged(1.0)));
  EXPECT_TRUE(same(h.get(2), tagged(3.0)));
}
