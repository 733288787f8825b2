#include "analysis/mixing_index.hpp"

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>

#include "analysis/grid_axis.hpp"
#include "analysis/input_error.hpp"
#include "analysis/statistics.hpp"

namespace wetmix::analysis {
namespace {

void require(bool condition, const char* option, const std::string& message) {
  if (!condition) throw InputError(std::string("mixing_index.") + option, message);
}

void check_ranges(const MixingIndexOptions& o) {
  require(o.region_min.allFinite() && o.region_max.allFinite() &&
              (o.region_max.array() > o.region_min.array()).all(),
          "region", "max must exceed min on every axis");
  require(o.cell_size > 0.0 && std::isfinite(o.cell_size), "cell_size", "must be positive");
  const Eigen::Vector3d cells = (o.region_max - o.region_min) / o.cell_size;
  require(cells.maxCoeff() < 1e6, "cell_size", "gives more than 10^6 cells along an axis");
  require(o.min_particles_per_cell >= 1, "min_particles_per_cell", "must be ≥ 1");
  require(!o.pebble_materials.empty(), "pebble_materials", "must name at least one material");
  for (int pebble : o.pebble_materials) {
    require(material_selected(o.counted_materials, pebble), "counted_materials",
            "must include every pebble material (X_i is a share of the counted mass)");
  }
}

// Cubes of edge cell_size from region_min; the last layer is cut by the region's max face.
GridAxis cube_axis(const MixingIndexOptions& o, int axis) {
  const double extent = o.region_max[axis] - o.region_min[axis];
  const int cells = std::max(1, static_cast<int>(std::ceil(extent / o.cell_size - 1e-9)));
  return {o.region_min[axis], cells * o.cell_size, cells};
}

struct CellTally {
  int particles = 0;
  double pebble_mass = 0.0;
  double total_mass = 0.0;
};

}  // namespace

void validate(const MixingIndexOptions& options) {
  check_ranges(options);
}

namespace {

using Tallies = std::map<std::tuple<int, int, int>, CellTally>;

// Counted particles per cube of the region; returns how many were in the region.
int tally_cells(const ParticleArrays& particles, const MixingIndexOptions& options,
                const GridAxis (&axes)[3], Tallies& tallies) {
  int in_region = 0;
  for (std::size_t i = 0; i < particles.positions.size(); ++i) {
    const int material = particles.materials[i];
    if (!material_selected(options.counted_materials, material)) continue;
    const Eigen::Vector3d& p = particles.positions[i];
    if ((p.array() >= options.region_max.array()).any()) continue;
    const auto ix = axes[0].cell_of(p.x()), iy = axes[1].cell_of(p.y()),
               iz = axes[2].cell_of(p.z());
    if (!ix || !iy || !iz) continue;
    CellTally& tally = tallies[{*ix, *iy, *iz}];
    ++tally.particles;
    tally.total_mass += particles.masses[i];
    if (material_selected(options.pebble_materials, material)) {
      tally.pebble_mass += particles.masses[i];
    }
    ++in_region;
  }
  return in_region;
}

}  // namespace

MixingIndexResult mixing_index(const ParticleArrays& particles, const MixingIndexOptions& options) {
  validate(options);
  check_arrays(particles, {.materials = true, .masses = true}, "mixing_index");
  const GridAxis axes[3] = {cube_axis(options, 0), cube_axis(options, 1), cube_axis(options, 2)};
  MixingIndexResult result;
  result.cells_per_axis = {axes[0].cells, axes[1].cells, axes[2].cells};
  Tallies tallies;
  result.particles_in_region = tally_cells(particles, options, axes, tallies);
  std::vector<double> ratios;
  for (const auto& [key, tally] : tallies) {
    if (tally.particles < options.min_particles_per_cell || !(tally.total_mass > 0.0)) {
      ++result.cells_ignored;
      continue;
    }
    ratios.push_back(tally.pebble_mass / tally.total_mass);  // X_i, paper eq. 13
    result.particles_in_used_cells += tally.particles;
  }
  result.cells_used = static_cast<int>(ratios.size());
  if (!ratios.empty()) result.mean_ratio = mean(ratios);  // paper eq. 14
  result.smh = sample_standard_deviation(ratios);         // paper eq. 13
  return result;
}

void to_json(nlohmann::json& out, const MixingIndexOptions& o) {
  out = {{"region_min", {o.region_min.x(), o.region_min.y(), o.region_min.z()}},
         {"region_max", {o.region_max.x(), o.region_max.y(), o.region_max.z()}},
         {"cell_size", o.cell_size},
         {"min_particles_per_cell", o.min_particles_per_cell},
         {"pebble_materials", o.pebble_materials},
         {"counted_materials", o.counted_materials}};
}

void to_json(nlohmann::json& out, const MixingIndexResult& r) {
  out = {{"smh", r.smh ? nlohmann::json(*r.smh) : nlohmann::json(nullptr)},
         {"mean_ratio", r.mean_ratio ? nlohmann::json(*r.mean_ratio) : nlohmann::json(nullptr)},
         {"cells_used", r.cells_used},
         {"cells_ignored", r.cells_ignored},
         {"particles_in_region", r.particles_in_region},
         {"particles_in_used_cells", r.particles_in_used_cells},
         {"cells_per_axis", {r.cells_per_axis.x(), r.cells_per_axis.y(), r.cells_per_axis.z()}}};
}

}  // namespace wetmix::analysis
