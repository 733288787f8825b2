#include "geometry/world_query.hpp"

namespace wetmix::geometry {

void query_world(const MeshScene& scene, const Pose& pose, const Eigen::Vector3d& centre_world,
                 double search_radius, std::vector<SurfaceContact>& out) {
  scene.query(pose.to_body(centre_world), search_radius, out);
  for (SurfaceContact& c : out) {  // distances are invariant under the rigid map
    c.point = pose.apply(c.point);
    c.normal = pose.rotation * c.normal;
  }
}

}  // namespace wetmix::geometry
