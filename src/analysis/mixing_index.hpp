#pragma once
// Mixing index inside the mixer at one instant: S_mh (paper eq. 13–14) of the pebble mass ratio
// over cubic cells of a region, counting only cells that hold enough particles (paper Figure 16
// plots this against time; the caller evaluates it once per output frame and keeps the series).

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <vector>

#include "analysis/particle_arrays.hpp"

namespace wetmix::analysis {

struct MixingIndexOptions {
  Eigen::Vector3d region_min = Eigen::Vector3d::Zero();  // box the cells tile [m]; required
  Eigen::Vector3d region_max = Eigen::Vector3d::Zero();
  double cell_size = 0.0;              // cube edge [m]; required
  int min_particles_per_cell = 10;     // sparser cells are ignored (their X_i is noise)
  std::vector<int> pebble_materials;   // numerator of X_i; required
  std::vector<int> counted_materials;  // denominator; empty = all
};

struct MixingIndexResult {
  std::optional<double> smh;         // empty when fewer than two cells are used
  std::optional<double> mean_ratio;  // X̄ over the used cells
  int cells_used = 0;
  int cells_ignored = 0;        // occupied cells below min_particles_per_cell
  int particles_in_region = 0;  // counted particles with centre in the region
  int particles_in_used_cells = 0;
  Eigen::Vector3i cells_per_axis = Eigen::Vector3i::Zero();
};

// Throws InputError if an option is out of range (analyses call it first).
void validate(const MixingIndexOptions& options);

// Throws InputError (key "mixing_index.<option>"). Needs positions, materials and masses.
MixingIndexResult mixing_index(const ParticleArrays& particles, const MixingIndexOptions& options);

void to_json(nlohmann::json& out, const MixingIndexOptions& options);
void to_json(nlohmann::json& out, const MixingIndexResult& result);

}  // namespace wetmix::analysis
