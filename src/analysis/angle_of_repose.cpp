#include "analysis/angle_of_repose.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "analysis/heap_surface.hpp"
#include "analysis/input_error.hpp"
#include "analysis/statistics.hpp"

namespace wetmix::analysis {
namespace {

constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

void require(bool condition, const char* option, const std::string& message) {
  if (!condition) throw InputError(std::string("angle_of_repose.") + option, message);
}

void check_ranges(const AngleOfReposeOptions& o) {
  require(o.sectors >= 1 && o.sectors <= 360, "sectors", "must be between 1 and 360");
  require(o.bin_width >= 0.0 && std::isfinite(o.bin_width), "bin_width",
          "must be ≥ 0 (0 = mean particle diameter)");
  require(o.strip_width >= 0.0 && std::isfinite(o.strip_width), "strip_width",
          "must be ≥ 0 (0 = the bin width)");
  require(o.flank_min_fraction >= 0.0 && o.flank_min_fraction < o.flank_max_fraction &&
              o.flank_max_fraction <= 1.0,
          "flank_fraction", "needs 0 ≤ min < max ≤ 1");
  require(std::isfinite(o.floor_z), "floor_z", "must be finite");
  require(o.hole_depth_diameters >= 0.0, "hole_depth_diameters", "must be ≥ 0 (0 = keep all)");
  require(o.min_particles_per_bin >= 1, "min_particles_per_bin", "must be ≥ 1");
  require(o.base_radius_quantile > 0.0 && o.base_radius_quantile <= 1.0, "base_radius_quantile",
          "must be in (0, 1]");
  require(o.axis_xy.allFinite(), "axis_xy", "must be finite");
  require(o.min_points_per_sector >= 2, "min_points_per_sector", "must be ≥ 2 for a line fit");
  require(o.min_fitted_sector_fraction >= 0.0 && o.min_fitted_sector_fraction <= 1.0,
          "min_fitted_sector_fraction", "must be in [0, 1]");
  require(o.min_flank_drop_diameters >= 0.0, "min_flank_drop_diameters", "must be ≥ 0");
  require(o.min_flank_drop_height_fraction >= 0.0, "min_flank_drop_height_fraction", "must be ≥ 0");
  require(o.min_r_squared <= 1.0, "min_r_squared", "must be ≤ 1");
  require(std::isfinite(o.support_gap_diameters), "support_gap_diameters",
          "must be finite (< 0 keeps every particle)");
}

// Repose angle from the fitted surface z = z0 − r·tanα (physics.md §7 step 4).
double angle_from_slope(double slope) {
  return std::atan(-slope) * kDegreesPerRadian;
}

void fit_sectors(const AngleOfReposeOptions& options, AngleOfReposeResult& result) {
  std::vector<std::vector<double>> r(options.sectors), z(options.sectors);
  std::vector<double> all_r, all_z;
  for (auto& point : result.surface) {
    point.in_flank = point.r >= result.flank_r_min && point.r <= result.flank_r_max;
    if (!point.in_flank || point.hole) continue;
    r[point.sector].push_back(point.r);
    z[point.sector].push_back(point.z);
    all_r.push_back(point.r);
    all_z.push_back(point.z);
  }
  std::vector<double> angles;
  for (int s = 0; s < options.sectors; ++s) {
    SectorFit fit{s, static_cast<int>(r[s].size())};
    if (fit.flank_points >= options.min_points_per_sector) {
      if (const auto line = fit_line(r[s], z[s])) {
        fit.fitted = true;
        fit.angle_deg = angle_from_slope(line->slope);
        fit.r_squared = line->r_squared;
        angles.push_back(fit.angle_deg);
      }
    }
    result.sectors.push_back(fit);
  }
  result.fitted_sectors = static_cast<int>(angles.size());
  if (!angles.empty()) {
    result.angle_deg = mean(angles);  // physics.md §7 step 5: average over sectors
    result.angle_spread_deg = sample_standard_deviation(angles).value_or(0.0);
  }
  if (const auto pooled = fit_line(all_r, all_z)) {
    result.pooled_angle_deg = angle_from_slope(pooled->slope);
    result.pooled_r_squared = pooled->r_squared;
  }
}

std::string format_fixed(double value, int decimals) {
  std::ostringstream text;
  text << std::fixed;
  text.precision(decimals);
  text << value;
  return text.str();
}

std::string format_mm(double metres) {
  return format_fixed(metres * 1e3, 1) + " mm";
}

// Collects every reason the flank fit cannot stand for a repose angle, "; "-separated.
std::string unusable_reason(const AngleOfReposeOptions& o, const AngleOfReposeResult& r) {
  std::string reason;
  auto add = [&reason](const std::string& why) { reason += (reason.empty() ? "" : "; ") + why; };
  if (r.fitted_sectors < std::max(1.0, std::ceil(o.min_fitted_sector_fraction * o.sectors))) {
    add(std::to_string(r.fitted_sectors) + " of " + std::to_string(o.sectors) + " sectors have " +
        std::to_string(o.min_points_per_sector) + " flank points");
    return reason;
  }
  const double min_drop = std::max(o.min_flank_drop_diameters * r.mean_diameter,
                                   o.min_flank_drop_height_fraction * r.height);
  if (!(r.flank_drop >= min_drop)) {
    add("flank drops " + format_mm(r.flank_drop) + " across the fit window, less than " +
        format_mm(min_drop) + ": the deposit is flat, no repose flank");
  }
  if (!(r.pooled_r_squared >= o.min_r_squared)) {
    add("flank fit R² " + format_fixed(r.pooled_r_squared, 2) + " below " +
        format_fixed(o.min_r_squared, 2));
  }
  return reason;
}

void measure_heap(const std::vector<detail::HeapParticle>& heap,
                  const AngleOfReposeOptions& options, AngleOfReposeResult& result) {
  double diameter_sum = 0.0;
  for (const auto& p : heap) {
    diameter_sum += 2.0 * p.radius;
    result.height = std::max(result.height, p.top);
  }
  result.mean_diameter = diameter_sum / static_cast<double>(heap.size());
  result.bin_width = options.bin_width > 0.0 ? options.bin_width : result.mean_diameter;
  if (options.shape == SectorShape::strip) {
    // Three bins wide by default: narrower strips catch too few particles near a loose surface.
    result.strip_width = options.strip_width > 0.0 ? options.strip_width : 3.0 * result.bin_width;
  }
  result.base_radius = detail::base_radius(heap, options.base_radius_quantile);
  // Crude geometric angle atan(2H/D_base) (physics.md §7, alternatives).
  result.crude_angle_deg = std::atan2(result.height, result.base_radius) * kDegreesPerRadian;
  result.flank_r_min = options.flank_min_fraction * result.base_radius;
  result.flank_r_max = options.flank_max_fraction * result.base_radius;
}

}  // namespace

void validate(const AngleOfReposeOptions& options) {
  check_ranges(options);
}

AngleOfReposeResult angle_of_repose(const ParticleArrays& particles,
                                    const AngleOfReposeOptions& options) {
  validate(options);
  check_arrays(particles, {.radii = true, .materials = !options.materials.empty()},
               "angle_of_repose");
  AngleOfReposeResult result;
  detail::SelectedHeap selected = detail::select_heap_particles(particles, options);
  result.particles_unsupported = detail::keep_floor_supported(selected, options);
  result.particles_used = static_cast<int>(selected.positions.size());
  if (selected.positions.empty()) {
    result.reason = "no particles of the selected materials";
    return result;
  }
  result.axis_xy = detail::heap_axis(selected, options);
  const auto heap = detail::to_cylindrical(selected, result.axis_xy, options.floor_z);
  measure_heap(heap, options, result);
  result.surface = detail::top_surface(heap, options.sectors, result.bin_width, result.strip_width,
                                       options.min_particles_per_bin);
  result.holes =
      detail::mark_holes(result.surface, options.hole_depth_diameters * result.mean_diameter);
  fit_sectors(options, result);
  const double angle_rad = result.angle_deg / kDegreesPerRadian;
  result.flank_drop = std::tan(angle_rad) * (result.flank_r_max - result.flank_r_min);
  result.reason = unusable_reason(options, result);
  result.usable = result.reason.empty();
  return result;
}

}  // namespace wetmix::analysis
