#include "analysis/options_json.hpp"

#include <cmath>

#include "analysis/option_reader.hpp"

namespace wetmix::analysis {
namespace {

using detail::OptionReader;

// The paper's coarse aggregate; sampler and mixing index measure its mass share.
const std::vector<std::string> kDefaultPebble{"pebble"};

Eigen::Vector2d vector2(const std::vector<double>& v) {
  return {v[0], v[1]};
}
Eigen::Vector3d vector3(const std::vector<double>& v) {
  return {v[0], v[1], v[2]};
}

void read_heap_axis(OptionReader& in, AngleOfReposeOptions& o) {
  if (!in.has("axis")) return;
  const nlohmann::json& axis = in.raw("axis");
  if (axis.is_array()) {
    o.axis = HeapAxis::fixed;
    o.axis_xy = vector2(in.numbers("axis", 2, {}));
  } else if (axis == "centroid" || axis == "apex") {
    o.axis = axis == "apex" ? HeapAxis::apex : HeapAxis::centroid;
  } else {
    in.fail("axis", "expected \"centroid\", \"apex\" or [x, y]");
  }
}

}  // namespace

AngleOfReposeOptions angle_of_repose_options(const nlohmann::json& options,
                                             std::span<const std::string> material_names) {
  OptionReader in(options, "angle_of_repose", material_names);
  AngleOfReposeOptions o;
  o.sectors = in.integer("sectors", o.sectors);
  o.bin_width = in.number("bin_width", o.bin_width);
  o.shape = in.choice("shape", "strip", {"strip", "wedge"}) == "strip" ? SectorShape::strip
                                                                       : SectorShape::wedge;
  o.strip_width = in.number("strip_width", o.strip_width);
  const auto flank = in.numbers("flank_fraction", 2, {o.flank_min_fraction, o.flank_max_fraction});
  o.flank_min_fraction = flank[0];
  o.flank_max_fraction = flank[1];
  o.floor_z = in.number("floor_z", o.floor_z);
  o.materials = in.has("material") ? in.materials("material", {}) : in.materials("materials", {});
  o.min_particles_per_bin = in.integer("min_particles_per_bin", o.min_particles_per_bin);
  o.hole_depth_diameters = in.number("hole_depth_diameters", o.hole_depth_diameters);
  o.base_radius_quantile = in.number("base_radius_quantile", o.base_radius_quantile);
  o.support_gap_diameters = in.number("support_gap_diameters", o.support_gap_diameters);
  read_heap_axis(in, o);
  o.min_points_per_sector = in.integer("min_points_per_sector", o.min_points_per_sector);
  o.min_fitted_sector_fraction =
      in.number("min_fitted_sector_fraction", o.min_fitted_sector_fraction);
  o.min_flank_drop_diameters = in.number("min_flank_drop_diameters", o.min_flank_drop_diameters);
  o.min_flank_drop_height_fraction =
      in.number("min_flank_drop_height_fraction", o.min_flank_drop_height_fraction);
  o.min_r_squared = in.number("min_r_squared", o.min_r_squared);
  in.reject_unknown();
  validate(o);
  return o;
}

SamplerOptions sampler_options(const nlohmann::json& options,
                               std::span<const std::string> material_names) {
  OptionReader in(options, "sampler_smh", material_names);
  SamplerOptions o;
  o.origin = vector2(in.numbers("origin", 2, {o.origin.x(), o.origin.y()}));
  o.size = vector2(in.numbers("size", 2, {o.size.x(), o.size.y()}));
  const auto cells = in.numbers("cells", 2, {double(o.nx), double(o.ny)});
  for (double count : cells) {
    if (!(count >= 1.0 && count <= 10000.0) || count != std::floor(count)) {
      in.fail("cells", "expected two whole numbers between 1 and 10000 ([nx, ny])");
    }
  }
  o.nx = static_cast<int>(cells[0]);
  o.ny = static_cast<int>(cells[1]);
  o.max_height = in.number("max_height", o.max_height);
  o.pebble_materials = in.materials("pebble_material", kDefaultPebble);
  o.counted_materials = in.materials("materials", {});
  o.empty_cells = in.choice("empty_cells", "skip", {"skip", "as_zero"}) == "skip"
                      ? EmptyCells::skip
                      : EmptyCells::as_zero;
  o.min_particles = in.integer("min_particles", o.min_particles);
  in.reject_unknown();
  validate(o);
  return o;
}

MixingIndexOptions mixing_index_options(const nlohmann::json& options,
                                        std::span<const std::string> material_names) {
  OptionReader in(options, "mixing_index", material_names);
  MixingIndexOptions o;
  if (!in.has("region_min") || !in.has("region_max") || !in.has("cell_size")) {
    in.fail("region_min", "region_min, region_max and cell_size are required");
  }
  o.region_min = vector3(in.numbers("region_min", 3, {}));
  o.region_max = vector3(in.numbers("region_max", 3, {}));
  o.cell_size = in.number("cell_size", o.cell_size);
  o.min_particles_per_cell = in.integer("min_particles_per_cell", o.min_particles_per_cell);
  o.pebble_materials = in.materials("pebble_material", kDefaultPebble);
  o.counted_materials = in.materials("materials", {});
  in.reject_unknown();
  validate(o);
  return o;
}

KineticEnergyOptions kinetic_energy_options(const nlohmann::json& options) {
  OptionReader in(options, "kinetic_energy", {});
  KineticEnergyOptions o;
  if (in.has("settle_threshold")) {
    o.settle_threshold = in.number("settle_threshold", 0.0);
    if (!(*o.settle_threshold > 0.0)) in.fail("settle_threshold", "must be a positive energy in J");
  }
  in.reject_unknown();
  return o;
}

}  // namespace wetmix::analysis
