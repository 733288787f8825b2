#include "app/view_heap.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "analysis/options_json.hpp"
#include "app/view_common.hpp"
#include "render/overlay.hpp"

namespace wetmix::app {

namespace {

using Segment = std::pair<Eigen::Vector3d, Eigen::Vector3d>;

double radians(double degrees) {
  return degrees * std::numbers::pi / 180.0;
}

// Side view, raised a little so the floor shows, but by at most a third of the cone's slope:
// from above the slope the outline generators fold onto the cone's back (tangent points near
// the far rim) and no longer trace the heap's profile. The outline is exact for any eye.
constexpr double kHeapElevationDeg = 12.0;

double heap_elevation_deg(const std::optional<HeapCone>& cone) {
  return cone ? std::min(kHeapElevationDeg, cone->angle_deg / 3.0) : kHeapElevationDeg;
}

Eigen::Vector3d rim_point(const HeapCone& cone, double azimuth) {
  return cone.base_centre +
         cone.toe_radius * Eigen::Vector3d(std::cos(azimuth), std::sin(azimuth), 0.0);
}

// A light floor square under the heap (the slab), 1.3 times the heap's footprint.
render::MeshDraw floor_quad(const Eigen::AlignedBox3d& box, double floor_z) {
  const Eigen::Vector3d centre = box.center();
  const double half = 0.65 * std::max(box.sizes().x(), box.sizes().y());
  render::MeshDraw quad;
  const int corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (const auto& corner : corners)
    quad.vertices.emplace_back(float(centre.x() + corner[0] * half),
                               float(centre.y() + corner[1] * half), float(floor_z));
  quad.triangles = {{0, 1, 2}, {0, 2, 3}};
  quad.colour = {0.86f, 0.86f, 0.84f};
  return quad;
}

// The heap's box: per axis, the centres between the 0.5 % and 99.5 % quantiles (grains that
// bounced away or rode up on the lifted tube do not set the framing), grown by the largest radius.
Eigen::AlignedBox3d heap_box(const FrameData& frame) {
  const std::size_t n = frame.positions.size();
  if (n < 200) return particle_bounds(frame);
  const double radius = *std::max_element(frame.radii.begin(), frame.radii.end());
  Eigen::AlignedBox3d box;
  std::vector<double> values(n);
  for (int axis = 0; axis < 3; ++axis) {
    for (std::size_t i = 0; i < n; ++i) values[i] = frame.positions[i][axis];
    std::sort(values.begin(), values.end());
    box.min()[axis] = values[n / 200] - radius;
    box.max()[axis] = values[n - 1 - n / 200] + radius;
  }
  return box;
}

// The verdict of an analysis reason "measured: verdict; more", else its first clause: one line.
std::string reason_gist(const std::string& reason) {
  const std::size_t colon = reason.find(": ");
  const std::size_t from = colon == std::string::npos ? 0 : colon + 2;
  return reason.substr(from, reason.find(';', from) - from);
}

std::string heap_caption(double time, const nlohmann::json& result,
                         const std::optional<HeapCone>& cone) {
  std::string text = render::time_stamp(time);
  if (cone)
    text += fmt::format("   angle of repose {:.1f}\u00b0", cone->angle_deg);
  else
    text += "   no cone fitted";
  if (result.is_object() && !result.value("usable", false))
    text += " (not usable: " + reason_gist(result.value("reason", std::string("no result"))) + ")";
  return text;
}

}  // namespace

std::optional<HeapCone> heap_cone(const nlohmann::json& result, double floor_z) {
  if (!result.is_object() || !result.contains("angle_deg") || !result.contains("axis_xy"))
    return std::nullopt;
  const double angle = result["angle_deg"].get<double>();
  if (!(angle > 0 && angle < 90)) return std::nullopt;
  const double slope = std::tan(radians(angle));
  double sum = 0.0;
  int count = 0;
  for (const auto& p : result.value("surface", nlohmann::json::array())) {
    if (!p.value("in_flank", false) || p.value("hole", false)) continue;
    sum += p["z"].get<double>() + slope * p["r"].get<double>();
    ++count;
  }
  if (count == 0) return std::nullopt;
  HeapCone cone;
  cone.base_centre = {result["axis_xy"][0].get<double>(), result["axis_xy"][1].get<double>(),
                      floor_z};
  cone.angle_deg = angle;
  cone.height = sum / count;
  cone.toe_radius = cone.height / slope;
  if (!(cone.height > 0)) return std::nullopt;
  return cone;
}

std::vector<Segment> cone_outline(const HeapCone& cone, const Eigen::Vector3d& eye) {
  const Eigen::Vector3d apex = cone.base_centre + Eigen::Vector3d(0, 0, cone.height);
  const Eigen::Vector3d to_eye = eye - apex;
  Eigen::Vector2d from_centre;  // direction of P from the axis, and P's distance
  double distance = 0.0;
  if (std::abs(to_eye.z()) < 1e-9 * to_eye.norm()) {  // eye level with the apex: P at infinity
    from_centre = to_eye.head<2>().normalized();
    distance = std::numeric_limits<double>::infinity();
  } else {
    const double s = -cone.height / to_eye.z();  // apex + s·(eye − apex) lies on the floor
    const Eigen::Vector2d p = (apex + s * to_eye - cone.base_centre).head<2>();
    distance = p.norm();
    from_centre = p / distance;
  }
  const double beta = std::atan2(from_centre.y(), from_centre.x());
  double alpha = 0.5 * std::numbers::pi;  // tangent points from P: cos(alpha) = R / |P − C|
  if (std::isfinite(distance)) {
    if (distance <= cone.toe_radius) {  // the eye looks down on the cone: across the view
      const Eigen::Vector2d across(-to_eye.y(), to_eye.x());
      const double a = std::atan2(across.y(), across.x());
      return {{rim_point(cone, a), apex}, {rim_point(cone, a + std::numbers::pi), apex}};
    }
    alpha = std::acos(cone.toe_radius / distance);
  }
  return {{rim_point(cone, beta + alpha), apex}, {rim_point(cone, beta - alpha), apex}};
}

double heap_floor_z(const ViewCase& c) {
  return c.heap ? analysis::angle_of_repose_options(c.heap->options, c.materials).floor_z : 0.0;
}

ViewPicture heap_view(const ViewCase& c, const FrameData& frame, const nlohmann::json& result,
                      double aspect) {
  ViewPicture view;
  const double floor_z = heap_floor_z(c);
  const std::optional<HeapCone> cone = heap_cone(result, floor_z);
  Eigen::AlignedBox3d box = heap_box(frame);
  if (cone) {
    box.extend(cone->base_centre + Eigen::Vector3d(0, 0, cone->height));
    for (int k = 0; k < 4; ++k) box.extend(rim_point(*cone, 0.5 * std::numbers::pi * k));
  }
  if (box.isEmpty()) box.extend(Eigen::Vector3d(0, 0, floor_z)).extend(Eigen::Vector3d::Ones());
  auto& scene = view.scene;
  scene.spheres = spheres_by_material(frame);
  scene.meshes.push_back(floor_quad(box, floor_z));
  for (std::size_t b = 0; b < c.bodies.size(); ++b)  // e.g. the tube, if still near the heap
    if (posed_bounds(c.bodies[b].mesh, pose_of(frame, b)).intersects(box))
      scene.meshes.push_back(mesh_draw(c.bodies[b].mesh, pose_of(frame, b)));
  const double e = radians(heap_elevation_deg(cone));
  view.camera =
      render::fit_camera({0, -std::cos(e), std::sin(e)}, Eigen::Vector3d::UnitZ(), box, aspect);
  if (cone) scene.lines = cone_outline(*cone, view.camera.eye);
  scene.line_colour = {0.85f, 0.08f, 0.08f};
  scene.legend = material_legend(frame, c.materials);
  scene.caption = heap_caption(frame.time, result, cone);
  scene.scale_bar_m = scale_bar_for(view.camera, aspect);
  return view;
}

}  // namespace wetmix::app
