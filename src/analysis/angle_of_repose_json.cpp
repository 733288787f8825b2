#include <nlohmann/json.hpp>

#include "analysis/angle_of_repose.hpp"

namespace wetmix::analysis {
namespace {

const char* axis_name(HeapAxis axis) {
  switch (axis) {
    case HeapAxis::apex:
      return "apex";
    case HeapAxis::fixed:
      return "fixed";
    case HeapAxis::centroid:
      break;
  }
  return "centroid";
}

nlohmann::json sectors_json(const std::vector<SectorFit>& sectors) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& s : sectors) {
    out.push_back({{"sector", s.sector},
                   {"flank_points", s.flank_points},
                   {"fitted", s.fitted},
                   {"angle_deg", s.angle_deg},
                   {"r_squared", s.r_squared}});
  }
  return out;
}

nlohmann::json surface_json(const std::vector<SurfacePoint>& surface) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& p : surface) {
    out.push_back(
        {{"sector", p.sector}, {"r", p.r}, {"z", p.z}, {"in_flank", p.in_flank}, {"hole", p.hole}});
  }
  return out;
}

}  // namespace

void to_json(nlohmann::json& out, const AngleOfReposeOptions& o) {
  out = {{"sectors", o.sectors},
         {"bin_width", o.bin_width},
         {"shape", o.shape == SectorShape::strip ? "strip" : "wedge"},
         {"strip_width", o.strip_width},
         {"flank_fraction", {o.flank_min_fraction, o.flank_max_fraction}},
         {"floor_z", o.floor_z},
         {"materials", o.materials},
         {"min_particles_per_bin", o.min_particles_per_bin},
         {"hole_depth_diameters", o.hole_depth_diameters},
         {"base_radius_quantile", o.base_radius_quantile},
         {"support_gap_diameters", o.support_gap_diameters},
         {"axis", axis_name(o.axis)},
         {"axis_xy", {o.axis_xy.x(), o.axis_xy.y()}},
         {"min_points_per_sector", o.min_points_per_sector},
         {"min_fitted_sector_fraction", o.min_fitted_sector_fraction},
         {"min_flank_drop_diameters", o.min_flank_drop_diameters},
         {"min_flank_drop_height_fraction", o.min_flank_drop_height_fraction},
         {"min_r_squared", o.min_r_squared}};
}

void to_json(nlohmann::json& out, const AngleOfReposeResult& r) {
  out = {{"usable", r.usable},
         {"reason", r.reason},
         {"angle_deg", r.angle_deg},
         {"angle_spread_deg", r.angle_spread_deg},
         {"pooled_angle_deg", r.pooled_angle_deg},
         {"pooled_r_squared", r.pooled_r_squared},
         {"height", r.height},
         {"base_radius", r.base_radius},
         {"crude_angle_deg", r.crude_angle_deg},
         {"flank_drop", r.flank_drop},
         {"flank_r", {r.flank_r_min, r.flank_r_max}},
         {"bin_width", r.bin_width},
         {"strip_width", r.strip_width},
         {"mean_diameter", r.mean_diameter},
         {"axis_xy", {r.axis_xy.x(), r.axis_xy.y()}},
         {"particles_used", r.particles_used},
         {"particles_unsupported", r.particles_unsupported},
         {"fitted_sectors", r.fitted_sectors},
         {"holes", r.holes},
         {"sectors", sectors_json(r.sectors)},
         {"surface", surface_json(r.surface)}};
}

}  // namespace wetmix::analysis
