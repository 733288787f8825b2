// Willett et al. 2000 regression against the reference values of physics.md §4b/§4c, the rupture
// distances against their closed forms, and the shape of the force-separation curve.
#include "moisture/willett.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "moisture/input_error.hpp"

namespace wm = wetmix::moisture;

namespace {
constexpr double kR = 1e-3;  // equal spheres, so R of eq. 9 is kR
const wm::Liquid kWater{};

// F / (2 π R γ) for equal spheres at gap s = s_over_r R and V = v_star R³.
double full_reduced(double s_over_r, double v_star) {
  return wm::willett_force(s_over_r * kR, v_star * std::pow(kR, 3), kR, kR, kWater) /
         (2.0 * std::numbers::pi * kR * kWater.surface_tension);
}
double simplified_reduced(double s_over_r, double v_star) {
  return wm::willett_simplified_force(s_over_r * kR, v_star * std::pow(kR, 3), kR, kR, kWater) /
         (2.0 * std::numbers::pi * kR * kWater.surface_tension);
}
}  // namespace

TEST(Willett, ContactValuesOfPhysicsMd4b) {
  EXPECT_NEAR(full_reduced(0.0, 1e-3), 0.919, 6e-4);
  EXPECT_NEAR(full_reduced(0.0, 1e-2), 0.872, 6e-4);
}

TEST(Willett, SeparatedValuesOfPhysicsMd4c) {
  EXPECT_NEAR(full_reduced(0.01, 1e-3), 0.621, 6e-4);
  EXPECT_NEAR(full_reduced(0.05, 1e-3), 0.130, 6e-4);
  EXPECT_NEAR(simplified_reduced(0.0, 1e-3), 1.000, 6e-4);
  EXPECT_NEAR(simplified_reduced(0.01, 1e-3), 0.632, 6e-4);
  EXPECT_NEAR(simplified_reduced(0.05, 1e-3), 0.112, 6e-4);
}

TEST(Willett, OverlapHeldAtContactValue) {
  EXPECT_DOUBLE_EQ(full_reduced(-0.01, 1e-3), full_reduced(0.0, 1e-3));
  EXPECT_DOUBLE_EQ(simplified_reduced(-0.01, 1e-3), simplified_reduced(0.0, 1e-3));
}

TEST(Willett, F4NegativeOverValidRangeSoContactLimitIsExpF1) {
  // physics.md §4b: f4 < 0 for V* = 1e-4..1e-1, θ = 0..40°, which makes F* -> exp(f1) as S+ -> 0.
  for (double v : {1e-4, 1e-3, 1e-2, 1e-1})
    for (double deg : {0.0, 20.0, 40.0})
      EXPECT_LT(wm::willett_coefficients(v, deg * std::numbers::pi / 180).f4, 0.0);
}

TEST(Willett, ForceSeparationCurveContinuousAndDecreasing) {
  for (double v_star : {1e-3, 1e-2, 5e-2}) {
    const double volume = v_star * std::pow(kR, 3);
    const double rupture = wm::lian_rupture_distance(volume, 0.0);
    const int n = 4000;
    double previous = wm::willett_force(-1e-3 * kR, volume, kR, kR, kWater);
    double largest_step = 0.0;
    for (int i = 0; i <= n; ++i) {
      const double force = wm::willett_force(rupture * i / n, volume, kR, kR, kWater);
      EXPECT_LE(force, previous * (1 + 1e-12)) << "V*=" << v_star << " i=" << i;
      largest_step = std::max(largest_step, previous - force);
      previous = force;
    }
    const double contact = wm::willett_force(0.0, volume, kR, kR, kWater);
    EXPECT_LT(largest_step, 0.01 * contact) << "jump in the curve at V*=" << v_star;
    EXPECT_NEAR(wm::willett_force(1e-9 * kR, volume, kR, kR, kWater), contact, 1e-4 * contact);
  }
}

TEST(Willett, RuptureDistances) {
  const double volume = 1e-3 * std::pow(kR, 3);
  // Lian: (1 + θ/2) V^(1/3) = 0.1 R at θ = 0; Willett eq. 15: R (0.1 + 0.1 · 0.01) = 0.101 R.
  EXPECT_NEAR(wm::lian_rupture_distance(volume, 0.0), 0.1 * kR, 1e-15);
  EXPECT_NEAR(wm::willett_rupture_distance(volume, kR, kR, 0.0), 0.101 * kR, 1e-15);
  EXPECT_NEAR(wm::lian_rupture_distance(volume, 0.5), 1.25 * 0.1 * kR, 1e-15);
  // Unlike spheres use R = 2 R1 R2 / (R1 + R2) (paper eq. 9): 6 mm and 2.5 mm give 60/17 mm.
  EXPECT_NEAR(wm::willett_radius(0.006, 0.0025), 0.06 / 17.0, 1e-15);
}

TEST(Willett, FlatWallIsTheLargeRadiusLimit) {
  const double wall = std::numeric_limits<double>::infinity();
  const double volume = 1e-3 * std::pow(kR, 3), gap = 0.01 * kR;
  EXPECT_EQ(wm::willett_radius(kR, wall), 2 * kR);
  const double wall_force = wm::willett_force(gap, volume, kR, wall, kWater);
  EXPECT_NEAR(wall_force, wm::willett_force(gap, volume, kR, 1e9 * kR, kWater), 1e-6 * wall_force);
  EXPECT_NEAR(wm::willett_rupture_distance(volume, kR, wall, 0.0),
              wm::willett_rupture_distance(volume, kR, 1e9 * kR, 0.0), 1e-12 * kR);
}

TEST(Willett, ValidatedRange) {
  EXPECT_TRUE(wm::willett_in_validated_range(0.1, 0.0));
  EXPECT_FALSE(wm::willett_in_validated_range(0.11, 0.0));
  EXPECT_FALSE(wm::willett_in_validated_range(0.01, 51.0 * std::numbers::pi / 180));
  // Paper sand (R = 2.5 mm, ρ = 2500, n_c = 6): V* = 3.49 ω leaves the range above ω = 0.0286.
  const double per_moisture = 8.0 * std::numbers::pi * 2500.0 / 18000.0;
  EXPECT_TRUE(wm::willett_in_validated_range(per_moisture * 0.028, 0.0));
  EXPECT_FALSE(wm::willett_in_validated_range(per_moisture * 0.029, 0.0));
}

TEST(Willett, BadInputThrows) {
  EXPECT_THROW(wm::willett_force(0.0, 0.0, kR, kR, kWater), wm::InputError);
  EXPECT_THROW(wm::willett_force(0.0, 1e-12, -kR, kR, kWater), wm::InputError);
  wm::Liquid bad = kWater;
  bad.contact_angle = 2.0;
  EXPECT_THROW(wm::willett_force(0.0, 1e-12, kR, kR, bad), wm::InputError);
}
