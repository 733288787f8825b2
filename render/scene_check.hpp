#pragma once
// Consistency checks and extents of a Scene.
#include <Eigen/Geometry>
#include <utility>

#include "render/camera.hpp"
#include "render/scene.hpp"

namespace wetmix::render {

// Throws RenderError naming the offending key (e.g. "meshes[2].triangles").
void check_scene(const Scene& scene);

// Near and far clip distances that enclose the scene's bounds as seen by camera.
std::pair<double, double> depth_range(const Scene& scene, const Camera& camera);

}  // namespace wetmix::render
