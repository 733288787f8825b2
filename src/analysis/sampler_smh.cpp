#include "analysis/sampler_smh.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "analysis/grid_axis.hpp"
#include "analysis/input_error.hpp"
#include "analysis/statistics.hpp"

namespace wetmix::analysis {
namespace {

void require(bool condition, const char* option, const std::string& message) {
  if (!condition) throw InputError(std::string("sampler_smh.") + option, message);
}

void check_ranges(const SamplerOptions& o) {
  require(o.origin.allFinite(), "origin", "must be finite");
  require(o.size.allFinite() && o.size.x() > 0.0 && o.size.y() > 0.0, "size",
          "both extents must be positive");
  require(o.nx >= 1 && o.nx <= 10000, "nx", "must be between 1 and 10000");
  require(o.ny >= 1 && o.ny <= 10000, "ny", "must be between 1 and 10000");
  require(!std::isnan(o.max_height), "max_height", "must be a number");
  require(o.min_particles >= 1, "min_particles", "must be at least 1");
  require(!o.pebble_materials.empty(), "pebble_materials", "must name at least one material");
  for (int pebble : o.pebble_materials) {
    require(material_selected(o.counted_materials, pebble), "counted_materials",
            "must include every pebble material (X_i is a share of the counted mass)");
  }
}

GridAxis grid_axis(const SamplerOptions& o, int axis) {
  return axis == 0 ? GridAxis{o.origin.x(), o.size.x(), o.nx}
                   : GridAxis{o.origin.y(), o.size.y(), o.ny};
}

std::vector<SamplerCell> empty_grid(const SamplerOptions& o) {
  const GridAxis x_axis = grid_axis(o, 0), y_axis = grid_axis(o, 1);
  std::vector<SamplerCell> cells;
  for (int iy = 0; iy < o.ny; ++iy) {
    for (int ix = 0; ix < o.nx; ++ix) {
      SamplerCell cell;
      cell.ix = ix;
      cell.iy = iy;
      cell.min = {x_axis.edge(ix), y_axis.edge(iy)};
      cell.max = {x_axis.edge(ix + 1), y_axis.edge(iy + 1)};
      cells.push_back(cell);
    }
  }
  return cells;
}

void deposit(const ParticleArrays& particles, const SamplerOptions& o, SamplerResult& result) {
  const GridAxis x_axis = grid_axis(o, 0), y_axis = grid_axis(o, 1);
  for (std::size_t i = 0; i < particles.positions.size(); ++i) {
    const int material = particles.materials[i];
    if (!material_selected(o.counted_materials, material)) continue;
    const Eigen::Vector3d& p = particles.positions[i];
    const auto ix = x_axis.cell_of(p.x());
    const auto iy = y_axis.cell_of(p.y());
    if (!ix || !iy || !(p.z() < o.max_height)) {
      ++result.particles_outside;
      continue;
    }
    SamplerCell& cell = result.cells[static_cast<std::size_t>(*iy * o.nx + *ix)];
    const double mass = particles.masses[i];
    const bool pebble = material_selected(o.pebble_materials, material);
    ++cell.particles;
    cell.members.push_back(i);
    cell.total_mass += mass;
    if (pebble) cell.pebble_mass += mass;
    ++result.particles_inside;
    result.mass_inside += mass;
    if (pebble) result.pebble_mass_inside += mass;
  }
}

}  // namespace

void validate(const SamplerOptions& options) {
  check_ranges(options);
}

double sampler_edge(const SamplerOptions& options, int axis, int index) {
  return grid_axis(options, axis).edge(index);
}

SamplerResult sampler_smh(const ParticleArrays& particles, const SamplerOptions& options) {
  validate(options);
  check_arrays(particles, {.materials = true, .masses = true}, "sampler_smh");
  SamplerResult result;
  result.cells = empty_grid(options);
  deposit(particles, options, result);
  std::vector<double> ratios;
  for (auto& cell : result.cells) {
    if (cell.total_mass > 0.0) {
      cell.pebble_mass_ratio = cell.pebble_mass / cell.total_mass;  // X_i of paper eq. 13
    }
    const bool sample = cell.pebble_mass_ratio && cell.particles >= options.min_particles;
    cell.used = sample || options.empty_cells == EmptyCells::as_zero;
    if (cell.used) ratios.push_back(sample ? *cell.pebble_mass_ratio : 0.0);
  }
  result.cells_used = static_cast<int>(ratios.size());
  if (!ratios.empty()) result.mean_ratio = mean(ratios);  // paper eq. 14
  result.smh = sample_standard_deviation(ratios);         // paper eq. 13
  return result;
}

namespace {

nlohmann::json optional_json(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

}  // namespace

void to_json(nlohmann::json& out, const SamplerOptions& o) {
  out = {{"origin", {o.origin.x(), o.origin.y()}},
         {"size", {o.size.x(), o.size.y()}},
         {"nx", o.nx},
         {"ny", o.ny},
         {"max_height",
          std::isfinite(o.max_height) ? nlohmann::json(o.max_height) : nlohmann::json(nullptr)},
         {"pebble_materials", o.pebble_materials},
         {"counted_materials", o.counted_materials},
         {"empty_cells", o.empty_cells == EmptyCells::skip ? "skip" : "as_zero"},
         {"min_particles", o.min_particles}};
}

void to_json(nlohmann::json& out, const SamplerResult& r) {
  nlohmann::json cells = nlohmann::json::array();
  for (const auto& c : r.cells) {
    cells.push_back({{"ix", c.ix},
                     {"iy", c.iy},
                     {"min", {c.min.x(), c.min.y()}},
                     {"max", {c.max.x(), c.max.y()}},
                     {"particles", c.particles},
                     {"pebble_mass", c.pebble_mass},
                     {"total_mass", c.total_mass},
                     {"pebble_mass_ratio", optional_json(c.pebble_mass_ratio)},
                     {"used", c.used}});
  }
  out = {{"smh", optional_json(r.smh)},
         {"mean_ratio", optional_json(r.mean_ratio)},
         {"cells_used", r.cells_used},
         {"particles_inside", r.particles_inside},
         {"mass_inside", r.mass_inside},
         {"pebble_mass_inside", r.pebble_mass_inside},
         {"particles_outside", r.particles_outside},
         {"cells", cells}};
}

}  // namespace wetmix::analysis
