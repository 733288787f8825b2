#pragma once
// The paper's discharge sampler: a rectangular grid of cells on the floor (§3.2.2, Figure 6:
// 20 cells, 4 × 5 over 612 mm × 610 mm), the pebble mass ratio X_i of each cell and the mixing
// homogeneity S_mh, the sample standard deviation of X_i (paper eq. 13–14).

#include <Eigen/Core>
#include <limits>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <vector>

#include "analysis/particle_arrays.hpp"

namespace wetmix::analysis {

// How cells without any counted mass enter S_mh (their X_i = 0/0 is undefined).
enum class EmptyCells {
  skip,     // leave them out: n counts the cells that hold material (default)
  as_zero,  // count them with X_i = 0, so n = nx·ny always
};

struct SamplerOptions {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();      // corner of the grid (x, y) [m]
  Eigen::Vector2d size = Eigen::Vector2d(0.612, 0.610);  // extent in x and y [m]
  int nx = 4;
  int ny = 5;
  double max_height = std::numeric_limits<double>::infinity();  // only centres with z < this
  std::vector<int> pebble_materials;   // materials whose mass is the numerator of X_i; required
  std::vector<int> counted_materials;  // materials in the denominator; empty = all
  EmptyCells empty_cells = EmptyCells::skip;
  // A cell holding fewer counted particles is no sample: it enters S_mh as an empty cell (a
  // few bouncing grains would otherwise weigh like a full cell). 1 = every cell with mass.
  int min_particles = 1;
};

struct SamplerCell {
  int ix = 0, iy = 0;  // cell index; cells are stored row-major, ix fastest
  Eigen::Vector2d min = Eigen::Vector2d::Zero(), max = Eigen::Vector2d::Zero();
  int particles = 0;
  std::vector<std::size_t> members;         // indices of those particles (not written to JSON)
  double pebble_mass = 0.0;                 // [kg]
  double total_mass = 0.0;                  // [kg], counted materials
  std::optional<double> pebble_mass_ratio;  // X_i; empty when the cell holds no mass
  bool used = false;                        // entered S_mh
};

struct SamplerResult {
  std::vector<SamplerCell> cells;
  int cells_used = 0;
  std::optional<double> mean_ratio;  // X̄, paper eq. 14
  std::optional<double> smh;         // paper eq. 13; empty when fewer than two cells are used
  int particles_inside = 0;          // counted particles whose centre is in some cell
  double mass_inside = 0.0;          // their mass [kg]
  double pebble_mass_inside = 0.0;   // [kg]
  int particles_outside = 0;         // counted particles outside the grid or above max_height
};

// The grid border coordinate: axis 0 = x (index 0…nx), axis 1 = y (0…ny).
double sampler_edge(const SamplerOptions& options, int axis, int index);

// Throws InputError if an option is out of range (analyses call it first).
void validate(const SamplerOptions& options);

// Throws InputError (key "sampler_smh.<option>"). Needs positions, materials and masses.
SamplerResult sampler_smh(const ParticleArrays& particles, const SamplerOptions& options);

void to_json(nlohmann::json& out, const SamplerOptions& options);
void to_json(nlohmann::json& out, const SamplerResult& result);

}  // namespace wetmix::analysis
