// Mikami et al. 1998 regression against the numerical check table of physics.md §4a(i).
#include "moisture/mikami.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace wm = wetmix::moisture;

namespace {
constexpr double kR = 1e-3;

// F / (2 π R γ) at contact for equal spheres.
double reduced_contact(double v_star, double degrees, wm::MikamiLogBase base) {
  wm::Liquid liquid;
  liquid.contact_angle = degrees * std::numbers::pi / 180.0;
  wm::MikamiOptions options;
  options.log_base = base;
  return wm::mikami_force(0.0, v_star * std::pow(kR, 3), kR, kR, liquid, options) /
         (2.0 * std::numbers::pi * kR * liquid.surface_tension);
}
}  // namespace

TEST(Mikami, PhysicsMdTableNaturalLog) {
  const auto ln = wm::MikamiLogBase::natural;
  EXPECT_NEAR(reduced_contact(1e-2, 0, ln), 0.911, 6e-4);
  EXPECT_NEAR(reduced_contact(1e-2, 40, ln), 1.214, 6e-4);
  EXPECT_NEAR(reduced_contact(1e-3, 0, ln), 0.946, 6e-4);
  EXPECT_NEAR(reduced_contact(1e-3, 40, ln), 1.837, 6e-4);
}

TEST(Mikami, PhysicsMdTableDecimalLogIsSoulie) {
  const auto lg = wm::MikamiLogBase::decimal;
  EXPECT_NEAR(reduced_contact(1e-2, 0, lg), 0.874, 6e-4);
  EXPECT_NEAR(reduced_contact(1e-2, 40, lg), 0.767, 6e-4);
  EXPECT_NEAR(reduced_contact(1e-3, 0, lg), 0.888, 6e-4);
  EXPECT_NEAR(reduced_contact(1e-3, 40, lg), 0.914, 6e-4);
}

TEST(Mikami, HalfGapOptionEqualsFullGapAtHalfTheDistance) {
  const wm::Liquid water;
  wm::MikamiOptions half;
  half.gap = wm::MikamiGap::half;
  const double volume = 1e-2 * std::pow(kR, 3);
  const double gap = 0.02 * kR;
  EXPECT_DOUBLE_EQ(wm::mikami_force(gap, volume, kR, kR, water, half),
                   wm::mikami_force(gap / 2, volume, kR, kR, water, {}));
  EXPECT_DOUBLE_EQ(wm::mikami_rupture_distance(volume, kR, kR, 0.0, half),
                   2.0 * wm::mikami_rupture_distance(volume, kR, kR, 0.0, {}));
}

TEST(Mikami, RadiusOptionsAgreeForEqualSpheresExceptEffective) {
  const wm::Liquid water;
  const double volume = 1e-2 * std::pow(kR, 3);
  wm::MikamiOptions harmonic;
  harmonic.radius = wm::MikamiRadius::harmonic_mean;
  EXPECT_NEAR(wm::mikami_force(0.01 * kR, volume, kR, kR, water, harmonic),
              wm::mikami_force(0.01 * kR, volume, kR, kR, water, {}), 1e-15);
  // R* = R/2 for equal spheres: at contact F̂ changes with V̂ = 8 V/R³, the prefactor halves.
  wm::MikamiOptions effective;
  effective.radius = wm::MikamiRadius::effective;
  const auto k = wm::mikami_particle_coefficients(8e-2, 0.0, wm::MikamiLogBase::decimal);
  EXPECT_NEAR(wm::mikami_force(0.0, volume, kR, kR, water, effective),
              std::numbers::pi * kR / 2 * water.surface_tension * (std::exp(k.b) + k.c), 1e-15);
}

TEST(Mikami, RuptureRegression) {
  const double volume = 1e-3 * std::pow(kR, 3);
  EXPECT_NEAR(wm::mikami_rupture_distance(volume, kR, kR, 0.0), 0.99 * std::pow(1e-3, 0.34) * kR,
              1e-15);
  EXPECT_NEAR(wm::mikami_wall_rupture_distance(volume, kR, 0.0), 0.95 * std::pow(1e-3, 0.32) * kR,
              1e-15);
}

TEST(Mikami, WallForceFromWallCoefficients) {
  const wm::Liquid water;
  const auto k = wm::mikami_wall_coefficients(1e-2, 0.0, wm::MikamiLogBase::decimal);
  EXPECT_NEAR(k.c, 0.013 * -2.0 + 0.18, 1e-15);
  EXPECT_NEAR(wm::mikami_wall_force(0.0, 1e-2 * std::pow(kR, 3), kR, water),
              std::numbers::pi * kR * water.surface_tension * (std::exp(k.b) + k.c), 1e-15);
}
