// Eight particles' Vec3 as three AVX-512 vectors (x, y, z lanes) and the arithmetic
// on them, for kick_lanes.hpp and the neighbour list's candidate tests
// (neighbor_list.cpp). Each array's eight Vec3 are read as three vectors and
// sorted into x, y, z lanes (two permutes per lane), and sorted back.
#pragma once

#if defined(__AVX512F__)
#include <immintrin.h>

#include <cstdint>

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

}  // namespace wetmix::core::lanes

#endif
