// Queries of a moving body in world coordinates: the centre goes into the body
// frame, the contacts come back out.
#pragma once

#include "geometry/mesh_scene.hpp"
#include "geometry/motion.hpp"

namespace wetmix::geometry {

// MeshScene::query for a body at `pose`; `out` holds world-frame points and normals.
void query_world(const MeshScene& scene, const Pose& pose, const Eigen::Vector3d& centre_world,
                 double search_radius, std::vector<SurfaceContact>& out);

}  // namespace wetmix::geometry
