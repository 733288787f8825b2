// Mixing index over cubic cells against exact answers.

#include "analysis/mixing_index.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <vector>

#include "analysis/input_error.hpp"

namespace wetmix::analysis {
namespace {

constexpr int kPebble = 0;
constexpr int kSand = 1;
constexpr double kPebbleMass = 2.42e-3;  // 12 mm at 2680 kg/m³
constexpr double kSandMass = 1.75e-4;    // 5 mm at 2680 kg/m³
constexpr double kSpacing = 0.0125;      // lattice spacing: 4 sites per 50 mm cell edge
constexpr int kSites = 16;               // per axis, filling 0.2 m

struct Bed {
  std::vector<Eigen::Vector3d> positions;
  std::vector<int> materials;
  std::vector<double> masses;
  void add(const Eigen::Vector3d& p, int material) {
    positions.push_back(p);
    materials.push_back(material);
    masses.push_back(material == kPebble ? kPebbleMass : kSandMass);
  }
  ParticleArrays arrays() const { return {positions, {}, materials, masses}; }
};

// Sites at (i + ½)·spacing, so no particle sits on a cell border.
Bed lattice_bed(const std::function<int(int, int, int)>& material_of) {
  Bed bed;
  for (int i = 0; i < kSites; ++i)
    for (int j = 0; j < kSites; ++j)
      for (int k = 0; k < kSites; ++k)
        bed.add(Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5) * kSpacing, material_of(i, j, k));
  return bed;
}

MixingIndexOptions bed_options() {
  MixingIndexOptions options;
  options.region_min = Eigen::Vector3d::Zero();
  options.region_max = Eigen::Vector3d::Constant(0.2);
  options.cell_size = 0.05;  // 4 × 4 × 4 cells of 64 sites
  options.pebble_materials = {kPebble};
  return options;
}

TEST(MixingIndex, UniformLatticeMixtureGivesZero) {
  const Bed bed =
      lattice_bed([](int i, int j, int k) { return (i + j + k) % 2 ? kSand : kPebble; });
  const MixingIndexResult result = mixing_index(bed.arrays(), bed_options());
  EXPECT_EQ(result.cells_used, 64);
  EXPECT_EQ(result.cells_per_axis, Eigen::Vector3i(4, 4, 4));
  EXPECT_NEAR(*result.smh, 0.0, 1e-15);
  EXPECT_NEAR(*result.mean_ratio, kPebbleMass / (kPebbleMass + kSandMass), 1e-15);  // 32 + 32
}

TEST(MixingIndex, SegregatedTwoLayerBedMatchesHandValue) {
  // 32 cells of pebbles (X = 1) under 32 cells of sand (X = 0): X̄ = ½,
  // Σ (X − X̄)² = 64 · ¼ = 16, S_mh = sqrt(16 / 63) (paper eq. 13).
  const Bed bed = lattice_bed([](int, int, int k) { return k < kSites / 2 ? kPebble : kSand; });
  const MixingIndexResult result = mixing_index(bed.arrays(), bed_options());
  EXPECT_EQ(result.cells_used, 64);
  EXPECT_DOUBLE_EQ(*result.mean_ratio, 0.5);
  EXPECT_DOUBLE_EQ(*result.smh, std::sqrt(16.0 / 63.0));
}

TEST(MixingIndex, CellsBelowMinimumCountAreIgnored) {
  Bed bed = lattice_bed([](int, int, int k) { return k < kSites / 2 ? kPebble : kSand; });
  for (int n = 0; n < 3; ++n) bed.add({0.01 + 0.01 * n, 0.01, 0.22}, kSand);  // one sparse cell
  MixingIndexOptions options = bed_options();
  options.region_max.z() = 0.25;  // 5 layers of cells, the top one nearly empty
  options.min_particles_per_cell = 10;
  const MixingIndexResult sparse_ignored = mixing_index(bed.arrays(), options);
  EXPECT_EQ(sparse_ignored.cells_used, 64);
  EXPECT_EQ(sparse_ignored.cells_ignored, 1);
  EXPECT_DOUBLE_EQ(*sparse_ignored.smh, std::sqrt(16.0 / 63.0));
  EXPECT_EQ(sparse_ignored.particles_in_region, kSites * kSites * kSites + 3);
  // Counting it: 32 cells X = 1, 33 cells X = 0; X̄ = 32/65,
  // Σ = 32·(33/65)² + 33·(32/65)² = 68640/4225; S_mh = sqrt(68640/4225 / 64).
  options.min_particles_per_cell = 1;
  const MixingIndexResult counted = mixing_index(bed.arrays(), options);
  EXPECT_EQ(counted.cells_used, 65);
  EXPECT_NEAR(*counted.smh, std::sqrt(68640.0 / 4225.0 / 64.0), 1e-15);
}

TEST(MixingIndex, ParticlesOutsideRegionDoNotCount) {
  Bed bed = lattice_bed([](int i, int j, int k) { return (i + j + k) % 2 ? kSand : kPebble; });
  for (int n = 0; n < 50; ++n) bed.add({0.3, 0.1, 0.1}, kPebble);  // beyond region_max.x
  const MixingIndexResult result = mixing_index(bed.arrays(), bed_options());
  EXPECT_EQ(result.particles_in_region, kSites * kSites * kSites);
  EXPECT_NEAR(*result.smh, 0.0, 1e-15);
}

TEST(MixingIndex, BadOptionsThrowWithKey) {
  const Bed bed = lattice_bed([](int, int, int) { return kPebble; });
  auto key_of = [&](const MixingIndexOptions& options) {
    try {
      mixing_index(bed.arrays(), options);
    } catch (const InputError& error) {
      return error.key();
    }
    return std::string("no error");
  };
  MixingIndexOptions bad = bed_options();
  bad.cell_size = 0.0;
  EXPECT_EQ(key_of(bad), "mixing_index.cell_size");
  bad = bed_options();
  bad.region_max.y() = -1.0;
  EXPECT_EQ(key_of(bad), "mixing_index.region");
  bad = bed_options();
  bad.pebble_materials.clear();
  EXPECT_EQ(key_of(bad), "mixing_index.pebble_materials");
}

TEST(MixingIndex, JsonCarriesValueAndCounts) {
  const Bed bed = lattice_bed([](int, int, int k) { return k < kSites / 2 ? kPebble : kSand; });
  const nlohmann::json json = mixing_index(bed.arrays(), bed_options());
  EXPECT_DOUBLE_EQ(json.at("smh").get<double>(), std::sqrt(16.0 / 63.0));
  EXPECT_EQ(json.at("cells_used").get<int>(), 64);
}

}  // namespace
}  // namespace wetmix::analysis
