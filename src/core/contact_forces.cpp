// The contact kernels of Simulation: particle pairs from the neighbour list and
// particle–wall contacts from the walls' queries, in one parallel region per
// step over the parts of Simulation::Partition.
// GCC 12 flags _mm512_undefined_pd inside its own AVX-512 header as uninitialised
// (GCC bug 105593; kick_lanes.hpp): the pragma must precede Eigen's include.
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "core/kick.hpp"
#include "core/kick_lanes.hpp"
#include "core/simulation.hpp"

namespace wetmix::core {

using models::ContactKinematics;
using models::ContactResult;
using models::Effects;

namespace {

std::uint32_t lower_index(const std::array<std::uint32_t, 2>& pair) {
  return std::min(pair[0], pair[1]);
}

}  // namespace

void Simulation::phase_one_costs() {
  // Rough cost units per particle of the first phase, from the 1-thread profile:
  // every listed pair's distance test 1, a touching pair's contact ~8 in all. Only
  // from what a checkpoint restores (the list, the positions at its build), so a
  // resumed run splits as the uninterrupted one did and sums in the same order.
  constexpr double kPair = 1.0, kTouching = 7.0, kParticle = 1.0;
  auto& cost = phase_costs_;
  cost.assign(store_.size(), kParticle);
  const auto& pairs = list_.pairs;
  const bool have_reference = reference_.size() == store_.size();
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const auto [a, b] = pairs[p];
    const double touch = store_.radius[a] + store_.radius[b];
    const bool touching =
        have_reference && (reference_[a] - reference_[b]).squaredNorm() < touch * touch;
    cost[lower_index(pairs[p])] += kPair + (touching ? kTouching : 0.0);
  }
}

void Simulation::partition_pairs() {
  const int parts = config_.threads;
  const auto n = static_cast<std::uint32_t>(store_.size());
  const auto& pairs = list_.pairs;
  const std::size_t count = pairs.size();
  // The build lists pairs in blocks of PairList::kBlock lower indices, in block
  // order; a list in another order (none is written today) runs as one part,
  // still correct.
  bool sorted = true;
  for (std::size_t p = 1; p < count && sorted; ++p)
    sorted = PairList::block_of(pairs[p - 1]) <= PairList::block_of(pairs[p]);
  auto& pt = partition_;
  pt.first_index.assign(parts + 1, n);
  pt.first_pair.assign(parts + 1, count);
  pt.spill_end.assign(parts, n);
  pt.first_index[0] = 0;
  pt.first_pair[0] = 0;
  // Equal estimated work per part (listed and touching pairs, phase_one_costs):
  // part t starts at the first block where the running cost reaches t/parts
  // (whole blocks, so that each block's pairs lie in one part).
  phase_costs_.clear();
  if (parts > 1 && sorted) phase_one_costs();
  const auto& cost = phase_costs_;
  double total = 0.0;
  for (double c : cost) total += c;
  double running = 0.0;
  std::uint32_t i = 0;
  for (int t = 1; t < parts && sorted; ++t) {
    const double target = total * t / parts;
    while (i < n && running + cost[i] <= target) running += cost[i++];
    for (; i < n && i % PairList::kBlock != 0; ++i) running += cost[i];
    const std::uint32_t first = std::max(i, pt.first_index[t - 1]);
    pt.first_index[t] = first;
    const std::uint32_t block = first / PairList::kBlock;
    auto begin = pairs.begin() + static_cast<std::ptrdiff_t>(pt.first_pair[t - 1]);
    pt.first_pair[t] =
        first >= n ? count
                   : static_cast<std::size_t>(std::lower_bound(begin, pairs.end(), block,
                                                               [](const auto& pr, std::uint32_t k) {
                                                                 return PairList::block_of(pr) < k;
                                                               }) -
                                              pairs.begin());
  }
  for (int t = 0; t < parts; ++t) {
    std::uint32_t end = pt.first_index[t + 1];
    for (std::size_t p = pt.first_pair[t]; p < pt.first_pair[t + 1]; ++p)
      end = std::max(end, std::max(pairs[p][0], pairs[p][1]) + 1);
    pt.spill_end[t] = end;
    auto& b = buffers_[t];
    const std::size_t spill = end - pt.first_index[t + 1];
    b.force.resize(spill);
    b.torque.resize(spill);
    b.rolling.resize(spill);
    b.resistance.resize(spill);
  }
  pt.block_pair.clear();
  if (sorted) {
    const std::size_t blocks = (n + PairList::kBlock - 1) / PairList::kBlock;
    pt.block_pair.assign(blocks + 1, count);
    std::size_t p = 0;
    for (std::size_t block = 0; block <= blocks; ++block) {
      while (p < count && PairList::block_of(pairs[p]) < block) ++p;
      pt.block_pair[block] = p;
    }
  }
  // Spills from part u cover [first_index[u+1], spill_end[u]): within part t the
  // lowest particles, up to the largest spill_end of the parts before it.
  pt.drift_first.assign(parts, 0);
  std::uint32_t reach = 0;
  for (int t = 0; t < parts; ++t) {
    pt.drift_first[t] = std::clamp(reach, pt.first_index[t], pt.first_index[t + 1]);
    reach = std::max(reach, pt.spill_end[t]);
  }
  split_kicks();
  busy_valid_ = false;  // new part ranges (after a rebuild or a resume)
  pt.valid = true;
}

// A particle costs phase 2 one kick plus one add per part that spilled shares
// to it; the spill ranges lie just above the part boundaries (a fifth of the
// mixer's particles on two threads), so equal particle counts left the thread
// above a boundary with most of them. Which thread adds a share does not change
// the order in which a particle receives them (add_spills): the split is free.
void Simulation::split_kicks() {
  auto& pt = partition_;
  const int parts = config_.threads;
  const auto n = static_cast<std::uint32_t>(store_.size());
  std::uint64_t total = n;
  for (int u = 0; u < parts; ++u) total += pt.spill_end[u] - pt.first_index[u + 1];
  pt.kick_first.assign(parts + 1, n);
  pt.kick_first[0] = 0;
  std::uint64_t running = 0;
  std::uint32_t i = 0;
  for (int t = 1; t < parts; ++t) {
    const std::uint64_t target = total * t / parts;
    for (; i < n && running < target; ++i) {
      running += 1;
      for (int u = 0; u < parts; ++u) running += pt.first_index[u + 1] <= i && i < pt.spill_end[u];
    }
    pt.kick_first[t] = i;
  }
}

std::array<std::uint32_t, 2> Simulation::kick_range(int thread, int threads) const {
  const auto& pt = partition_;
  const auto n = static_cast<std::uint32_t>(store_.size());
  const bool split = pt.valid && threads == config_.threads &&
                     pt.kick_first.size() == static_cast<std::size_t>(threads) + 1 &&
                     pt.kick_first.back() == n;
  if (split) return {pt.kick_first[thread], pt.kick_first[thread + 1]};
  return {static_cast<std::uint32_t>(std::uint64_t{n} * thread / threads),
          static_cast<std::uint32_t>(std::uint64_t{n} * (thread + 1) / threads)};
}

void Simulation::forces_and_kick(double h, double drift_h) {
  if (!partition_.valid) partition_pairs();
  if (!spheres_valid_) refresh_spheres();
  expire_far_walls();
  const int parts = config_.threads;
  // The fused pass needs the list in block order (the segments' pair ranges).
  const bool fused = drift_h > 0.0 && !partition_.block_pair.empty();
  if (fused) tallies_.assign(parts, DriftTally{});  // allocates at the first step only
  int bad = 0;
#pragma omp parallel num_threads(parts) reduction(| : bad)
  {
    const int thread = omp_get_thread_num(), stride = omp_get_num_threads();
    // Phase 1, per part: its pairs, then the wall contacts of its own particles
    // (both write only the part's particles and its spill buffer), a segment at a
    // time; in the fused pass each segment's complete particles are then drifted.
    for (int t = thread; t < parts; t += stride) {
      clear_own_forces(t);
      part_forces(t, fused ? drift_h : 0.0, fused ? &tallies_[thread] : nullptr);
    }
#pragma omp barrier
    if (fused) {
      // Phase 2 of the fused pass: the particles that received spills, split
      // between the threads (each particle's spills in the order of the parts).
      for (int t = 1; t < parts; ++t) {
        const std::uint32_t lo = partition_.first_index[t], hi = partition_.drift_first[t];
        const auto a = static_cast<std::uint32_t>(lo + std::uint64_t{hi - lo} * thread / stride);
        const auto b =
            static_cast<std::uint32_t>(lo + std::uint64_t{hi - lo} * (thread + 1) / stride);
        add_spills(a, b);
        close_and_drift(a, b, drift_h, tallies_[thread]);
      }
    } else {
      closing_kicks(thread, stride, h, bad);
    }
  }
  busy_valid_ = !walls_.empty();  // each part's list now holds its busy grains
  for (auto& l : wall_loads_) l = WallLoad{};
  for (const auto& b : buffers_)
    for (std::size_t w = 0; w < walls_.size(); ++w) {
      wall_loads_[w].force += b.walls[w].force;
      wall_loads_[w].torque += b.walls[w].torque;
    }
  forces_cleared_ = false;
  if (bad) check_state();
  if (fused) {
    closing_pending_ = false;
    drift_moved_ = drift_outcome();
    drift_done_ = true;
  }
}

// Phase 2 of the unfused pass, per thread a range of equal kicks plus spilled
// shares (split_kicks; equal counts if the runtime gave fewer threads than parts):
// the spilled shares, then the closing half kick (h > 0). Each particle is
// written by one thread only; the parts are all complete.
void Simulation::closing_kicks(int thread, int stride, double h, int& bad) {
  // Not a structured binding: clang before 16 cannot capture one in a lambda.
  const std::array<std::uint32_t, 2> range = kick_range(thread, stride);
  const std::uint32_t lo = range[0], hi = range[1];
  add_spills(lo, hi);
  const StateFilter filter = state_filter();
  with_rolling_terms([&](auto cdt, auto type_a) {
    constexpr bool c = decltype(cdt)::value, a = decltype(type_a)::value;
#if defined(__AVX512F__)
    // Eight at a time, as every kick of this build (kick_lanes.hpp).
    for (std::uint32_t i = lo; i < hi && h > 0.0; i += 8)
      bad |= !kick_lanes<c, a>(i, static_cast<int>(std::min<std::uint32_t>(8, hi - i)), h, filter);
#else
    for (std::uint32_t i = lo; i < hi && h > 0.0; ++i) {
      kick<c, a>(i, h);
      bad |= !filter.ok(store_.position[i], store_.velocity[i], store_.omega[i]);
    }
#endif
  });
}

void Simulation::part_forces(int part, double drift_h, DriftTally* tally) {
  const auto& pt = partition_;
  const std::uint32_t first = pt.first_index[part], end = pt.first_index[part + 1];
  WallCursor walls = start_wall_pass(part);
  auto pairs = [&](std::size_t from, std::size_t to) {
    if (batchable_)
      pair_forces_batched(part, from, to);
    else
      pair_forces(part, from, to);
  };
  if (drift_h <= 0.0) {
    pairs(pt.first_pair[part], pt.first_pair[part + 1]);
    wall_pass_until(part, end, walls);
  } else {
    // A particle's force is complete once the pairs of its block and all before
    // (every pair is listed under its lower index) and its walls are done; it is
    // then drifted while its lines are in cache, unless spills still come to it.
    std::size_t from = pt.first_pair[part];
    for (std::uint32_t lo = first; lo < end; lo += kSegment) {
      const std::uint32_t hi = std::min(end, lo + kSegment);
      const std::size_t to =
          hi == end ? pt.first_pair[part + 1] : pt.block_pair[hi / PairList::kBlock];
      pairs(from, to);
      wall_pass_until(part, hi, walls);
      close_and_drift(std::max(lo, pt.drift_first[part]), hi, drift_h, *tally);
      from = to;
    }
  }
  if (!walls_.empty()) busy_count_[part] = walls.kept;
}

bool Simulation::wall_busy(std::uint32_t i) const {
  // A grain every wall has proven far from (far_walls_, walls 0–31 only) and
  // without slots to clear has nothing to do in the wall pass: most grains of a mixer.
  const auto wall_count = static_cast<std::uint32_t>(walls_.size());
  const std::uint32_t all_far = wall_count >= 32 ? ~0u : (1u << wall_count) - 1u;
  return (wall_count > 32) | (far_walls_[i] != all_far) | (slot_count_[i] != 0);
}

Simulation::WallCursor Simulation::start_wall_pass(int part) {
  WallCursor c;
  if (walls_.empty()) return c;
  auto& loads = buffers_[part].walls;  // a line per wall (WallLoad): no false sharing
  std::fill(loads.begin(), loads.end(), WallLoad{});
  const std::uint32_t first = partition_.first_index[part], end = partition_.first_index[part + 1];
  // Which grains are busy is found without branches (they lie scattered along the
  // index: a branch per grain mispredicted); they are then done in order. Only
  // these can have wall work at the next pass too, while busy_valid_ holds.
  c.list = busy_.data() + first;
  c.count = busy_count_[part];
  if (!busy_valid_) {
    c.count = 0;
    for (std::uint32_t i = first; i < end; ++i) c.list[c.count] = i, c.count += wall_busy(i);
  }
  return c;
}

void Simulation::wall_pass_until(int part, std::uint32_t hi, WallCursor& c) {
  WallLoad* loads = buffers_[part].walls.data();
  // A grain at a wall reads its used slots (104 bytes each, mostly not in cache;
  // their copy was 60 % of wall_forces with only the first line asked for): all
  // of their lines are asked for a few grains at walls ahead. The list is
  // compacted in place to the grains still busy (kept ≤ next: unread entries stay).
  constexpr std::uint32_t ahead = 4;
  std::uint32_t q = c.next, kept = c.kept;
  for (; q < c.count && c.list[q] < hi; ++q) {
    if (q + ahead < c.count && slot_count_[c.list[q + ahead]] > 0)
      prefetch_slots(c.list[q + ahead]);
    const std::uint32_t i = c.list[q];
    wall_forces(i, loads);
    c.list[kept] = i, kept += wall_busy(i);
  }
  c.next = q, c.kept = kept;
}

void Simulation::prefetch_slots(std::uint32_t i) const {
  const auto* first = reinterpret_cast<const char*>(&slots_[std::size_t{i} * kWallSlots]);
  const std::size_t bytes = slot_count_[i] * sizeof(WallSlot);
  for (std::size_t offset = 0; offset < bytes; offset += 64) __builtin_prefetch(first + offset);
  __builtin_prefetch(first + bytes - 1);  // the last line, when the slots straddle one more
}

void Simulation::expire_far_walls() {
  const std::size_t n = store_.size();
  // These grow with the particles only; cleared bits make grains busy again.
  if (far_walls_.size() != n) far_walls_.assign(n, 0), busy_valid_ = false;
  if (busy_.size() != n || busy_count_.size() != buffers_.size()) {
    busy_.resize(n, 0);
    busy_count_.assign(buffers_.size(), 0);
    busy_valid_ = false;
  }
  wall_epochs_.resize(walls_.size(), ~std::uint64_t{0});
  std::uint32_t expired = 0;
  for (std::size_t w = 0; w < walls_.size() && w < 32; ++w) {
    const std::uint64_t e = walls_[w]->epoch();
    if (e != wall_epochs_[w]) expired |= 1u << w;
    wall_epochs_[w] = e;
  }
  if (expired == 0) return;
  busy_valid_ = false;
  for (auto& bits : far_walls_) bits &= ~expired;
}

void Simulation::clear_own_forces(int part) {
  auto& s = store_;
  for (std::uint32_t i = partition_.first_index[part];
       i < partition_.first_index[part + 1] && !forces_cleared_; ++i) {
    s.force[i].setZero();
    s.torque[i].setZero();
    s.rolling_torque[i].setZero();
    s.rolling_resistance[i] = 0.0;
  }
  auto& b = buffers_[part];
  std::fill(b.force.begin(), b.force.end(), Vec3::Zero());
  std::fill(b.torque.begin(), b.torque.end(), Vec3::Zero());
  std::fill(b.rolling.begin(), b.rolling.end(), Vec3::Zero());
  std::fill(b.resistance.begin(), b.resistance.end(), 0.0);
}

void Simulation::pair_forces(int part, std::size_t begin, std::size_t end) {
  const double dt = config_.dt;
  constexpr models::EffectMask gap_mask = Effects::gap_mask();
  auto& s = store_;
  auto& b = buffers_[part];
  const std::uint32_t own_end = partition_.first_index[part + 1];
  // Without gap effects a pair interacts only when touching: the distance test
  // needs no material lookup.
  const bool gaps = pairs_.max_range() > 0.0;
  for (std::size_t p = begin; p < end; ++p) {
    const auto [ia, ib] = list_.pairs[p];
    const Eigen::Vector4d& sa = spheres_[ia];
    const Eigen::Vector4d& sb = spheres_[ib];
    const Vec3 d = sa.head<3>() - sb.head<3>();
    const double ra = sa[3], rb = sb[3];
    const double touch = ra + rb;
    const double dist2 = d.squaredNorm();
    double reach = touch;
    if (gaps) {
      const models::PairModel& pm = pairs_.get(s.material[ia], s.material[ib]);
      if (pm.mask & gap_mask) reach += pm.range;
    }
    if (dist2 >= reach * reach) {
      if (list_.holds_state[p]) {
        list_.history.reset(p);
        list_.holds_state[p] = 0;
      }
      continue;
    }
    const models::PairModel& pm = pairs_.get(s.material[ia], s.material[ib]);
    const double dist = std::sqrt(dist2);
    ContactKinematics k;
    k.normal = d / dist;
    k.overlap = touch - dist;
    k.lever_i = ra - 0.5 * k.overlap;
    k.lever_j = rb - 0.5 * k.overlap;
    k.relative_velocity = s.velocity[ia] - s.velocity[ib] -
                          (k.lever_i * s.omega[ia] + k.lever_j * s.omega[ib]).cross(k.normal);
    k.damping_velocity =
        s.velocity_predicted[ia] - s.velocity_predicted[ib] -
        (k.lever_i * s.omega_predicted[ia] + k.lever_j * s.omega_predicted[ib]).cross(k.normal);
    k.omega_i = s.omega[ia];
    k.omega_j = s.omega[ib];
    k.radius_i = ra;
    k.radius_j = rb;
    k.r_eff = ra * rb / touch;
    k.m_eff = s.mass[ia] * s.mass[ib] / (s.mass[ia] + s.mass[ib]);
    k.dt = dt;
    k.wall = false;
    ContactResult r;
    // A copy of the pair's states in and out of its columns: the same evaluate as the
    // wall contacts', so the same code and sums.
    Effects::States history = list_.history.get(p);
    Effects::evaluate(k, pm.mask, pm.params, history, r);
    list_.history.set(p, history);
    list_.holds_state[p] = k.overlap > 0.0 || r.holds_state;
    const Vec3 f = r.normal_total() * k.normal + r.tangential;
    const Vec3 n_x_ft = k.normal.cross(r.tangential);
    add_share(b, own_end, ia, f, r.torque_i - k.lever_i * n_x_ft, r.rolling_i, r.resistance_i);
    add_share(b, own_end, ib, -f, r.torque_j - k.lever_j * n_x_ft, r.rolling_j, r.resistance_j);
  }
}

void Simulation::add_spills(std::uint32_t lo, std::uint32_t hi) {
  const auto& pt = partition_;
  auto& s = store_;
  // Part u spilled the shares of [first_index[u+1], spill_end[u]); a particle
  // receives them in the order of u, whichever thread adds them.
  for (std::size_t u = 0; u < pt.spill_end.size(); ++u) {
    const std::uint32_t base = pt.first_index[u + 1];
    const std::uint32_t from = std::max(lo, base), to = std::min(hi, pt.spill_end[u]);
    const auto& b = buffers_[u];
    for (std::uint32_t i = from; i < to; ++i) {
      s.force[i] += b.force[i - base];
      s.torque[i] += b.torque[i - base];
      s.rolling_torque[i] += b.rolling[i - base];
      s.rolling_resistance[i] += b.resistance[i - base];
    }
  }
}

// Inline into wall_forces, as one_wall_contact is: one call fewer per grain at a
// wall, 1–2.5 % of the step (docs/performance.md, session 23).
[[gnu::always_inline]] inline int Simulation::wall_hits(std::size_t i, WallHit* hits,
                                                        int* hit_wall) {
  const double margin = pairs_.max_range();
  const int wall_count = static_cast<int>(walls_.size());
  const Vec3 x = store_.position[i];
  const double radius = store_.radius[i];
  int count = 0;
  std::uint32_t far = far_walls_[i];
  // Called with the MeshWall where walls_[w] is one: its calls then go direct.
  auto ask = [&](auto& wall, int w, std::uint32_t bit) {
    if (!wall.may_touch(x, radius + margin)) {
      if (wall.far_outside(x, radius + margin)) far |= bit;
      return;
    }
    const int m = wall.find_for(i, x, radius, margin, hits + count, kWallSlots - count);
    if (m == 0 && wall.far_from(i)) far |= bit;
    for (int h = count; h < count + m; ++h) hit_wall[h] = w;
    count += m;
  };
  for (int w = 0; w < wall_count && count < kWallSlots; ++w) {
    const std::uint32_t bit = w < 32 ? 1u << w : 0u;
    if (far & bit) continue;
    if (MeshWall* mesh = mesh_walls_[w])
      ask(*mesh, w, bit);
    else
      ask(*walls_[w], w, bit);
  }
  far_walls_[i] = far;
  return count;
}

// History follows the contact of the same wall whose normal is closest (so it
// survives a move from one triangle to its neighbour); −1 when none is within 45°.
int Simulation::matching_slot(const WallSlot* old_slots, int old_count, unsigned used, int wall,
                              const Vec3& normal) {
  int best = -1;
  double best_dot = 0.7;
  for (int k = 0; k < old_count; ++k) {
    if ((used >> k & 1u) || old_slots[k].wall != wall) continue;
    const double c = old_slots[k].normal.dot(normal);
    if (c > best_dot) best_dot = c, best = k;
  }
  return best;
}

bool Simulation::wall_contact(std::size_t i, const WallHit& hit, int w, Effects::States& state,
                              WallLoad* loads) {
  auto& s = store_;
  const Vec3 x = s.position[i];
  const double radius = s.radius[i];
  const Wall& wall = *walls_[w];
  const models::PairModel& pm = pairs_.get(s.material[i], wall.material());
  ContactKinematics k;
  k.normal = hit.normal;
  k.overlap = radius - hit.distance;
  k.lever_i = radius - 0.5 * k.overlap;
  k.lever_j = 0.0;
  const Vec3 contact = x - k.lever_i * k.normal;
  const MeshWall* mesh = mesh_walls_[w];  // its velocities inline, without virtual calls
  const Vec3 wall_velocity = mesh ? mesh->velocity_at(contact) : wall.velocity_at(contact);
  k.relative_velocity = s.velocity[i] - k.lever_i * s.omega[i].cross(k.normal) - wall_velocity;
  k.damping_velocity =
      s.velocity_predicted[i] - k.lever_i * s.omega_predicted[i].cross(k.normal) - wall_velocity;
  k.omega_i = s.omega[i];
  k.omega_j = mesh ? mesh->angular_velocity() : wall.angular_velocity();
  k.radius_i = radius;
  k.radius_j = 0.0;
  k.r_eff = radius;
  k.m_eff = s.mass[i];
  k.dt = config_.dt;
  k.wall = true;
  ContactResult r;
  Effects::evaluate(k, pm.mask, pm.params, state, r);
  const Vec3 f = r.normal_total() * k.normal + r.tangential;
  s.force[i] += f;
  s.torque[i] += r.torque_i - k.lever_i * k.normal.cross(r.tangential);
  s.rolling_torque[i] += r.rolling_i;
  s.rolling_resistance[i] += r.resistance_i;
  loads[w].force -= f;
  loads[w].torque -= contact.cross(f);
  return k.overlap > 0.0 || r.holds_state;
}

void Simulation::wall_forces(std::size_t i, WallLoad* loads) {
  WallHit hits[kWallSlots];
  int hit_wall[kWallSlots];
  const int count = wall_hits(i, hits, hit_wall);
  WallSlot* slots = &slots_[i * kWallSlots];
  const int old_count = slot_count_[i];
  if (count == 0 && old_count == 0) return;
  if (count == 1) return one_wall_contact(i, hits[0], hit_wall[0], slots, old_count, loads);
  // The new contacts are written in place of the old ones, read from a copy
  // (only this particle's part touches its slots).
  std::array<WallSlot, kWallSlots> old_slots;
  std::copy_n(slots, old_count, old_slots.begin());
  unsigned used = 0;
  int kept = 0;
  for (int h = 0; h < count; ++h) {
    const int best = matching_slot(old_slots.data(), old_count, used, hit_wall[h], hits[h].normal);
    Effects::States state{};
    if (best >= 0) {
      used |= 1u << best;
      state = old_slots[best].state;
    }
    if (wall_contact(i, hits[h], hit_wall[h], state, loads))
      slots[kept++] = WallSlot{hit_wall[h], hits[h].normal, state};
  }
  // Slots beyond the count stay at their defaults.
  std::fill(slots + kept, slots + std::max(kept, old_count), WallSlot{});
  slot_count_[i] = static_cast<std::uint8_t>(kept);
}

// The usual grain at a wall, one contact: its history is updated in slot 0, not
// copied out and back (the same state and sums as wall_forces' general path).
[[gnu::always_inline]] inline void Simulation::one_wall_contact(std::size_t i, const WallHit& hit,
                                                                int w, WallSlot* slots,
                                                                int old_count, WallLoad* loads) {
  const int best = matching_slot(slots, old_count, 0u, w, hit.normal);
  if (best > 0)
    slots[0].state = slots[best].state;
  else if (best < 0 && old_count > 0)  // beyond the count the slots hold their defaults
    slots[0].state = Effects::States{};
  const bool kept = wall_contact(i, hit, w, slots[0].state, loads);
  if (kept) {
    slots[0].wall = w;
    slots[0].normal = hit.normal;
  } else {
    slots[0] = WallSlot{};
  }
  std::fill(slots + 1, slots + std::max(1, old_count), WallSlot{});
  slot_count_[i] = kept ? 1 : 0;
}

}  // namespace wetmix::core
