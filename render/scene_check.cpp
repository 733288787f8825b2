#include "render/scene_check.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "render/error.hpp"
#include "render/renderer.hpp"

namespace wetmix::render {
namespace {
void check_spheres(const SphereSet& spheres) {
  const size_t count = spheres.centres.size();
  if (spheres.radii.size() != count || spheres.colours.size() != count)
    throw RenderError("spheres", "centres, radii and colours differ in length (" +
                                     std::to_string(count) + ", " +
                                     std::to_string(spheres.radii.size()) + ", " +
                                     std::to_string(spheres.colours.size()) + ")");
  for (size_t i = 0; i < count; ++i)
    if (!(spheres.radii[i] > 0) || !spheres.centres[i].allFinite())
      throw RenderError("spheres[" + std::to_string(i) + "]",
                        "radius must be positive and the centre finite");
}

void check_mesh(const MeshDraw& mesh, size_t index) {
  const std::string key = "meshes[" + std::to_string(index) + "]";
  for (const auto& triangle : mesh.triangles)
    for (uint32_t vertex : triangle)
      if (vertex >= mesh.vertices.size())
        throw RenderError(key + ".triangles", "vertex index " + std::to_string(vertex) + " past " +
                                                  std::to_string(mesh.vertices.size()) +
                                                  " vertices");
  if (!(mesh.opacity > 0 && mesh.opacity <= 1))
    throw RenderError(key + ".opacity", "must be in (0, 1]");
  if (!mesh.pose.allFinite()) throw RenderError(key + ".pose", "must be finite");
}
}  // namespace

void check_scene(const Scene& scene) {
  check_spheres(scene.spheres);
  for (size_t i = 0; i < scene.meshes.size(); ++i) check_mesh(scene.meshes[i], i);
  if (scene.cut_plane && scene.cut_plane->head<3>().norm() == 0)
    throw RenderError("cut_plane", "normal must not be zero");
  if (!(scene.line_width_px > 0)) throw RenderError("line_width_px", "must be positive");
  if (scene.legend && !scene.legend->map.categorical && !(scene.legend->max > scene.legend->min))
    throw RenderError("legend.max", "must be greater than legend.min");
  if (scene.legend && scene.legend->map.stops.empty())
    throw RenderError("legend.map", "colour map has no stops");
}

Eigen::AlignedBox3d scene_bounds(const Scene& scene) {
  Eigen::AlignedBox3d box;
  const SphereSet& spheres = scene.spheres;
  for (size_t i = 0; i < spheres.centres.size() && i < spheres.radii.size(); ++i) {
    const Eigen::Vector3d centre = spheres.centres[i].cast<double>();
    box.extend(centre - Eigen::Vector3d::Constant(spheres.radii[i]));
    box.extend(centre + Eigen::Vector3d::Constant(spheres.radii[i]));
  }
  for (const MeshDraw& mesh : scene.meshes)
    for (const Eigen::Vector3f& vertex : mesh.vertices)
      box.extend((mesh.pose * vertex.cast<double>().homogeneous()).head<3>());
  for (const auto& [a, b] : scene.lines) box.extend(a), box.extend(b);
  return box;
}

std::pair<double, double> depth_range(const Scene& scene, const Camera& camera) {
  const Eigen::AlignedBox3d box = scene_bounds(scene);
  if (box.isEmpty()) return {0.01, 100.0};
  const Eigen::Vector3d forward = (camera.target - camera.eye).normalized();
  double nearest = INFINITY, farthest = -INFINITY;
  for (int corner = 0; corner < 8; ++corner) {
    const double depth =
        forward.dot(box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)) - camera.eye);
    nearest = std::min(nearest, depth);
    farthest = std::max(farthest, depth);
  }
  const double far_m = std::max(farthest * 1.01, 1e-6);
  // Impostor quads stick out of the box by up to a radius towards the eye.
  float largest_radius = 0;
  for (float radius : scene.spheres.radii) largest_radius = std::max(largest_radius, radius);
  const double near_m = std::max(0.99 * nearest - 2.0 * largest_radius, far_m * 1e-4);
  return {near_m, far_m};
}

}  // namespace wetmix::render
