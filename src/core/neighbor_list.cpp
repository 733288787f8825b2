// GCC 12 flags _mm512_undefined_pd inside its own AVX-512 header as uninitialised
// (GCC bug 105593; lanes.hpp): the pragma must precede Eigen's include.
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/neighbor_list.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "core/lanes.hpp"

namespace wetmix::core {

namespace {

#if defined(__AVX512F__)
struct Lanes8 {
  unsigned listed, touching;  // bit l: candidate j + l
};

// list_neighbours' tests of candidates j … j+n−1 at once, with the scalar loop's
// arithmetic: d² = (dx² + dy²) + dz², the last step fused (as GCC compiles Eigen's
// squaredNorm there), in the rounding-mode forms that are not fused further.
Lanes8 candidates8(const ParticleStore& store, std::uint32_t j, int n, const Vec3& xi, double ri,
                   double extra) {
  constexpr int kRound = _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC;
  const lanes::V3 x = lanes::load(&store.position[j], lanes::Masks3(n));
  const __mmask8 valid = static_cast<__mmask8>((1u << n) - 1u);
  const __m512d rj = _mm512_maskz_loadu_pd(valid, &store.radius[j]);
  const __m512d dx = _mm512_sub_pd(x.x, _mm512_set1_pd(xi.x()));
  const __m512d dy = _mm512_sub_pd(x.y, _mm512_set1_pd(xi.y()));
  const __m512d dz = _mm512_sub_pd(x.z, _mm512_set1_pd(xi.z()));
  const __m512d xy = _mm512_add_round_pd(_mm512_mul_round_pd(dx, dx, kRound),
                                         _mm512_mul_round_pd(dy, dy, kRound), kRound);
  const __m512d d2 = _mm512_fmadd_round_pd(dz, dz, xy, kRound);
  const __m512d touch = _mm512_add_pd(_mm512_set1_pd(ri), rj);
  const __m512d cut = _mm512_add_pd(touch, _mm512_set1_pd(extra));
  const __mmask8 listed =
      _mm512_mask_cmp_pd_mask(valid, d2, _mm512_mul_round_pd(cut, cut, kRound), _CMP_NGE_UQ);
  const __mmask8 touching =
      _mm512_mask_cmp_pd_mask(listed, d2, _mm512_mul_round_pd(touch, touch, kRound), _CMP_LT_OQ);
  return {listed, touching};
}
#endif

}  // namespace

void PairList::resize(std::size_t n) {
  pairs.resize(n);
  history.assign(n);
  holds_state.assign(n, 0);
}

std::int64_t NeighborGrid::cell_index(const Vec3& x) const {
  std::array<std::int64_t, 3> c{};
  for (int d = 0; d < 3; ++d) {
    c[d] = static_cast<std::int64_t>(std::floor((x[axis_[d]] - origin_[d]) / cell_));
    c[d] = std::clamp<std::int64_t>(c[d], 0, dims_[d] - 1);
  }
  return (c[2] * dims_[1] + c[1]) * dims_[0] + c[0];
}

void NeighborGrid::sort(ParticleStore& store, double cell_size, int threads) {
  const std::size_t n = store.size();
  Vec3 lo = Vec3::Constant(0.0), hi = Vec3::Constant(0.0);
  if (n > 0) lo = hi = store.position[0];
  for (const auto& x : store.position) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  cell_ = cell_size;
  max_radius_ = 0.0;
  for (double r : store.radius) max_radius_ = std::max(max_radius_, r);
  // The longest extent varies slowest: a cut between index ranges (the threads'
  // parts, partition_pairs) then crosses the smallest slab of the charge.
  const Vec3 extent = hi - lo;
  axis_ = {0, 1, 2};
  std::stable_sort(axis_.begin(), axis_.end(), [&](int a, int b) { return extent[a] < extent[b]; });
  // Bound the cell count (a stray particle far away must not allocate a huge grid).
  const double max_cells = 8.0 * static_cast<double>(n) + 64.0;
  for (;;) {
    double total = 1.0;
    for (int d = 0; d < 3; ++d) total *= std::floor(extent[d] / cell_) + 1.0;
    if (total <= max_cells) break;
    cell_ *= 1.25;
  }
  for (int d = 0; d < 3; ++d) {
    origin_[d] = lo[axis_[d]];
    dims_[d] = static_cast<std::int64_t>(std::floor(extent[axis_[d]] / cell_)) + 1;
  }
  const std::size_t cells = static_cast<std::size_t>(dims_[0] * dims_[1] * dims_[2]);

  // Counting sort by cell.
  cell_of_.resize(n);
  cell_start_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell_of_[i] = static_cast<std::uint32_t>(cell_index(store.position[i]));
    ++cell_start_[cell_of_[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  order_.resize(n);
  fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) order_[fill_[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
  store.reorder(order_, threads);
}

void NeighborGrid::build_pairs(const ParticleStore& store, double extra, int threads,
                               PairList& out) {
  const std::size_t n = store.size();
  const std::size_t blocks = (n + PairList::kBlock - 1) / PairList::kBlock;
  thread_pairs_.resize(threads);
  thread_apart_.resize(threads);
#pragma omp parallel num_threads(threads)
  {
    // Whole blocks per thread, in order: the list does not depend on the thread count.
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto count = static_cast<std::size_t>(omp_get_num_threads());
    // Taken out for the build and put back after: each thread's vectors then grow
    // through its own stack copy, not through headers that share a cache line with
    // the other threads' (their every push_back had moved that line between cores).
    Pairs mine, apart;
    mine.swap(thread_pairs_[t]);
    apart.swap(thread_apart_[t]);
    mine.clear();
    for (std::size_t b = blocks * t / count; b < blocks * (t + 1) / count; ++b) {
      apart.clear();
      const std::size_t end = std::min(n, (b + 1) * PairList::kBlock);
      for (std::size_t i = b * PairList::kBlock; i < end; ++i)
        list_neighbours(store, extra, i, mine, apart);
      mine.insert(mine.end(), apart.begin(), apart.end());
    }
    thread_pairs_[t].swap(mine);
    thread_apart_[t].swap(apart);
  }
  std::size_t total = 0;
  for (const auto& t : thread_pairs_) total += t.size();
  // Sized only: HistoryCarrier::restore writes every history entry. So a list that
  // outgrows its arrays (a bed gains a few pairs between rebuilds) does not copy the
  // old entries (6 MB for the mixer, most of a rebuild's time) but starts afresh,
  // with a quarter to spare.
  if (total > out.history.capacity()) {
    const std::size_t room = total + total / 4;
    out.history.clear();
    out.history.reserve(room);
    out.pairs.reserve(room);
    out.holds_state.reserve(room);
  }
  out.pairs.resize(total);
  out.history.resize(total);
  out.holds_state.resize(total);
  // Each thread copies its own blocks' pairs (in its cache) to their place.
  std::vector<std::size_t>& offset = thread_offsets_;
  offset.assign(thread_pairs_.size() + 1, 0);
  for (std::size_t t = 0; t < thread_pairs_.size(); ++t)
    offset[t + 1] = offset[t] + thread_pairs_[t].size();
  const auto parts = static_cast<std::ptrdiff_t>(thread_pairs_.size());
#pragma omp parallel for num_threads(threads) schedule(static, 1) if (threads > 1)
  for (std::ptrdiff_t t = 0; t < parts; ++t)
    std::copy(thread_pairs_[t].begin(), thread_pairs_[t].end(), out.pairs.begin() + offset[t]);
}

void NeighborGrid::list_neighbours(const ParticleStore& store, double extra, std::size_t i,
                                   Pairs& touching, Pairs& apart) const {
  const Vec3& xi = store.position[i];
  const double ri = store.radius[i];
  // A partner j lies within ri + R_max + extra of xi along every axis: only the
  // cells that range meets (a sand grain's reach is ~¾ of the mixer's cell, so it
  // skips the far side's cells along each axis). The slack covers the round-off
  // of the cell bounds; a wider range only tests more candidates.
  const double reach = (ri + max_radius_ + extra) * (1.0 + 1e-9) + 1e-12;
  std::array<std::int64_t, 3> lo{}, hi{};
  for (int d = 0; d < 3; ++d) {
    const double u = (xi[axis_[d]] - origin_[d]) / cell_, r = reach / cell_;
    lo[d] = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor(u - r)), 0, dims_[d] - 1);
    hi[d] = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor(u + r)), 0, dims_[d] - 1);
  }
  for (std::int64_t z = lo[2]; z <= hi[2]; ++z)
    for (std::int64_t y = lo[1]; y <= hi[1]; ++y) {
      const std::int64_t row = (z * dims_[1] + y) * dims_[0];
      const std::int64_t x0 = lo[0], x1 = hi[0];
      // Cells x0..x1 of a row are contiguous in the sorted arrays.
      const std::uint32_t begin =
          std::max<std::uint32_t>(cell_start_[row + x0], static_cast<std::uint32_t>(i + 1));
      const std::uint32_t end = cell_start_[row + x1 + 1];
      const auto a = static_cast<std::uint32_t>(i);
      auto add = [&](std::uint32_t j, bool touches) {
        (touches ? touching : apart)
            .push_back(store.id[a] < store.id[j] ? std::array{a, j} : std::array{j, a});
      };
      std::uint32_t j = begin;
#if defined(__AVX512F__)
      for (; j < end; j += 8) {
        const int n = static_cast<int>(std::min<std::uint32_t>(8, end - j));
        const Lanes8 near = candidates8(store, j, n, xi, ri, extra);
        for (unsigned m = near.listed; m != 0; m &= m - 1) {
          const int l = __builtin_ctz(m);
          add(j + l, near.touching >> l & 1u);
        }
      }
#endif
      for (; j < end; ++j) {
        const double touch = ri + store.radius[j], cut = touch + extra;
        const double d2 = (store.position[j] - xi).squaredNorm();
        if (d2 >= cut * cut) continue;
        add(j, d2 < touch * touch);
      }
    }
}

void HistoryCarrier::save(const ParticleStore& store, const PairList& list) {
  std::uint32_t ids = 0;
  for (std::size_t p = 0; p < list.size(); ++p)
    if (list.holds_state[p]) ids = std::max(ids, store.id[list.pairs[p][0]] + 1);
  row_start_.assign(ids + 1, 0);
  for (std::size_t p = 0; p < list.size(); ++p)
    if (list.holds_state[p]) ++row_start_[store.id[list.pairs[p][0]] + 1];
  for (std::uint32_t r = 0; r < ids; ++r) row_start_[r + 1] += row_start_[r];
  saved_.resize(row_start_[ids]);
  fill_.assign(row_start_.begin(), row_start_.end() - 1);
  for (std::size_t p = 0; p < list.size(); ++p) {
    if (!list.holds_state[p]) continue;
    const auto [a, b] = list.pairs[p];  // id[a] < id[b] (build_pairs)
    saved_[fill_[store.id[a]]++] = {store.id[b], list.history.get(p)};
  }
}

void HistoryCarrier::restore(const ParticleStore& store, PairList& list, int threads) const {
  const auto count = static_cast<std::ptrdiff_t>(list.size());
  const std::uint32_t rows = row_start_.empty() ? 0 : row_start_.size() - 1;
  // Every entry is written (saved history or none), each by one thread.
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::ptrdiff_t p = 0; p < count; ++p) {
    const auto [a, b] = list.pairs[p];
    const std::uint32_t lower = store.id[a], upper = store.id[b];
    const Entry* found = nullptr;
    if (lower < rows)
      for (std::uint32_t e = row_start_[lower]; e < row_start_[lower + 1] && !found; ++e)
        if (saved_[e].upper_id == upper) found = &saved_[e];
    list.history.set(p, found ? found->state : models::Effects::States{});
    list.holds_state[p] = found != nullptr;
  }
}

}  // namespace wetmix::core
