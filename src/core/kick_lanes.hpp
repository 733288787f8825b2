// The half kick and the drift of eight consecutive particles at once (AVX-512):
// the per-particle loops of kick.hpp and Simulation::drift_range ran ~280 scalar
// instructions a particle, most of them the x, y, z of the Vec3 arrays one by
// one. Here the arrays are read as lanes (lanes.hpp), the arithmetic runs on
// eight particles, and the results are sorted back. The operations are the scalar
// code's, with every a·b + c fused: on an AVX-512 build every kick goes through these lanes
// (both loops of a step, whichever thread), so run() and step() stay bit for bit
// equal; on other builds the scalar code runs. Equations as in kick.hpp.
#pragma once

#if defined(__AVX512F__)
#include <immintrin.h>

#include <cstdint>
#include <limits>

#include "core/lanes.hpp"
#include "core/particles.hpp"

namespace wetmix::core::lanes {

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
