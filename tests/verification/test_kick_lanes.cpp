// The AVX-512 lanes of the half kick (src/core/kick_lanes.hpp) against the half kick's
// equations (kick.hpp) written out per particle with the same fused steps: bit for
// bit, for every fill of the eight lanes, with the CDT and type A guards stopping
// and not stopping a spin; and the lanes' loads and stores touch no particle beyond
// the n they are given.
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "core/kick_lanes.hpp"

#if defined(__AVX512F__)

namespace {

using wetmix::core::Vec3;
namespace lanes = wetmix::core::lanes;

double dot(const Vec3& a, const Vec3& b) {
  return std::fma(a.z(), b.z(), std::fma(a.y(), b.y(), a.x() * b.x()));
}
Vec3 fma(double a, const Vec3& b, const Vec3& c) {
  return {std::fma(a, b.x(), c.x()), std::fma(a, b.y(), c.y()), std::fma(a, b.z(), c.z())};
}

struct Particle {
  Vec3 v, w, a, torque, rolling;
  double hi, resistance;
};

// kick.hpp's half kick, one particle: v += h a; ω += h I⁻¹ T; the CDT guard (ω·d < 0
// and |d|² > −ω·d: ω −= (ω·d/|d|²) d, else ω + d) or +0; the type A guard.
void reference_kick(bool cdt, bool type_a, double h, Particle& p) {
  p.v = fma(h, p.a, p.v);
  Vec3 w = fma(p.hi, p.torque, p.w);
  if (cdt) {
    const Vec3 d(p.hi * p.rolling.x(), p.hi * p.rolling.y(), p.hi * p.rolling.z());
    const double dn2 = dot(d, d), along = dot(w, d);
    const double f = (along < 0.0 && dn2 > -along) ? -along / dn2 : 1.0;
    w = fma(f, d, w);
  } else {
    w.array() += 0.0;
  }
  const double m = p.hi * p.resistance;
  if (type_a && m > 0.0) {
    const double factor = std::max(1.0 - m / std::sqrt(dot(w, w)), 0.0);
    w = Vec3(factor * w.x() + 0.0, factor * w.y() + 0.0, factor * w.z() + 0.0);
  }
  p.w = w;
}

// Eight particles: spins that the rolling torque stops, reverses (guarded), or
// leaves turning; resistances above and below |ω|; some with no torque at all.
std::vector<Particle> particles(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto vec = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  std::vector<Particle> out(8);
  for (int l = 0; l < 8; ++l) {
    Particle& p = out[l];
    p.v = vec(), p.w = vec(), p.a = vec(), p.torque = 0.1 * vec();
    p.hi = 0.5 + 0.5 * u(rng);
    p.rolling = (l % 3 == 0) ? Vec3(-3.0 * p.w) : (l % 3 == 1 ? Vec3(0.01 * vec()) : Vec3::Zero());
    p.resistance = (l % 2 == 0) ? 4.0 * std::abs(u(rng)) : 0.0;
    if (l == 7) p.torque = Vec3::Zero(), p.w = Vec3(-0.0, 0.0, -0.0);
  }
  return out;
}

template <bool Cdt, bool TypeA>
void expect_lanes_equal_reference(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const double h = 1.3e-3;
  for (int n = 1; n <= 8; ++n) {
    std::vector<Particle> ps = particles(rng);
    std::vector<Vec3> v(9), w(9), a(9), torque(9), rolling(9);
    std::vector<double> hi(9), resistance(9);
    for (int l = 0; l < 8; ++l) {
      v[l] = ps[l].v, w[l] = ps[l].w, a[l] = ps[l].a, torque[l] = ps[l].torque;
      rolling[l] = ps[l].rolling, hi[l] = ps[l].hi, resistance[l] = ps[l].resistance;
    }
    const lanes::Masks3 k(n);
    lanes::V3 lv = lanes::load(v.data(), k), lw = lanes::load(w.data(), k);
    lanes::kick<Cdt, TypeA>(_mm512_set1_pd(h), lanes::load(a.data(), k), lanes::load(hi.data(), n),
                            lanes::load(torque.data(), k), lanes::load(rolling.data(), k),
                            lanes::load(resistance.data(), n), lv, lw);
    std::vector<Vec3> out_v(v), out_w(w);
    lanes::store(out_v.data(), lv, k);
    lanes::store(out_w.data(), lw, k);
    for (int l = 0; l < 9; ++l) {
      Particle p = ps[std::min(l, 7)];
      if (l < n) reference_kick(Cdt, TypeA, h, p);
      const Vec3 want_v = l < n ? p.v : v[l], want_w = l < n ? p.w : w[l];
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(std::bit_cast<std::uint64_t>(out_v[l][c]),
                  std::bit_cast<std::uint64_t>(want_v[c]))
            << "n " << n << " lane " << l << " v[" << c << "]";
        EXPECT_EQ(std::bit_cast<std::uint64_t>(out_w[l][c]),
                  std::bit_cast<std::uint64_t>(want_w[c]))
            << "n " << n << " lane " << l << " w[" << c << "]";
      }
    }
  }
}

TEST(KickLanes, MatchTheHalfKickBitForBitWithCdt) {
  expect_lanes_equal_reference<true, false>(1);
}
TEST(KickLanes, MatchTheHalfKickBitForBitWithTypeA) {
  expect_lanes_equal_reference<false, true>(2);
}
TEST(KickLanes, MatchTheHalfKickBitForBitWithBoth) {
  expect_lanes_equal_reference<true, true>(3);
}
TEST(KickLanes, MatchTheHalfKickBitForBitWithNeither) {
  expect_lanes_equal_reference<false, false>(4);
}

// The guards did something in these cases: a CDT-stopped spin component and a type A
// spin set to zero appear among the lanes (so the test above is not of a no-op).
TEST(KickLanes, TheGuardsActInTheTestedCases) {
  std::mt19937_64 rng(1);
  const std::vector<Particle> ps = particles(rng);
  Particle cdt = ps[0], type_a = ps[0];
  reference_kick(true, false, 1.3e-3, cdt);
  const Vec3 d = cdt.hi * ps[0].rolling;
  EXPECT_NEAR(dot(cdt.w, d), 0.0, 1e-12);  // ω's component along d removed, not reversed
  type_a.resistance = 1e9;
  reference_kick(false, true, 1.3e-3, type_a);
  EXPECT_EQ(type_a.w, Vec3::Zero());
}

TEST(KickLanes, LoadsAndStoresKeepToTheirParticles) {
  for (int n = 1; n <= 8; ++n) {
    std::vector<Vec3> in(9), out(9, Vec3::Constant(-7.0));
    std::vector<double> radius(9);
    for (int l = 0; l < 9; ++l) in[l] = Vec3(l + 0.1, l + 0.2, l + 0.3), radius[l] = l + 0.4;
    in[8] = Vec3::Constant(std::nan(""));  // beyond n: must not be read into a lane
    const lanes::Masks3 k(n);
    const lanes::V3 x = lanes::load(in.data(), k);
    lanes::store(out.data(), x, k);
    std::vector<Eigen::Vector4d> spheres(9, Eigen::Vector4d::Constant(-7.0));
    lanes::store_spheres(spheres[0].data(), x, lanes::load(radius.data(), n), n);
    for (int l = 0; l < 9; ++l) {
      const Vec3 want = l < n ? in[l] : Vec3::Constant(-7.0);
      EXPECT_EQ(out[l], want) << "n " << n << " particle " << l;
      const Eigen::Vector4d sphere =
          l < n ? Eigen::Vector4d(in[l].x(), in[l].y(), in[l].z(), radius[l])
                : Eigen::Vector4d::Constant(-7.0);
      EXPECT_EQ(spheres[l], sphere) << "n " << n << " particle " << l;
    }
  }
}

}  // namespace

#else
TEST(KickLanes, NotBuilt) {
  GTEST_SKIP() << "not an AVX-512 build: the scalar kick runs";
}
#endif
