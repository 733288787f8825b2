// The particle-pair loop through the SIMD contact batch (models/contact_batch.hpp):
// per chunk of 64 listed pairs a pass without branches does the distance tests
// (ChunkTest), then each touching pair is gathered into a lane (on AVX-512 builds
// eight at a time, gather_lanes, the particles' rows transposed); every sixteen
// touching pairs (PairBatch::lanes) are computed together and their shares added
// in pair order, as Simulation::pair_forces adds them.
// GCC 12 flags _mm512_undefined_pd inside its own AVX-512 header as uninitialised
// (a known false positive, GCC bug 105593); the pragma must precede Eigen's include.
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <type_traits>

#include "core/simulation.hpp"

namespace wetmix::core {

using models::Effects;
using Batch = PairBatch;

namespace {

// Registry positions of the two effects the batch computes.
constexpr std::size_t kHertz = 0, kRolling = 3;
static_assert(
    std::is_same_v<std::tuple_element_t<kHertz, Effects::Params>, models::HertzMindlin::Params>);
static_assert(std::is_same_v<std::tuple_element_t<kRolling, Effects::Params>,
                             models::RollingFriction::Params>);
constexpr models::EffectMask kHertzBit = models::EffectMask{1} << kHertz;
constexpr models::EffectMask kRollingBit = models::EffectMask{1} << kRolling;

// Copies a pair's kinematic inputs into lane l (the loads pair_forces makes).
[[maybe_unused]] void gather(Batch& x, int l, const ParticleStore& s, const Vec3& d, double ra,
                             double rb, std::uint32_t i, std::uint32_t j) {
  x.dx[l] = d.x(), x.dy[l] = d.y(), x.dz[l] = d.z(), x.ra[l] = ra, x.rb[l] = rb;
  x.ma[l] = s.mass[i], x.mb[l] = s.mass[j];
  const Vec3 v = s.velocity[i] - s.velocity[j];
  const Vec3 p = s.velocity_predicted[i] - s.velocity_predicted[j];
  x.vx[l] = v.x(), x.vy[l] = v.y(), x.vz[l] = v.z();
  x.px[l] = p.x(), x.py[l] = p.y(), x.pz[l] = p.z();
  const Vec3 &wa = s.omega[i], &wb = s.omega[j];
  x.wax[l] = wa.x(), x.way[l] = wa.y(), x.waz[l] = wa.z();
  x.wbx[l] = wb.x(), x.wby[l] = wb.y(), x.wbz[l] = wb.z();
  const Vec3 &pa = s.omega_predicted[i], &pb = s.omega_predicted[j];
  x.pax[l] = pa.x(), x.pay[l] = pa.y(), x.paz[l] = pa.z();
  x.pbx[l] = pb.x(), x.pby[l] = pb.y(), x.pbz[l] = pb.z();
}

#if defined(__AVX512F__)
// Eight rows of four doubles (x, y, z, w) as lanes: the rows in pairs per vector,
// then unpacked and permuted.
struct Rows4 {
  __m512d x, y, z, w;
};
Rows4 transpose(const __m256d* r) {
  auto pair = [&](int k) { return _mm512_insertf64x4(_mm512_castpd256_pd512(r[k]), r[k + 4], 1); };
  const __m512d q0 = pair(0), q1 = pair(1), q2 = pair(2), q3 = pair(3);
  const __m512d t0 = _mm512_unpacklo_pd(q0, q1), t1 = _mm512_unpackhi_pd(q0, q1);
  const __m512d t2 = _mm512_unpacklo_pd(q2, q3), t3 = _mm512_unpackhi_pd(q2, q3);
  const __m512i lo = _mm512_set_epi64(13, 12, 5, 4, 9, 8, 1, 0);
  const __m512i hi = _mm512_set_epi64(15, 14, 7, 6, 11, 10, 3, 2);
  return {_mm512_permutex2var_pd(t0, lo, t2), _mm512_permutex2var_pd(t1, lo, t3),
          _mm512_permutex2var_pd(t0, hi, t2), _mm512_permutex2var_pd(t1, hi, t3)};
}
// The Vec3 of eight particles (or eight springs) as lanes x, y, z.
template <class Row>
Rows4 lanes_of(const std::uint32_t* index, Row row) {
  __m256d r[8];
  for (int l = 0; l < 8; ++l) r[l] = _mm256_maskz_loadu_pd(0x7, row(index[l]));
  return transpose(r);
}
// Writes lanes [base, base + 8) of the batch's arrays.
struct LaneWriter {
  int base;
  void put(Batch::A& to, __m512d v) const { _mm512_storeu_pd(to.data() + base, v); }
  void put(Batch::A& x, Batch::A& y, Batch::A& z, const Rows4& a) const {
    put(x, a.x), put(y, a.y), put(z, a.z);
  }
  void put_difference(Batch::A& x, Batch::A& y, Batch::A& z, const Rows4& a, const Rows4& b) const {
    put(x, _mm512_sub_pd(a.x, b.x)), put(y, _mm512_sub_pd(a.y, b.y)),
        put(z, _mm512_sub_pd(a.z, b.z));
  }
};

// gather's loads and differences for eight lanes at once, from lane `base`: lane
// base + l holds pair (a[l], b[l]), its spring at springs[l] (the same values as
// gather, bit for bit).
void gather_lanes(Batch& x, int base, const ParticleStore& s, const Eigen::Vector4d* spheres,
                  const std::uint32_t* a, const std::uint32_t* b, const Vec3* const* springs) {
  const LaneWriter w{base};
  auto sphere_lanes = [&](const std::uint32_t* index) {
    __m256d r[8];
    for (int l = 0; l < 8; ++l) r[l] = _mm256_loadu_pd(spheres[index[l]].data());
    return transpose(r);
  };
  const Rows4 sa = sphere_lanes(a), sb = sphere_lanes(b);
  w.put_difference(x.dx, x.dy, x.dz, sa, sb);
  w.put(x.ra, sa.w), w.put(x.rb, sb.w);
  auto of = [](const std::vector<Vec3>& v) {
    return [&v](std::uint32_t i) { return v[i].data(); };
  };
  w.put_difference(x.vx, x.vy, x.vz, lanes_of(a, of(s.velocity)), lanes_of(b, of(s.velocity)));
  w.put_difference(x.px, x.py, x.pz, lanes_of(a, of(s.velocity_predicted)),
                   lanes_of(b, of(s.velocity_predicted)));
  w.put(x.wax, x.way, x.waz, lanes_of(a, of(s.omega)));
  w.put(x.wbx, x.wby, x.wbz, lanes_of(b, of(s.omega)));
  w.put(x.pax, x.pay, x.paz, lanes_of(a, of(s.omega_predicted)));
  w.put(x.pbx, x.pby, x.pbz, lanes_of(b, of(s.omega_predicted)));
  const std::uint32_t lane[8] = {0, 1, 2, 3, 4, 5, 6, 7};
  w.put(x.sx, x.sy, x.sz, lanes_of(lane, [&](std::uint32_t l) { return springs[l]->data(); }));
  for (int l = 0; l < 8; ++l) x.ma[base + l] = s.mass[a[l]], x.mb[base + l] = s.mass[b[l]];
}

// The constants of lanes [base, base + 8) from the tables, by each lane's material
// pair (the values set_constants would copy).
void constant_lanes(Batch& x, int base, const std::uint32_t* pair_kind,
                    const double (&table)[8][16]) {
  const __m512i k =
      _mm512_cvtepu32_epi64(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(pair_kind)));
  Batch::A* const to[8] = {&x.e_star, &x.g_star, &x.nd,          &x.td,
                           &x.mu_s,   &x.mu_r,   &x.cap_contact, &x.cdt};
  for (int c = 0; c < 8; ++c) {
    const __m512d lo = _mm512_load_pd(table[c]), hi = _mm512_load_pd(table[c] + 8);
    _mm512_storeu_pd(to[c]->data() + base, _mm512_permutex2var_pd(lo, k, hi));
  }
}

// Lanes [base, base + 8) of three lane arrays as eight rows (x, y, z, 0):
// transpose's inverse, so that each lane's Vec3 is one register.
void rows_of(const Batch::A& x, const Batch::A& y, const Batch::A& z, int base, __m256d* r) {
  const __m512d vx = _mm512_loadu_pd(x.data() + base), vy = _mm512_loadu_pd(y.data() + base);
  const __m512d vz = _mm512_loadu_pd(z.data() + base), vw = _mm512_setzero_pd();
  const __m512d t0 = _mm512_unpacklo_pd(vx, vy), t1 = _mm512_unpackhi_pd(vx, vy);
  const __m512d t2 = _mm512_unpacklo_pd(vz, vw), t3 = _mm512_unpackhi_pd(vz, vw);
  const __m512i lo = _mm512_set_epi64(13, 12, 5, 4, 9, 8, 1, 0);
  const __m512i hi = _mm512_set_epi64(15, 14, 7, 6, 11, 10, 3, 2);
  const __m512d u[4] = {_mm512_permutex2var_pd(t0, lo, t2), _mm512_permutex2var_pd(t1, lo, t3),
                        _mm512_permutex2var_pd(t0, hi, t2), _mm512_permutex2var_pd(t1, hi, t3)};
  for (int k = 0; k < 4; ++k) {  // u[k] holds rows k and k + 4
    r[k] = _mm512_castpd512_pd256(u[k]);
    r[k + 4] = _mm512_extractf64x4_pd(u[k], 1);
  }
}

// to += v on a Vec3 (three doubles; the fourth is not touched): the sums of `to += Vec3`.
void add_row(Vec3& to, __m256d v) {
  _mm256_mask_storeu_pd(to.data(), 0x7, _mm256_add_pd(_mm256_maskz_loadu_pd(0x7, to.data()), v));
}
// Where the shares go: a part's own rows of the store, or its spill buffer.
struct ShareBases {
  Vec3 *force, *torque, *rolling;
  double* resistance;
};
__m256d negated(__m256d v) {
  return _mm256_xor_pd(v, _mm256_set1_pd(-0.0));
}
#endif

// The distance tests of up to kSize listed pairs from `first`, without branches
// (whether a pair touches changes along the list at random; a mispredicted branch
// per change cost more than the test): the offsets of the touching pairs, and of
// the separated ones that still hold state, in pair order.
struct ChunkTest {
  static constexpr std::size_t kSize = 64;
  std::uint32_t touching[kSize], dropped[kSize];
  std::uint32_t touching_count = 0, dropped_count = 0;

  void run(const PairList& list, const Eigen::Vector4d* spheres, std::size_t first, std::size_t n) {
    const auto* pairs = list.pairs.data() + first;
    const std::uint8_t* holds = list.holds_state.data() + first;
    std::uint32_t nt = 0, nd = 0, k = 0;
#if defined(__AVX512F__)
    for (; k + 8 <= n; k += 8) eight(pairs + k, holds + k, spheres, k, nt, nd);
#endif
    for (; k < n; ++k) {
      const Eigen::Vector4d& sa = spheres[pairs[k][0]];
      const Eigen::Vector4d& sb = spheres[pairs[k][1]];
      const Vec3 d = sa.head<3>() - sb.head<3>();
      const double touch = sa[3] + sb[3];
      const bool apart = d.squaredNorm() >= touch * touch;
      touching[nt] = k, nt += !apart;
      dropped[nd] = k, nd += apart & (holds[k] != 0);
    }
    touching_count = nt, dropped_count = nd;
  }

#if defined(__AVX512F__)
  // Pairs k … k+7 at once: the spheres' rows transposed into lanes (not gathered:
  // eight gathers cost more than the scalar loads), the same test as the scalar
  // loop — (dx² + dy²) + dz² with the last step fused, as GCC compiles Eigen's
  // squaredNorm there, in the rounding-mode forms that it does not fuse further —
  // and the offsets compressed into the lists.
  void eight(const std::array<std::uint32_t, 2>* pairs, const std::uint8_t* holds,
             const Eigen::Vector4d* spheres, std::uint32_t k, std::uint32_t& nt,
             std::uint32_t& nd) {
    constexpr int kRound = _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC;
    __m256d ra[8], rb[8];
    for (int l = 0; l < 8; ++l) {
      ra[l] = _mm256_loadu_pd(spheres[pairs[l][0]].data());
      rb[l] = _mm256_loadu_pd(spheres[pairs[l][1]].data());
    }
    const Rows4 a = transpose(ra), b = transpose(rb);
    const __m512d dx = _mm512_sub_pd(a.x, b.x), dy = _mm512_sub_pd(a.y, b.y),
                  dz = _mm512_sub_pd(a.z, b.z);
    const __m512d xy = _mm512_add_round_pd(_mm512_mul_round_pd(dx, dx, kRound),
                                           _mm512_mul_round_pd(dy, dy, kRound), kRound);
    const __m512d dist2 = _mm512_fmadd_round_pd(dz, dz, xy, kRound);
    const __m512d touch = _mm512_add_pd(a.w, b.w);
    const __m512d touch2 = _mm512_mul_round_pd(touch, touch, kRound);
    const __mmask8 near = _mm512_cmp_pd_mask(dist2, touch2, _CMP_NGE_UQ);  // !(d² ≥ t²)
    std::uint64_t held8;
    std::memcpy(&held8, holds, sizeof held8);
    const __mmask8 held = _mm512_cmpneq_epi64_mask(
        _mm512_and_si512(_mm512_srlv_epi64(_mm512_set1_epi64(static_cast<long long>(held8)),
                                           _mm512_set_epi64(56, 48, 40, 32, 24, 16, 8, 0)),
                         _mm512_set1_epi64(0xff)),
        _mm512_setzero_si512());
    const __mmask8 drop = static_cast<__mmask8>(~near & held);
    const __m256i offsets = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(k)),
                                             _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
    _mm256_mask_compressstoreu_epi32(touching + nt, near, offsets);
    _mm256_mask_compressstoreu_epi32(dropped + nd, drop, offsets);
    nt += static_cast<std::uint32_t>(__builtin_popcount(near));
    nd += static_cast<std::uint32_t>(__builtin_popcount(drop));
  }
#endif
};

}  // namespace

void Simulation::prepare_batch() {
  const std::size_t count = pairs_.material_count();
  batch_constants_.assign(count * count, {});
  batchable_ = config_.batched_contacts && pairs_.max_range() == 0.0;
  batch_cdt_ = batch_type_a_ = false;
  for (std::size_t a = 0; a < count; ++a)
    for (std::size_t b = 0; b < count; ++b) {
      const models::PairModel& pm = pairs_.get(static_cast<int>(a), static_cast<int>(b));
      const auto& hm = std::get<kHertz>(pm.params);
      const auto& rf = std::get<kRolling>(pm.params);
      const bool rolling = pm.mask & kRollingBit;
      using Model = models::RollingFriction::Model;
      batchable_ = batchable_ && (pm.mask & ~(kHertzBit | kRollingBit)) == 0 &&
                   (pm.mask & kHertzBit) && (!rolling || rf.model != Model::Epsd2);
      Batch::Constants& c = batch_constants_[a * count + b];
      c.e_star = hm.e_star, c.g_star = hm.g_star, c.mu_s = hm.mu_s;
      c.normal_damping = hm.normal_damping, c.tangential_damping = hm.tangential_damping;
      c.cap_contact = hm.cap == models::HertzMindlin::CapForce::Contact;
      c.mu_r = rolling ? rf.mu_r : 0.0;
      c.cdt = rolling && rf.model == Model::Cdt;
      batch_cdt_ = batch_cdt_ || c.cdt;
      batch_type_a_ = batch_type_a_ || (rolling && !c.cdt);
    }
  batch_tables_ = BatchTables{};
  batch_tables_used_ = count * count <= 16;
  for (std::size_t k = 0; k < batch_constants_.size() && batch_tables_used_; ++k) {
    const Batch::Constants& c = batch_constants_[k];
    const double values[8] = {c.e_star, c.g_star, c.normal_damping,          c.tangential_damping,
                              c.mu_s,   c.mu_r,   c.cap_contact ? 1.0 : 0.0, c.cdt ? 1.0 : 0.0};
    for (int v = 0; v < 8; ++v) batch_tables_.value[v][k] = values[v];
  }
}

void Simulation::pair_forces_batched(int part, std::size_t pair_begin, std::size_t pair_end) {
  auto& b = buffers_[part];
  const std::uint32_t own_end = partition_.first_index[part + 1];
  const auto& s = store_;
  const std::size_t materials = pairs_.material_count();
  // The springs only (PairHistory's Hertz–Mindlin column): the batch needs no other state.
  auto& springs = list_.history.column<kHertz>();
  Batch x;
  std::size_t lane_pair[Batch::lanes];
  int filled = 0;
  // False for a lane rounded to contact (Effects::evaluate's separated branch: its
  // history is reset); the pair holds state exactly when it is kept.
  auto keeps_contact = [&](int l, std::size_t p) {
    const bool touching = x.overlap[l] > 0.0;
    if (!touching) list_.history.reset(p);
    list_.holds_state[p] = touching;
    return touching;
  };
  // Adds the filled lanes' shares; the rolling torques only with a CDT pair, the
  // type A magnitudes only with a type A pair (batch_cdt_, batch_type_a_).
#if defined(__AVX512F__)
  // The same shares from rows (rows_of): each Vec3 one register, one masked
  // load-add-store per sum, in the same pair order and with the same sums.
  auto add_lanes = [&](auto rolling, auto resistance) {
    constexpr bool r = decltype(rolling)::value, m = decltype(resistance)::value;
    // The rows' bases and the part's end as locals: the intrinsics' stores may alias
    // anything, so members and captures would be read again after every add.
    const ShareBases own{store_.force.data(), store_.torque.data(), store_.rolling_torque.data(),
                         store_.rolling_resistance.data()};
    const ShareBases spill{b.force.data(), b.torque.data(), b.rolling.data(), b.resistance.data()};
    const std::uint32_t end = own_end;
    for (int g = 0; g < filled; g += 8) {
      __m256d f[8], ti[8], tj[8], tau[8], spring[8];
      rows_of(x.fx, x.fy, x.fz, g, f), rows_of(x.tix, x.tiy, x.tiz, g, ti);
      rows_of(x.tjx, x.tjy, x.tjz, g, tj), rows_of(x.sx, x.sy, x.sz, g, spring);
      if constexpr (r) rows_of(x.taux, x.tauy, x.tauz, g, tau);
      const int n = std::min(8, filled - g);
      for (int q = 0; q < n; ++q) {
        const int l = g + q;
        const std::size_t p = lane_pair[l];
        const auto [ia, ib] = list_.pairs[p];
        if (!keeps_contact(l, p)) continue;
        _mm256_mask_storeu_pd(springs[p].spring.data(), 0x7, spring[q]);
        auto share = [&](std::uint32_t i, __m256d fi, __m256d t, __m256d roll, double res) {
          const bool is_own = i < end;
          const std::uint32_t k = is_own ? i : i - end;
          const ShareBases& to = is_own ? own : spill;
          add_row(to.force[k], fi);
          add_row(to.torque[k], t);
          if constexpr (r) add_row(to.rolling[k], roll);
          if constexpr (m) to.resistance[k] += res;
        };
        // Without CDT pairs tau is not set and the rolling argument goes unused.
        share(ia, f[q], ti[q], r ? negated(tau[q]) : f[q], x.res_i[l]);
        share(ib, negated(f[q]), tj[q], r ? tau[q] : f[q], x.res_j[l]);
      }
    }
  };
#else
  auto add_lanes = [&](auto rolling, auto resistance) {
    for (int l = 0; l < filled; ++l) {
      const std::size_t p = lane_pair[l];
      const auto [ia, ib] = list_.pairs[p];
      if (!keeps_contact(l, p)) continue;
      springs[p].spring = Vec3(x.sx[l], x.sy[l], x.sz[l]);
      const Vec3 f(x.fx[l], x.fy[l], x.fz[l]), tau(x.taux[l], x.tauy[l], x.tauz[l]);
      constexpr bool r = decltype(rolling)::value, m = decltype(resistance)::value;
      add_share<r, m>(b, own_end, ia, f, Vec3(x.tix[l], x.tiy[l], x.tiz[l]), -tau, x.res_i[l]);
      add_share<r, m>(b, own_end, ib, -f, Vec3(x.tjx[l], x.tjy[l], x.tjz[l]), tau, x.res_j[l]);
    }
  };
#endif
  // Computes the filled lanes (the rest repeat lane 0) and adds their shares.
#if defined(__AVX512F__)
  std::uint32_t lane_a[Batch::lanes], lane_b[Batch::lanes], lane_kind[Batch::lanes];
  const Vec3* lane_spring[Batch::lanes];
  const bool tables = batch_tables_used_;
#endif
  auto flush = [&] {
#if defined(__AVX512F__)
    for (int l = filled; l < Batch::lanes; ++l) {  // the rest repeat lane 0, as pad does
      lane_a[l] = lane_a[0], lane_b[l] = lane_b[0], lane_spring[l] = lane_spring[0];
      lane_kind[l] = lane_kind[0];
    }
    for (int g = 0; g < Batch::lanes; g += 8) {
      gather_lanes(x, g, s, spheres_.data(), lane_a + g, lane_b + g, lane_spring + g);
      if (tables) constant_lanes(x, g, lane_kind + g, batch_tables_.value);
    }
    // Every lane is gathered; without tables only the filled lanes' constants are set.
    if (!tables) x.pad(filled);
#else
    x.pad(filled);
#endif
    x.compute(config_.dt);
    if (!batch_type_a_)
      add_lanes(std::bool_constant<true>{}, std::bool_constant<false>{});
    else if (!batch_cdt_)
      add_lanes(std::bool_constant<false>{}, std::bool_constant<true>{});
    else
      add_lanes(std::bool_constant<true>{}, std::bool_constant<true>{});
    filled = 0;
  };
  // A chunk's distance tests first (ChunkTest), then the lanes in pair order.
  ChunkTest chunk;
  for (std::size_t first = pair_begin; first < pair_end; first += ChunkTest::kSize) {
    chunk.run(list_, spheres_.data(), first, std::min(ChunkTest::kSize, pair_end - first));
    const std::uint32_t nd = chunk.dropped_count, nt = chunk.touching_count;
    const std::uint32_t *dropped = chunk.dropped, *touching = chunk.touching;
    for (std::uint32_t q = 0; q < nd; ++q) {
      const std::size_t p = first + dropped[q];
      list_.history.reset(p);
      list_.holds_state[p] = 0;
    }
    for (std::uint32_t q = 0; q < nt; ++q) {
      const std::size_t p = first + touching[q];
      // The springs stream from memory, 24 bytes a pair nearly in order: the hardware's
      // prefetch suffices (asking four touching pairs ahead measured alike, session 26).
      const auto [ia, ib] = list_.pairs[p];
      const auto kind = static_cast<std::uint32_t>(s.material[ia] * materials + s.material[ib]);
      const Vec3& spring = springs[p].spring;
#if defined(__AVX512F__)
      lane_a[filled] = ia, lane_b[filled] = ib, lane_spring[filled] = &spring;  // flush gathers
      lane_kind[filled] = kind;
      if (!tables) x.set_constants(filled, batch_constants_[kind]);
#else
      x.set_constants(filled, batch_constants_[kind]);
      const Eigen::Vector4d& sa = spheres_[ia];
      const Eigen::Vector4d& sb = spheres_[ib];
      gather(x, filled, s, sa.head<3>() - sb.head<3>(), sa[3], sb[3], ia, ib);
      x.sx[filled] = spring.x(), x.sy[filled] = spring.y(), x.sz[filled] = spring.z();
#endif
      lane_pair[filled++] = p;
      if (filled == Batch::lanes) flush();
    }
  }
  if (filled > 0) flush();
}

}  // namespace wetmix::core
