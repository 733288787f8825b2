// The settled heap from the side with the fitted cone lines drawn over it (paper Figures 8
// and 10), from the angle_of_repose result (src/analysis/angle_of_repose.hpp).
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <utility>
#include <vector>

#include "app/render_views.hpp"

namespace wetmix::app {

// The cone of the fitted flank: axis through base_centre (on the floor), slope angle_deg,
// apex `height` above the floor, meeting the floor at toe_radius = height / tan(angle).
struct HeapCone {
  Eigen::Vector3d base_centre = Eigen::Vector3d::Zero();
  double angle_deg = 0.0, height = 0.0, toe_radius = 0.0;
};

// From an angle_of_repose result: the slope is angle_deg, the axis axis_xy, and the height
// the least-squares intercept of z = height − tan(angle)·r at that fixed slope over the flank
// points (in_flank, not holes) — the mean of z + tan(angle)·r. Empty when the result has no
// positive angle or no flank points.
std::optional<HeapCone> heap_cone(const nlohmann::json& result, double floor_z);

// The two generators that outline the cone seen from `eye`: those whose tangent plane holds
// the eye. The line from the apex through the eye meets the floor at P; the generators end at
// the points where the tangents from P touch the base circle. When P falls inside the circle
// (the eye looks down on the cone) the generators across the view are returned instead.
std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> cone_outline(const HeapCone& cone,
                                                                      const Eigen::Vector3d& eye);

ViewPicture heap_view(const ViewCase& c, const FrameData& frame, const nlohmann::json& result,
                      double aspect);

// floor_z of the case's angle_of_repose options (0 without that analysis).
double heap_floor_z(const ViewCase& c);

}  // namespace wetmix::app
