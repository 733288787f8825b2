// Uniform cell grid with a Verlet skin: particles are sorted by cell (spatial
// order, for cache locality) and every pair closer than R_i + R_j + extra is
// listed once, oriented so that the lower id comes first — contact history
// keeps its sign whatever the array order.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "core/pair_history.hpp"
#include "core/particles.hpp"
#include "models/registry.hpp"

namespace wetmix::core {

struct PairList {
  // The pairs come in blocks of kBlock consecutive lower indices, in block order;
  // within a block those touching at the build come first, then the others (each
  // group by lower index). Contacts last many steps, so the force loop's "touching?"
  // branch then changes a few times per block instead of at a quarter of the pairs.
  static constexpr std::uint32_t kBlock = 64;
  static std::uint32_t block_of(const std::array<std::uint32_t, 2>& pair) {
    return std::min(pair[0], pair[1]) / kBlock;
  }

  std::vector<std::array<std::uint32_t, 2>> pairs;  // indices, id[first] < id[second]
  PairHistory history;                              // per pair
  std::vector<std::uint8_t> holds_state;            // touching or bonded last step

  std::size_t size() const { return pairs.size(); }
  void resize(std::size_t n);
};

class NeighborGrid {
 public:
  // Sorts the particles into cell order (reordering `store`), the cloud's longest
  // extent varying slowest; order(): new index k holds old index order()[k].
  void sort(ParticleStore& store, double cell_size, int threads = 1);
  // Lists all pairs with |xi − xj| < Ri + Rj + extra, in PairList's block order
  // (the same for any thread count): particle i's candidates are the cells within
  // Ri + R_max + extra of it along each axis. History and holds_state are only sized,
  // their values left for the caller (HistoryCarrier::restore sets them all).
  void build_pairs(const ParticleStore& store, double extra, int threads, PairList& out);
  const std::vector<std::uint32_t>& order() const { return order_; }

 private:
  using Pairs = std::vector<std::array<std::uint32_t, 2>>;
  Vec3 origin_ = Vec3::Zero();
  double cell_ = 1.0;
  double max_radius_ = 0.0;                    // of the last sort's particles
  std::array<std::int64_t, 3> dims_{1, 1, 1};  // along axis_[0] (fastest), [1], [2] (slowest)
  std::array<int, 3> axis_{0, 1, 2};
  std::vector<std::uint32_t> cell_start_;  // per cell, first particle; size cells + 1
  std::vector<std::uint32_t> cell_of_;     // per particle (before sort: scratch)
  std::vector<std::uint32_t> order_;
  std::vector<std::uint32_t> fill_;                 // counting-sort scratch, kept between rebuilds
  std::vector<Pairs> thread_pairs_, thread_apart_;  // per thread, kept between rebuilds
  std::vector<std::size_t> thread_offsets_;         // where each thread's pairs go

  std::int64_t cell_index(const Vec3& x) const;
  // The pairs (i, j > i) of particle i, into `touching` or `apart` by the distance now.
  void list_neighbours(const ParticleStore& store, double extra, std::size_t i, Pairs& touching,
                       Pairs& apart) const;
};

// Carries contact history across a rebuild, keyed by the particles' ids: the
// saved contacts are grouped by the pair's lower id (compressed rows, built by
// a counting pass), so a lookup scans the few contacts of one particle instead
// of searching all of them.
class HistoryCarrier {
 public:
  void save(const ParticleStore& store, const PairList& list);
  // Sets every entry of list's history and holds_state: the saved history of
  // the same two ids, else none; `threads` share the lookups.
  void restore(const ParticleStore& store, PairList& list, int threads = 1) const;

 private:
  struct Entry {
    std::uint32_t upper_id;
    models::Effects::States state;
  };
  std::vector<std::uint32_t> row_start_;  // per lower id, its first entry; size ids + 1
  std::vector<Entry> saved_;
  std::vector<std::uint32_t> fill_;  // scratch, kept: no allocation per rebuild
};

}  // namespace wetmix::core
