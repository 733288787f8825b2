// Angle of repose: synthetic heaps whose surface angle is known exactly.

#include "analysis/angle_of_repose.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "analysis/input_error.hpp"
#include "synthetic_heaps.hpp"

namespace wetmix::analysis {
namespace {

using testing::SphereSet;

constexpr double kSandRadius = 2.5e-3;    // 5 mm sand (paper §4)
constexpr double kPebbleRadius = 6.0e-3;  // 12 mm pebbles (paper §4)
constexpr double kTolerance = 0.5;        // degrees, the required accuracy

double tan_deg(double degrees) {
  return std::tan(degrees * std::numbers::pi / 180.0);
}

// A random sand cone whose nominal toe lies 30 diameters from the axis: H = 30 d·tanα.
SphereSet sand_cone(double angle_deg, bool poured, std::uint64_t seed = 7) {
  const double toe = 30 * 2 * kSandRadius;
  return testing::random_cone(kSandRadius, toe * tan_deg(angle_deg), angle_deg, seed, poured);
}

void expect_angle(const AngleOfReposeResult& result, double angle_deg) {
  EXPECT_TRUE(result.usable) << result.reason;
  EXPECT_NEAR(result.angle_deg, angle_deg, kTolerance);
  EXPECT_NEAR(result.pooled_angle_deg, angle_deg, kTolerance);
}

class ConeAngle : public ::testing::TestWithParam<double> {};

// Loose random sequential packing: the surface has gaps and buried grains show through.
TEST_P(ConeAngle, RecoversLooseRandomCone) {
  expect_angle(angle_of_repose(sand_cone(GetParam(), false).arrays()), GetParam());
}

// Grains resting on the free surface first, as on a poured heap, then the interior.
TEST_P(ConeAngle, RecoversPouredRandomCone) {
  expect_angle(angle_of_repose(sand_cone(GetParam(), true).arrays()), GetParam());
}

INSTANTIATE_TEST_SUITE_P(TenToFortyFive, ConeAngle, ::testing::Values(10.0, 20.0, 30.0, 45.0));

struct ShallowCase {
  double layers;  // apex height in pebble diameters
  double angle_deg;
};

class ShallowPebbleHeap : public ::testing::TestWithParam<ShallowCase> {};

// Two to three layers of 12 mm pebbles, like the deposit of the 104 mm cylinder (physics.md §8).
TEST_P(ShallowPebbleHeap, RecoversAngleWithinHalfDegree) {
  const auto [layers, angle] = GetParam();
  const double apex = layers * 2 * kPebbleRadius;
  const SphereSet heap = testing::random_cone(kPebbleRadius, apex, angle, 3, true);
  const AngleOfReposeResult result = angle_of_repose(heap.arrays());
  expect_angle(result, angle);
  EXPECT_LE(result.height, apex);  // every grain lies under the cone
  EXPECT_GT(result.height, apex - 2 * kPebbleRadius);
}

INSTANTIATE_TEST_SUITE_P(TwoToThreeLayers, ShallowPebbleHeap,
                         ::testing::Values(ShallowCase{2.0, 10.0}, ShallowCase{2.5, 10.0},
                                           ShallowCase{3.0, 10.0}, ShallowCase{3.0, 15.0}));

TEST(AngleOfRepose, FlatMonolayerHasNoUsableFlank) {
  const SphereSet layer = testing::flat_monolayer(kPebbleRadius, 0.15);
  const AngleOfReposeResult result = angle_of_repose(layer.arrays());
  EXPECT_FALSE(result.usable);
  EXPECT_NE(result.reason.find("flat"), std::string::npos) << result.reason;
  EXPECT_NEAR(result.height, 2 * kPebbleRadius, 1e-12);
  EXPECT_NEAR(result.angle_deg, 0.0, 1e-9);
  // What it can still give: the crude angle of a disc of height d and radius ≤ 0.15 m.
  EXPECT_GE(result.crude_angle_deg, std::atan2(2 * kPebbleRadius, 0.15) * 180 / std::numbers::pi);
}

// A collapsed column: two flat layers, the upper one narrower (physics.md §8: H ≈ 27 mm,
// run-out ≈ 0.135 m). Its flank fit is not a repose angle; the crude angle is still reported.
TEST(AngleOfRepose, FlatToppedDepositIsFlaggedButKeepsCrudeAngle) {
  const double run_out = 0.135;
  const SphereSet deposit = testing::flat_topped_deposit(kPebbleRadius, {run_out, 0.11});
  const AngleOfReposeResult result = angle_of_repose(deposit.arrays());
  EXPECT_FALSE(result.usable);
  EXPECT_NE(result.reason.find("flat"), std::string::npos) << result.reason;
  const double height = 4 * kPebbleRadius;  // two layers of 12 mm
  EXPECT_NEAR(result.height, height, 1e-12);
  // The outermost lattice grains reach between run_out − d and run_out.
  EXPECT_LE(result.base_radius, run_out + 1e-12);
  EXPECT_GE(result.base_radius, run_out - 2 * kPebbleRadius);
  const double deg = 180 / std::numbers::pi;
  EXPECT_GE(result.crude_angle_deg, std::atan(height / run_out) * deg - 1e-9);
  EXPECT_LE(result.crude_angle_deg, std::atan(height / (run_out - 2 * kPebbleRadius)) * deg);
}

TEST(AngleOfRepose, RotationAboutVerticalLeavesResultUnchanged) {
  const SphereSet cone = sand_cone(20.0, false);
  const AngleOfReposeResult reference = angle_of_repose(cone.arrays());
  for (double turn : {7.0, 17.0, 33.0, 90.0}) {
    const SphereSet turned = testing::rotated_about_vertical(cone, turn, {0.0, 0.0});
    const AngleOfReposeResult result = angle_of_repose(turned.arrays());
    EXPECT_NEAR(result.angle_deg, reference.angle_deg, kTolerance) << "turned " << turn;
    EXPECT_NEAR(result.pooled_angle_deg, reference.pooled_angle_deg, kTolerance);
    EXPECT_NEAR(result.height, reference.height, 1e-12);
    EXPECT_NEAR(result.base_radius, reference.base_radius, 1e-9);
  }
}

TEST(AngleOfRepose, HeapAwayFromOriginOnRaisedFloorGivesSameResult) {
  const SphereSet cone = sand_cone(30.0, true);
  SphereSet moved = cone;
  for (auto& p : moved.positions) p += Eigen::Vector3d(0.3, -0.2, 0.1);
  AngleOfReposeOptions raised;
  raised.floor_z = 0.1;
  const AngleOfReposeResult reference = angle_of_repose(cone.arrays());
  const AngleOfReposeResult result = angle_of_repose(moved.arrays(), raised);
  EXPECT_NEAR(result.axis_xy.x(), reference.axis_xy.x() + 0.3, 1e-12);
  EXPECT_NEAR(result.axis_xy.y(), reference.axis_xy.y() - 0.2, 1e-12);
  EXPECT_NEAR(result.height, reference.height, 1e-12);
  EXPECT_NEAR(result.angle_deg, reference.angle_deg, 0.05);  // bins may differ by rounding
}

TEST(AngleOfRepose, PerfectAxisymmetricConeHasZeroSpread) {
  const double angle = 30.0;
  const SphereSet cone = testing::ring_cone(kSandRadius, 0.1, angle, 0.7 * kSandRadius, 16 * 40);
  const AngleOfReposeResult result = angle_of_repose(cone.arrays());
  EXPECT_TRUE(result.usable) << result.reason;
  EXPECT_EQ(result.fitted_sectors, 16);
  EXPECT_NEAR(result.angle_spread_deg, 0.0, 1e-9);
  EXPECT_NEAR(result.angle_deg, angle, 1e-9);
  EXPECT_NEAR(result.pooled_r_squared, 1.0, 1e-12);
}

// One grain per sector and ring; the grain of sector 0 on one flank ring is sunk by 2 d, as
// when a bin catches no surface grain.
TEST(AngleOfRepose, SunkGrainIsAHoleAndLeavesTheFitExact) {
  const double angle = 30.0, spacing = 1.3 * 2 * kSandRadius;
  SphereSet cone = testing::ring_cone(kSandRadius, 0.1, angle, spacing, 16);
  const int ring = 12, per_ring = 16;  // r = 12 · spacing ≈ 78 mm, inside the flank window
  cone.positions[(ring - 1) * per_ring].z() -= 4 * kSandRadius;
  const AngleOfReposeResult result = angle_of_repose(cone.arrays());
  EXPECT_EQ(result.holes, 1);
  EXPECT_NEAR(result.sectors[0].angle_deg, angle, 1e-9);
  AngleOfReposeOptions keep_all;
  keep_all.hole_depth_diameters = 0.0;
  const AngleOfReposeResult unfiltered = angle_of_repose(cone.arrays(), keep_all);
  EXPECT_EQ(unfiltered.holes, 0);
  EXPECT_GT(std::abs(unfiltered.sectors[0].angle_deg - angle), 0.1);
}

TEST(AngleOfRepose, StepEdgeIsNotAHole) {
  const SphereSet deposit = testing::flat_topped_deposit(kPebbleRadius, {0.135, 0.11});
  EXPECT_EQ(angle_of_repose(deposit.arrays()).holes, 0);
}

TEST(AngleOfRepose, FewStrayGrainsDoNotMoveBaseRadiusOrAngle) {
  SphereSet cone = sand_cone(30.0, true);
  const AngleOfReposeResult clean = angle_of_repose(cone.arrays());
  for (int k = 0; k < 10; ++k) {  // 0.1 % of the grains, rolled far out
    const double theta = 0.6 * k;
    cone.add({0.5 * std::cos(theta), 0.5 * std::sin(theta), kSandRadius}, kSandRadius);
  }
  const AngleOfReposeResult result = angle_of_repose(cone.arrays());
  EXPECT_NEAR(result.base_radius, clean.base_radius, 2 * kSandRadius);
  EXPECT_NEAR(result.angle_deg, 30.0, kTolerance);
}

TEST(AngleOfRepose, MaterialFilterIgnoresOtherMaterials) {
  SphereSet mixed = sand_cone(30.0, true);
  const AngleOfReposeResult alone = angle_of_repose(mixed.arrays());
  for (int k = 0; k < 200; ++k) mixed.add({0.3 + 0.01 * k, 0.0, 0.05}, kPebbleRadius, 1);
  AngleOfReposeOptions options;
  options.materials = {0};
  const AngleOfReposeResult filtered = angle_of_repose(mixed.arrays(), options);
  EXPECT_EQ(filtered.particles_used, alone.particles_used);
  EXPECT_DOUBLE_EQ(filtered.angle_deg, alone.angle_deg);
  EXPECT_DOUBLE_EQ(filtered.base_radius, alone.base_radius);
}

TEST(AngleOfRepose, FixedAndApexAxesRecoverCenteredCone) {
  const SphereSet cone = sand_cone(30.0, true);
  for (HeapAxis axis : {HeapAxis::fixed, HeapAxis::apex}) {
    AngleOfReposeOptions options;
    options.axis = axis;
    expect_angle(angle_of_repose(cone.arrays(), options), 30.0);
  }
}

TEST(AngleOfRepose, WedgeSectorsAlsoWorkOnPouredCone) {
  AngleOfReposeOptions options;
  options.shape = SectorShape::wedge;
  options.sectors = 36;
  expect_angle(angle_of_repose(sand_cone(30.0, true).arrays(), options), 30.0);
}

TEST(AngleOfRepose, BadOptionsThrowWithKey) {
  const SphereSet cone = sand_cone(30.0, true);
  auto key_of = [&](AngleOfReposeOptions options) {
    try {
      angle_of_repose(cone.arrays(), options);
    } catch (const InputError& error) {
      return error.key();
    }
    return std::string("no error");
  };
  EXPECT_EQ(key_of({.sectors = 0}), "angle_of_repose.sectors");
  EXPECT_EQ(key_of({.flank_min_fraction = 0.8, .flank_max_fraction = 0.2}),
            "angle_of_repose.flank_fraction");
  EXPECT_EQ(key_of({.base_radius_quantile = 1.5}), "angle_of_repose.base_radius_quantile");
  const std::vector<double> short_radii(3, kSandRadius);
  EXPECT_THROW(angle_of_repose({cone.positions, short_radii, {}, {}}), InputError);
}

TEST(AngleOfRepose, JsonCarriesVerdictAndSurface) {
  const AngleOfReposeResult result = angle_of_repose(sand_cone(20.0, true).arrays());
  const nlohmann::json json = result;
  EXPECT_EQ(json.at("usable").get<bool>(), result.usable);
  EXPECT_DOUBLE_EQ(json.at("angle_deg").get<double>(), result.angle_deg);
  EXPECT_EQ(json.at("surface").size(), result.surface.size());
  EXPECT_EQ(json.at("sectors").size(), 16u);
  const nlohmann::json options = AngleOfReposeOptions{};
  EXPECT_EQ(options.at("sectors").get<int>(), 16);
}

TEST(AngleOfRepose, NoParticlesOfMaterialIsNotUsable) {
  const SphereSet cone = sand_cone(20.0, true);
  AngleOfReposeOptions options;
  options.materials = {5};
  const AngleOfReposeResult result = angle_of_repose(cone.arrays(), options);
  EXPECT_FALSE(result.usable);
  EXPECT_EQ(result.particles_used, 0);
  EXPECT_FALSE(result.reason.empty());
}

// Grains carried up on the lifted tube: a ring of 24 at the bore (r = 50 mm), 0.2 m above the
// floor and touching each other, is not joined to the heap. Counted, they pass for surface
// points; with support_gap_diameters they are left out and the cone's angle comes back.
TEST(AngleOfRepose, GrainsRidingOnTheLiftedTubeAreLeftOut) {
  SphereSet cone = sand_cone(30.0, true);
  const std::size_t heap_size = cone.positions.size();
  const int riders = 24;
  for (int k = 0; k < riders; ++k) {
    const double phi = 2.0 * std::numbers::pi * k / riders;
    cone.add({0.05 * std::cos(phi), 0.05 * std::sin(phi), 0.2}, kSandRadius);
  }
  const AngleOfReposeResult all = angle_of_repose(cone.arrays());
  EXPECT_GT(std::abs(all.angle_deg - 30.0), 1.0) << "the riders must disturb the plain fit";
  AngleOfReposeOptions options;
  options.support_gap_diameters = 0.5;
  const AngleOfReposeResult supported = angle_of_repose(cone.arrays(), options);
  EXPECT_EQ(supported.particles_unsupported, riders);
  EXPECT_EQ(supported.particles_used, static_cast<int>(heap_size));
  expect_angle(supported, 30.0);
  // Every grain of the cone itself is joined to the floor (a loose packing, gaps < d/2).
  options.support_gap_diameters = 0.5;
  EXPECT_EQ(angle_of_repose(sand_cone(30.0, true).arrays(), options).particles_unsupported, 0);
}

}  // namespace
}  // namespace wetmix::analysis
