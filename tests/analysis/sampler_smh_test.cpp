// Sampler S_mh (paper eq. 13–14) against hand computations and invariants.

#include "analysis/sampler_smh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <vector>

#include "analysis/input_error.hpp"

namespace wetmix::analysis {
namespace {

constexpr int kPebble = 0;
constexpr int kSand = 1;
// Sphere masses at 2680 kg/m³ (paper Table 5): pebble d = 12 mm, sand d = 5 mm.
const double kPebbleMass = 2680.0 * std::numbers::pi / 6.0 * std::pow(12e-3, 3);
const double kSandMass = 2680.0 * std::numbers::pi / 6.0 * std::pow(5e-3, 3);

struct Deposit {
  std::vector<Eigen::Vector3d> positions;
  std::vector<int> materials;
  std::vector<double> masses;
  void add(const Eigen::Vector3d& p, int material, double mass) {
    positions.push_back(p);
    materials.push_back(material);
    masses.push_back(mass);
  }
  ParticleArrays arrays() const { return {positions, {}, materials, masses}; }
};

SamplerOptions paper_grid() {
  SamplerOptions options;  // defaults: 4 × 5 cells over 612 mm × 610 mm
  options.pebble_materials = {kPebble};
  return options;
}

Eigen::Vector3d cell_centre(const SamplerOptions& o, int ix, int iy) {
  return {o.origin.x() + (ix + 0.5) * o.size.x() / o.nx,
          o.origin.y() + (iy + 0.5) * o.size.y() / o.ny, 0.01};
}

TEST(SamplerSmh, UniformSamplerGivesZero) {
  const SamplerOptions options = paper_grid();
  Deposit deposit;
  for (int iy = 0; iy < options.ny; ++iy)
    for (int ix = 0; ix < options.nx; ++ix) {
      for (int k = 0; k < 3; ++k) deposit.add(cell_centre(options, ix, iy), kPebble, kPebbleMass);
      for (int k = 0; k < 10; ++k) deposit.add(cell_centre(options, ix, iy), kSand, kSandMass);
    }
  const SamplerResult result = sampler_smh(deposit.arrays(), options);
  EXPECT_EQ(result.cells.size(), 20u);
  EXPECT_EQ(result.cells_used, 20);
  EXPECT_NEAR(*result.smh, 0.0, 1e-15);
  EXPECT_NEAR(*result.mean_ratio, 3 * kPebbleMass / (3 * kPebbleMass + 10 * kSandMass), 1e-15);
}

// Four 1 m cells with X = 1, ½, ¼ and one empty cell.
Deposit hand_deposit() {
  Deposit deposit;
  deposit.add({0.5, 0.5, 0}, kPebble, 2.0);  // cell (0,0): X = 2/2 = 1
  deposit.add({1.5, 0.5, 0}, kPebble, 1.0);  // cell (1,0): X = 1/(1+1) = ½
  deposit.add({1.5, 0.5, 0}, kSand, 1.0);
  deposit.add({0.5, 1.5, 0}, kPebble, 1.0);  // cell (0,1): X = 1/(1+3) = ¼
  deposit.add({0.5, 1.5, 0}, kSand, 3.0);    // cell (1,1) stays empty
  return deposit;
}

SamplerOptions two_by_two() {
  SamplerOptions options;
  options.size = {2.0, 2.0};
  options.nx = options.ny = 2;
  options.pebble_materials = {kPebble};
  return options;
}

TEST(SamplerSmh, MatchesHandComputationSkippingEmptyCells) {
  // n = 3, X̄ = (1 + ½ + ¼)/3 = 7/12; deviations 5/12, −1/12, −4/12;
  // Σ = (25 + 1 + 16)/144 = 7/24; S_mh = sqrt(7/24 / 2) = sqrt(7/48).
  const SamplerResult result = sampler_smh(hand_deposit().arrays(), two_by_two());
  EXPECT_EQ(result.cells_used, 3);
  EXPECT_DOUBLE_EQ(*result.mean_ratio, 7.0 / 12.0);
  EXPECT_DOUBLE_EQ(*result.smh, std::sqrt(7.0 / 48.0));
  EXPECT_FALSE(result.cells[3].pebble_mass_ratio.has_value());
  EXPECT_FALSE(result.cells[3].used);
  EXPECT_DOUBLE_EQ(*result.cells[2].pebble_mass_ratio, 0.25);  // row-major: (0,1) is index 2
  EXPECT_EQ(result.cells[1].members, (std::vector<std::size_t>{1, 2}));
}

TEST(SamplerSmh, MatchesHandComputationWithEmptyCellsAsZero) {
  // n = 4, X = 1, ½, ¼, 0: X̄ = 7/16; deviations 9/16, 1/16, −3/16, −7/16;
  // Σ = (81 + 1 + 9 + 49)/256 = 35/64; S_mh = sqrt(35/64 / 3) = sqrt(35/192).
  SamplerOptions options = two_by_two();
  options.empty_cells = EmptyCells::as_zero;
  const SamplerResult result = sampler_smh(hand_deposit().arrays(), options);
  EXPECT_EQ(result.cells_used, 4);
  EXPECT_DOUBLE_EQ(*result.mean_ratio, 7.0 / 16.0);
  EXPECT_DOUBLE_EQ(*result.smh, std::sqrt(35.0 / 192.0));
}

TEST(SamplerSmh, CellsBelowMinParticlesAreNoSamples) {
  // Cell (0,0) holds one grain: with min_particles = 2 it is left out. n = 2, X = ½, ¼:
  // X̄ = 3/8, deviations ±1/8, Σ = 1/32, S_mh = sqrt(1/32 / 1).
  SamplerOptions options = two_by_two();
  options.min_particles = 2;
  SamplerResult result = sampler_smh(hand_deposit().arrays(), options);
  EXPECT_EQ(result.cells_used, 2);
  EXPECT_FALSE(result.cells[0].used);
  EXPECT_DOUBLE_EQ(*result.cells[0].pebble_mass_ratio, 1.0);  // still reported
  EXPECT_DOUBLE_EQ(*result.smh, std::sqrt(1.0 / 32.0));
  // As an empty cell under as_zero: X = 0, ½, ¼, 0; X̄ = 3/16, deviations −3/16, 5/16, 1/16,
  // −3/16; Σ = 44/256; S_mh = sqrt(44/256 / 3).
  options.empty_cells = EmptyCells::as_zero;
  result = sampler_smh(hand_deposit().arrays(), options);
  EXPECT_EQ(result.cells_used, 4);
  EXPECT_DOUBLE_EQ(*result.smh, std::sqrt(44.0 / 768.0));
  options.min_particles = 0;
  EXPECT_THROW(sampler_smh(hand_deposit().arrays(), options), InputError);
}

int cells_holding(const SamplerResult& result) {
  int count = 0;
  for (const auto& cell : result.cells) count += cell.particles;
  return count;
}

TEST(SamplerSmh, ParticleOnBorderGoesToExactlyOneCell) {
  SamplerOptions options = paper_grid();
  options.size = {4.0, 5.0};  // integer borders, exact in binary
  const std::vector<Eigen::Vector2d> on_borders{{1.0, 2.0}, {0.0, 0.0}, {3.0, 4.5}, {2.5, 1.0}};
  const std::vector<std::pair<int, int>> expected{{1, 2}, {0, 0}, {3, 4}, {2, 1}};
  for (std::size_t k = 0; k < on_borders.size(); ++k) {
    Deposit deposit;
    deposit.add({on_borders[k].x(), on_borders[k].y(), 0.0}, kPebble, 1.0);
    const SamplerResult result = sampler_smh(deposit.arrays(), options);
    EXPECT_EQ(cells_holding(result), 1);
    const auto [ix, iy] = expected[k];
    EXPECT_EQ(result.cells[iy * options.nx + ix].particles, 1) << "point " << k;
  }
  Deposit far_border;  // the far outer border is outside the sampler
  far_border.add({4.0, 1.0, 0.0}, kPebble, 1.0);
  EXPECT_EQ(cells_holding(sampler_smh(far_border.arrays(), options)), 0);
}

TEST(SamplerSmh, ParticleOnPaperGridBorderGoesToExactlyOneCell) {
  const SamplerOptions options = paper_grid();  // 0.612/4 and 0.610/5 are not exact in binary
  for (int ix = 0; ix < options.nx; ++ix)
    for (int iy = 0; iy < options.ny; ++iy) {
      Deposit deposit;
      deposit.add({sampler_edge(options, 0, ix), sampler_edge(options, 1, iy), 0.0}, kPebble, 1.0);
      const SamplerResult result = sampler_smh(deposit.arrays(), options);
      EXPECT_EQ(cells_holding(result), 1);
      EXPECT_EQ(result.cells[iy * options.nx + ix].particles, 1);
    }
}

TEST(SamplerSmh, MassIsConserved) {
  SamplerOptions options = paper_grid();
  options.origin = {-0.306, -0.305};
  options.max_height = 0.05;
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> xy(-0.5, 0.5), z(0.0, 0.08), pick(0.0, 1.0);
  Deposit deposit;
  double expected_mass = 0.0;
  int expected_count = 0;
  for (int k = 0; k < 5000; ++k) {
    const Eigen::Vector3d p(xy(random), xy(random), z(random));
    const bool pebble = pick(random) < 0.3;
    const double mass = pebble ? kPebbleMass : kSandMass;
    deposit.add(p, pebble ? kPebble : kSand, mass);
    if (p.x() >= -0.306 && p.x() < 0.306 && p.y() >= -0.305 && p.y() < 0.305 && p.z() < 0.05) {
      expected_mass += mass;
      ++expected_count;
    }
  }
  const SamplerResult result = sampler_smh(deposit.arrays(), options);
  double cell_mass = 0.0;
  for (const auto& cell : result.cells) cell_mass += cell.total_mass;
  EXPECT_NEAR(cell_mass, result.mass_inside, 1e-12 * result.mass_inside);  // summation order
  EXPECT_NEAR(result.mass_inside, expected_mass, 1e-12 * expected_mass);
  EXPECT_EQ(result.particles_inside, expected_count);
  EXPECT_EQ(result.particles_inside + result.particles_outside, 5000);
}

TEST(SamplerSmh, CountedMaterialsLimitTheDenominator) {
  Deposit deposit = hand_deposit();
  deposit.add({1.5, 0.5, 0}, 2, 100.0);  // a third material the sampler is told to ignore
  SamplerOptions options = two_by_two();
  options.counted_materials = {kPebble, kSand};
  const SamplerResult result = sampler_smh(deposit.arrays(), options);
  EXPECT_DOUBLE_EQ(*result.smh, std::sqrt(7.0 / 48.0));
  EXPECT_EQ(result.particles_outside, 0);  // ignored, not counted as outside
}

TEST(SamplerSmh, OneUsedCellLeavesSmhUndefined) {
  Deposit deposit;
  deposit.add({0.1, 0.1, 0}, kPebble, 1.0);
  const SamplerResult result = sampler_smh(deposit.arrays(), paper_grid());
  EXPECT_EQ(result.cells_used, 1);
  EXPECT_FALSE(result.smh.has_value());
  const nlohmann::json json = result;
  EXPECT_TRUE(json.at("smh").is_null());
  EXPECT_EQ(json.at("cells").size(), 20u);
}

TEST(SamplerSmh, BadOptionsThrowWithKey) {
  const Deposit deposit = hand_deposit();
  auto key_of = [&](const SamplerOptions& options) {
    try {
      sampler_smh(deposit.arrays(), options);
    } catch (const InputError& error) {
      return error.key();
    }
    return std::string("no error");
  };
  EXPECT_EQ(key_of(SamplerOptions{}), "sampler_smh.pebble_materials");
  SamplerOptions bad = two_by_two();
  bad.nx = 0;
  EXPECT_EQ(key_of(bad), "sampler_smh.nx");
  bad = two_by_two();
  bad.size = {0.0, 1.0};
  EXPECT_EQ(key_of(bad), "sampler_smh.size");
  bad = two_by_two();
  bad.counted_materials = {kSand};
  EXPECT_EQ(key_of(bad), "sampler_smh.counted_materials");
}

}  // namespace
}  // namespace wetmix::analysis
