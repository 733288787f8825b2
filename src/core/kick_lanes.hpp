// The half kick and the drift of eight consecutive particles at once (AVX-512):
// the per-particle loops of kick.hpp and Simulation::drift_range ran ~280 scalar
// instructions a particle, most of them the x, y, z of the Vec3 arrays one by
// one. Here each array's eight Vec3 are read as three vectors and sorted into
// x, y, z lanes (two permutes per lane), the arithmetic runs on eight particles,
// and the results are sorted back. The operations are the scalar code's, with
// every a·b + c fused: on an AVX-512 build every kick goes through these lanes
// (both loops of a step, whichever thread), so run() and step() stay bit for bit
// equal; on other builds the scalar code runs. Equations as in kick.hpp.
#pragma once

#if defined(__AVX512F__)
#include <immintrin.h>

#include <cstdint>
#include <limits>

#include "core/particles.hpp"

namespace wetmix::core::lanes {

// Every a·b + c of the lanes is an explicit fma; no other product feeds a sum
// (the type A guard's ω·factor + 0 rounds the same fused or not), so the compiler's
// contraction cannot make one call site round differently from another.
inline __m512d mul(__m512d a, __m512d b) {
  return _mm512_mul_pd(a, b);
}
inline __m512d add(__m512d a, __m512d b) {
  return _mm512_add_pd(a, b);
}
inline __m512d sub(__m512d a, __m512d b) {
  return _mm512_sub_pd(a, b);
}
inline __m512d fma(__m512d a, __m512d b, __m512d c) {
  return _mm512_fmadd_pd(a, b, c);
}

struct V3 {
  __m512d x, y, z;
};

inline V3 fma(__m512d a, const V3& b, const V3& c) {
  return {fma(a, b.x, c.x), fma(a, b.y, c.y), fma(a, b.z, c.z)};
}
inline V3 fma(const V3& a, __m512d b, const V3& c) {
  return {fma(a.x, b, c.x), fma(a.y, b, c.y), fma(a.z, b, c.z)};
}
inline V3 mul(__m512d a, const V3& b) {
  return {mul(a, b.x), mul(a, b.y), mul(a, b.z)};
}
// a · b as x² + y², then z fused: (a_x b_x + a_y b_y) + a_z b_z.
inline __m512d dot(const V3& a, const V3& b) {
  return fma(a.z, b.z, fma(a.y, b.y, mul(a.x, b.x)));
}

// The masks of the three vectors that hold n ≤ 8 consecutive Vec3 (3n doubles).
struct Masks3 {
  __mmask8 m[3];
  explicit Masks3(int n) {
    const std::uint32_t bits = n >= 8 ? 0xffffffu : (1u << (3 * n)) - 1u;
    m[0] = static_cast<__mmask8>(bits), m[1] = static_cast<__mmask8>(bits >> 8);
    m[2] = static_cast<__mmask8>(bits >> 16);
  }
};

inline __m512i indices(std::int64_t a, std::int64_t b, std::int64_t c, std::int64_t d,
                       std::int64_t e, std::int64_t f, std::int64_t g, std::int64_t h) {
  return _mm512_set_epi64(h, g, f, e, d, c, b, a);
}

// Particles i … i+7 of a Vec3 array: three loads, x = elements 0, 3, …, 21.
inline V3 load(const Vec3* p, const Masks3& k) {
  const double* d = p->data();
  const __m512d a = _mm512_maskz_loadu_pd(k.m[0], d), b = _mm512_maskz_loadu_pd(k.m[1], d + 8),
                c = _mm512_maskz_loadu_pd(k.m[2], d + 16);
  const __m512d x = _mm512_permutex2var_pd(a, indices(0, 3, 6, 9, 12, 15, 0, 0), b);
  const __m512d y = _mm512_permutex2var_pd(a, indices(1, 4, 7, 10, 13, 0, 0, 0), b);
  const __m512d z = _mm512_permutex2var_pd(a, indices(2, 5, 8, 11, 14, 0, 0, 0), b);
  return {_mm512_permutex2var_pd(x, indices(0, 1, 2, 3, 4, 5, 10, 13), c),
          _mm512_permutex2var_pd(y, indices(0, 1, 2, 3, 4, 8, 11, 14), c),
          _mm512_permutex2var_pd(z, indices(0, 1, 2, 3, 4, 9, 12, 15), c)};
}

inline void store(Vec3* p, const V3& v, const Masks3& k) {
  double* d = p->data();
  const __m512d a =
      _mm512_permutex2var_pd(_mm512_permutex2var_pd(v.x, indices(0, 8, 0, 1, 9, 0, 2, 10), v.y),
                             indices(0, 1, 8, 3, 4, 9, 6, 7), v.z);
  const __m512d b =
      _mm512_permutex2var_pd(_mm512_permutex2var_pd(v.x, indices(0, 3, 11, 0, 4, 12, 0, 5), v.y),
                             indices(10, 1, 2, 11, 4, 5, 12, 7), v.z);
  const __m512d c =
      _mm512_permutex2var_pd(_mm512_permutex2var_pd(v.x, indices(13, 0, 6, 14, 0, 7, 15, 0), v.y),
                             indices(0, 13, 2, 3, 14, 5, 6, 15), v.z);
  _mm512_mask_storeu_pd(d, k.m[0], a);
  _mm512_mask_storeu_pd(d + 8, k.m[1], b);
  _mm512_mask_storeu_pd(d + 16, k.m[2], c);
}

inline void store_zero(Vec3* p, const Masks3& k) {
  double* d = p->data();
  const __m512d zero = _mm512_setzero_pd();
  _mm512_mask_storeu_pd(d, k.m[0], zero);
  _mm512_mask_storeu_pd(d + 8, k.m[1], zero);
  _mm512_mask_storeu_pd(d + 16, k.m[2], zero);
}

// Spheres (x, y, z, R) of particles i … i+7, 32 doubles.
inline void store_spheres(double* d, const V3& x, __m512d r, int n) {
  const __m512d t0 = _mm512_unpacklo_pd(x.x, x.y), t1 = _mm512_unpackhi_pd(x.x, x.y);
  const __m512d t2 = _mm512_unpacklo_pd(x.z, r), t3 = _mm512_unpackhi_pd(x.z, r);
  const __m512i low = indices(0, 1, 8, 9, 2, 3, 10, 11), high = indices(4, 5, 12, 13, 6, 7, 14, 15);
  const __m512d a = _mm512_permutex2var_pd(t0, low, t2), b = _mm512_permutex2var_pd(t1, low, t3);
  const __m512d c = _mm512_permutex2var_pd(t0, high, t2), e = _mm512_permutex2var_pd(t1, high, t3);
  const __m512d out[4] = {_mm512_shuffle_f64x2(a, b, 0x44), _mm512_shuffle_f64x2(a, b, 0xEE),
                          _mm512_shuffle_f64x2(c, e, 0x44), _mm512_shuffle_f64x2(c, e, 0xEE)};
  for (int q = 0; q < 4; ++q) {
    const int left = n - 2 * q;  // particles in this vector: 0, 1 or 2
    const __mmask8 m = left >= 2 ? 0xff : left == 1 ? 0x0f : 0x00;
    _mm512_mask_storeu_pd(d + 8 * q, m, out[q]);
  }
}

// One half kick of eight particles (kick.hpp): v += h a with a = F/m + g (given),
// ω += h I⁻¹ T, then the CDT guard or the type A guard. hi = h I⁻¹.
template <bool Cdt, bool TypeA>
inline void kick(__m512d h, const V3& a, __m512d hi, const V3& torque, const V3& rolling,
                 __m512d resistance, V3& v, V3& w) {
  const __m512d zero = _mm512_setzero_pd(), one = _mm512_set1_pd(1.0);
  v = fma(h, a, v);
  w = fma(hi, torque, w);
  if constexpr (Cdt) {
    // ω·d < 0 and |d|² > −ω·d: ω −= (ω·d/|d|²) d, else ω + d (kick.hpp).
    const V3 d = mul(hi, rolling);
    const __m512d dn2 = dot(d, d), along = dot(w, d);
    const __m512d minus_along = _mm512_xor_pd(along, _mm512_set1_pd(-0.0));
    const __mmask8 stop = _mm512_cmp_pd_mask(along, zero, _CMP_LT_OQ) &
                          _mm512_cmp_pd_mask(dn2, minus_along, _CMP_GT_OQ);
    const __m512d f = _mm512_mask_div_pd(one, stop, minus_along, dn2);  // −(ω·d)/|d|²
    w = fma(f, d, w);
  } else {
    w = {add(w.x, zero), add(w.y, zero), add(w.z, zero)};  // −0 becomes +0
  }
  if constexpr (TypeA) {
    // ω (1 − m/|ω|), or 0 when |ω| ≤ m, where m = h I⁻¹ Σ|τ| > 0 (kick.hpp).
    const __m512d m = mul(hi, resistance);
    const __mmask8 acts = _mm512_cmp_pd_mask(m, zero, _CMP_GT_OQ);
    const __m512d norm = _mm512_sqrt_pd(dot(w, w));
    const __m512d q = _mm512_mask_div_pd(zero, acts, m, norm);
    const __m512d factor = _mm512_max_pd(sub(one, q), zero);  // max(0, 1 − m/|ω|)
    const V3 scaled = mul(factor, w);
    w = {_mm512_mask_mov_pd(w.x, acts, add(scaled.x, zero)),
         _mm512_mask_mov_pd(w.y, acts, add(scaled.y, zero)),
         _mm512_mask_mov_pd(w.z, acts, add(scaled.z, zero))};
  }
}

}  // namespace wetmix::core::lanes

#endif

#if defined(__AVX512F__)
#include "core/simulation.hpp"

namespace wetmix::core {

namespace lanes {

inline __mmask8 first(int n) {
  return static_cast<__mmask8>((1u << n) - 1u);
}
inline __m512d load(const double* p, int n) {
  return _mm512_maskz_loadu_pd(first(n), p);
}
inline V3 splat(const Vec3& v) {
  return {_mm512_set1_pd(v.x()), _mm512_set1_pd(v.y()), _mm512_set1_pd(v.z())};
}

// The lanes whose x lies in the box (Eigen's AlignedBox::contains: min ≤ x ≤ max).
inline __mmask8 inside(const Eigen::AlignedBox3d& box, const V3& x) {
  const V3 lo = splat(box.min()), hi = splat(box.max());
  return _mm512_cmp_pd_mask(lo.x, x.x, _CMP_LE_OQ) & _mm512_cmp_pd_mask(lo.y, x.y, _CMP_LE_OQ) &
         _mm512_cmp_pd_mask(lo.z, x.z, _CMP_LE_OQ) & _mm512_cmp_pd_mask(x.x, hi.x, _CMP_LE_OQ) &
         _mm512_cmp_pd_mask(x.y, hi.y, _CMP_LE_OQ) & _mm512_cmp_pd_mask(x.z, hi.z, _CMP_LE_OQ);
}

// The lanes of n particles that Simulation::StateFilter::ok rejects.
inline __mmask8 rejected(double max_speed2, const Eigen::AlignedBox3d* domain, const V3& x,
                         const V3& v, const V3& w, int n) {
  const __m512d inf = _mm512_set1_pd(std::numeric_limits<double>::infinity());
  __mmask8 ok = _mm512_cmp_pd_mask(dot(v, v), _mm512_set1_pd(max_speed2), _CMP_LE_OQ) &
                _mm512_cmp_pd_mask(dot(w, w), inf, _CMP_LT_OQ) &
                _mm512_cmp_pd_mask(dot(x, x), inf, _CMP_LT_OQ);
  if (domain) ok &= inside(*domain, x);
  return static_cast<__mmask8>(~ok & first(n));
}

}  // namespace lanes

template <bool Cdt, bool TypeA>
bool Simulation::kick_lanes(std::uint32_t i, int n, double h, const StateFilter& filter) {
  using namespace lanes;
  auto& s = store_;
  const Masks3 k(n);
  const __m512d vh = _mm512_set1_pd(h), zero = _mm512_setzero_pd();
  const V3 a = fma(load(&s.force[i], k), load(&s.inv_mass[i], n), splat(config_.gravity));
  const __m512d hi = mul(vh, load(&s.inv_inertia[i], n));
  const V3 rolling = Cdt ? load(&s.rolling_torque[i], k) : V3{zero, zero, zero};
  const __m512d resistance = TypeA ? load(&s.rolling_resistance[i], n) : zero;
  V3 v = load(&s.velocity[i], k), w = load(&s.omega[i], k);
  lanes::kick<Cdt, TypeA>(vh, a, hi, load(&s.torque[i], k), rolling, resistance, v, w);
  store(&s.velocity[i], v, k);
  store(&s.omega[i], w, k);
  return rejected(filter.max_speed2, filter.domain, load(&s.position[i], k), v, w, n) == 0;
}

template <bool Close, bool Cdt, bool TypeA>
bool Simulation::drift_lanes(std::uint32_t i, int n, double h, const StateFilter& filter,
                             bool& moved, bool& outside) {
  using namespace lanes;
  auto& s = store_;
  const Masks3 k(n);
  const __m512d vh = _mm512_set1_pd(h), zero = _mm512_setzero_pd();
  const __m512d dt = _mm512_set1_pd(config_.dt), half_dt = _mm512_set1_pd(0.5 * config_.dt);
  const V3 force = load(&s.force[i], k), torque = load(&s.torque[i], k);
  const V3 a = fma(force, load(&s.inv_mass[i], n), splat(config_.gravity));  // F/m + g
  const __m512d inv_inertia = load(&s.inv_inertia[i], n), hi = mul(vh, inv_inertia);
  const V3 rolling = Cdt ? load(&s.rolling_torque[i], k) : V3{zero, zero, zero};
  const __m512d resistance = TypeA ? load(&s.rolling_resistance[i], n) : zero;
  V3 x = load(&s.position[i], k), v = load(&s.velocity[i], k), w = load(&s.omega[i], k);
  if constexpr (Close) {  // the last step's closing kick and its check
    lanes::kick<Cdt, TypeA>(vh, a, hi, torque, rolling, resistance, v, w);
    if (rejected(filter.max_speed2, filter.domain, x, v, w, n)) return false;
  }
  lanes::kick<Cdt, TypeA>(vh, a, hi, torque, rolling, resistance, v, w);
  x = fma(dt, v, x);
  store(&s.position[i], x, k);
  store(&s.velocity[i], v, k);
  store(&s.omega[i], w, k);
  store_spheres(spheres_[i].data(), x, load(&s.radius[i], n), n);
  store(&s.velocity_predicted[i], fma(half_dt, a, v), k);
  store(&s.omega_predicted[i], fma(mul(half_dt, inv_inertia), torque, w), k);
  store_zero(&s.force[i], k);
  store_zero(&s.torque[i], k);
  if constexpr (Cdt) store_zero(&s.rolling_torque[i], k);
  if constexpr (TypeA) _mm512_mask_storeu_pd(&s.rolling_resistance[i], first(n), zero);
  if (reference_.size() == s.size()) {  // drift_range's rebuild test
    const V3 r = load(&reference_[i], k);
    const V3 d = {sub(x.x, r.x), sub(x.y, r.y), sub(x.z, r.z)};
    const double half = 0.5 * config_.skin;
    moved |=
        (_mm512_cmp_pd_mask(dot(d, d), _mm512_set1_pd(half * half), _CMP_GT_OQ) & first(n)) != 0;
  }
  if (config_.remove_outside && config_.domain.has_value())
    outside |= static_cast<__mmask8>(~inside(*config_.domain, x) & first(n)) != 0;
  return true;
}

}  // namespace wetmix::core

#endif
