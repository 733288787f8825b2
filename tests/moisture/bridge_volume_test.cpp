// Bridge volume: paper eq. 5 against the mass-balance pair formula, and water conservation.
#include "moisture/bridge_volume.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "moisture/input_error.hpp"

namespace wm = wetmix::moisture;

namespace {
// Paper Table 5 densities, §4 diameters 12 mm and 5 mm, n_c = 6 (§2.2.1).
wm::WetGrain pebble(double moisture) {
  return {0.006, 2680.0, moisture, 6.0};
}
wm::WetGrain sand(double moisture) {
  return {0.0025, 2500.0, moisture, 6.0};
}
constexpr double kWater = 1000.0;
}  // namespace

TEST(BridgeVolume, Eq5EqualsTheTwoShareSumForLikeGrains) {
  for (double w : {0.001, 0.005, 0.017}) {
    const auto g = pebble(w);
    EXPECT_NEAR(wm::bridge_volume(g, g, kWater), wm::bridge_volume_like_pair(g, kWater),
                1e-12 * wm::bridge_volume_like_pair(g, kWater));
  }
}

TEST(BridgeVolume, Eq5ValueForPebbleAtOnePermille) {
  // V/R³ = 8 π ρ_p ω / (3 n_c ρ_l) = 8 π · 2680 · 0.001 / 18000.
  const double expected = 8.0 * std::numbers::pi * 2680.0 * 0.001 / 18000.0;
  EXPECT_NEAR(wm::bridge_volume_like_pair(pebble(0.001), kWater) / std::pow(0.006, 3), expected,
              1e-15);
  EXPECT_NEAR(expected, 3.742e-3, 1e-6);
}

TEST(BridgeVolume, WaterConservedInALikeNetwork) {
  // N grains with n_c contacts each make N n_c / 2 bridges: N V_w = (N n_c / 2) V_b.
  const auto g = sand(0.05);
  const double n = 1000.0;
  EXPECT_NEAR(n * wm::grain_water_volume(g, kWater),
              n * g.coordination_number / 2.0 * wm::bridge_volume(g, g, kWater),
              1e-12 * n * wm::grain_water_volume(g, kWater));
}

TEST(BridgeVolume, WaterConservedInAMixedNetwork) {
  // Complete bipartite network: 4 pebbles and 4 sand grains, each grain touching the 4 others
  // (n_c = 4): the 16 bridges hold exactly the water of the 8 grains.
  auto p = pebble(0.005);
  auto s = sand(0.084);
  p.coordination_number = 4.0;
  s.coordination_number = 4.0;
  const double in_bridges = 16.0 * wm::bridge_volume(p, s, kWater);
  const double on_grains =
      4.0 * wm::grain_water_volume(p, kWater) + 4.0 * wm::grain_water_volume(s, kWater);
  EXPECT_NEAR(in_bridges, on_grains, 1e-12 * on_grains);
}

TEST(BridgeVolume, MixedPairTakesEachSpeciesShare) {
  const auto p = pebble(0.005);
  const auto s = sand(0.084);
  const double share_p = 0.005 * 4.0 / 3.0 * std::numbers::pi * std::pow(0.006, 3) * 2680 / 6e3;
  const double share_s = 0.084 * 4.0 / 3.0 * std::numbers::pi * std::pow(0.0025, 3) * 2500 / 6e3;
  EXPECT_NEAR(wm::bridge_volume(p, s, kWater), share_p + share_s, 1e-12 * (share_p + share_s));
}

TEST(BridgeVolume, WetDryBasisRoundTrip) {
  EXPECT_NEAR(wm::dry_basis_moisture(0.2), 0.25, 1e-15);  // 0.2 kg water in 1 kg wet: 0.2/0.8
  EXPECT_NEAR(wm::wet_basis_moisture(0.25), 0.2, 1e-15);
  for (double w : {0.0, 0.01, 0.162})
    EXPECT_NEAR(wm::wet_basis_moisture(wm::dry_basis_moisture(w)), w, 1e-15);
}

TEST(BridgeVolume, BadInputThrowsWithKey) {
  try {
    wm::bridge_volume_like_pair(pebble(-0.01), kWater);
    FAIL() << "negative moisture accepted";
  } catch (const wm::InputError& e) {
    EXPECT_EQ(e.key(), "moisture");
  }
  EXPECT_THROW(wm::dry_basis_moisture(1.0), wm::InputError);
  EXPECT_THROW(wm::bridge_volume_like_pair(pebble(0.01), 0.0), wm::InputError);
  EXPECT_THROW(wm::grain_water_volume({0.0, 2500.0, 0.01, 6.0}, kWater), wm::InputError);
}
