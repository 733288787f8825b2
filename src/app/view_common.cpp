#include "app/view_common.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "render/colormap.hpp"
#include "render/sphere_set.hpp"

namespace wetmix::app {

Eigen::Matrix4d matrix_of(const geometry::Pose& pose) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = pose.rotation;
  m.topRightCorner<3, 1>() = pose.translation;
  return m;
}

render::MeshDraw mesh_draw(const geometry::TriangleMesh& mesh, const geometry::Pose& pose,
                           float opacity) {
  render::MeshDraw d;
  for (const auto& v : mesh.vertices) d.vertices.push_back(v.cast<float>());
  d.triangles.assign(mesh.triangles.begin(), mesh.triangles.end());
  d.pose = matrix_of(pose);
  d.opacity = opacity;
  return d;
}

namespace {

// Sutherland & Hodgman (1974) polygon clipping of one triangle against the half space
// d(x) = n·(x − point) ≤ 0: the kept polygon (0, 3 or 4 corners), in the body frame.
std::vector<Eigen::Vector3d> clip_triangle(const std::array<Eigen::Vector3d, 3>& body,
                                           const std::array<double, 3>& d) {
  std::vector<Eigen::Vector3d> kept;
  for (int k = 0; k < 3; ++k) {
    const int next = (k + 1) % 3;
    if (d[k] <= 0) kept.push_back(body[k]);
    if ((d[k] <= 0) != (d[next] <= 0))  // the edge crosses the plane: its crossing point
      kept.push_back(body[k] + d[k] / (d[k] - d[next]) * (body[next] - body[k]));
  }
  return kept;
}

}  // namespace

render::MeshDraw mesh_draw_cut(const geometry::TriangleMesh& mesh, const geometry::Pose& pose,
                               const Eigen::Vector3d& point, const Eigen::Vector3d& n) {
  render::MeshDraw d = mesh_draw(mesh, pose);
  d.triangles.clear();
  for (const auto& t : mesh.triangles) {
    const std::array<Eigen::Vector3d, 3> body{mesh.vertices[t[0]], mesh.vertices[t[1]],
                                              mesh.vertices[t[2]]};
    std::array<double, 3> dist{};
    for (int k = 0; k < 3; ++k) dist[k] = n.dot(pose.apply(body[k]) - point);
    if (dist[0] <= 0 && dist[1] <= 0 && dist[2] <= 0) {
      d.triangles.push_back(t);
      continue;
    }
    const std::vector<Eigen::Vector3d> kept = clip_triangle(body, dist);
    if (kept.size() < 3) continue;
    const auto first = static_cast<uint32_t>(d.vertices.size());
    for (const auto& v : kept) d.vertices.push_back(v.cast<float>());
    for (uint32_t k = 1; k + 1 < kept.size(); ++k)
      d.triangles.push_back({first, first + k, first + k + 1});
  }
  return d;
}

Eigen::AlignedBox3d posed_bounds(const geometry::TriangleMesh& mesh, const geometry::Pose& pose) {
  Eigen::AlignedBox3d box;
  for (const auto& v : mesh.vertices) box.extend(pose.apply(v));
  return box;
}

Eigen::AlignedBox3d particle_bounds(const FrameData& frame) {
  Eigen::AlignedBox3d box;
  for (std::size_t i = 0; i < frame.positions.size(); ++i) {
    const Eigen::Vector3d r = Eigen::Vector3d::Constant(frame.radii[i]);
    box.extend(frame.positions[i] - r);
    box.extend(frame.positions[i] + r);
  }
  return box;
}

render::SphereSet spheres_by_material(const FrameData& frame) {
  const std::vector<double> values(frame.materials.begin(), frame.materials.end());
  return render::make_sphere_set(frame.positions, frame.radii, values, render::colormap("material"),
                                 0.0, 1.0);
}

std::optional<render::Legend> material_legend(const FrameData& frame,
                                              const std::vector<std::string>& names) {
  if (frame.materials.empty()) return std::nullopt;
  const auto [lo, hi] = std::minmax_element(frame.materials.begin(), frame.materials.end());
  if (*lo == *hi) return std::nullopt;
  render::Legend legend{"material", double(*lo), double(*hi), render::colormap("material"), names};
  return legend;
}

geometry::Pose pose_of(const FrameData& frame, std::size_t b) {
  return b < frame.body_poses.size() ? frame.body_poses[b] : geometry::Pose{};
}

std::vector<double> masses_of(const FrameData& frame, const std::vector<double>& densities) {
  std::vector<double> masses(frame.radii.size());
  for (std::size_t i = 0; i < masses.size(); ++i)  // sphere volume (4/3)πr³
    masses[i] = densities.at(static_cast<std::size_t>(frame.materials[i])) * 4.0 / 3.0 *
                std::numbers::pi * std::pow(frame.radii[i], 3);
  return masses;
}

double scale_bar_for(const render::Camera& camera, double aspect) {
  // Pinhole: the image width spans 2·d·tan(fov/2)·aspect metres at the target's depth d.
  const double depth = (camera.target - camera.eye).norm();
  const double fifth =
      0.2 * aspect * 2.0 * depth * std::tan(0.5 * camera.fov_y_deg * std::numbers::pi / 180.0);
  const double decade = std::pow(10.0, std::floor(std::log10(fifth)));
  for (double step : {5.0, 2.0, 1.0})
    if (step * decade <= fifth) return step * decade;
  return decade;
}

}  // namespace wetmix::app
