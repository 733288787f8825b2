#include "core/mesh_wall.hpp"

#include <algorithm>
#include <vector>

namespace wetmix::core {

Eigen::AlignedBox3d transformed_bounds(const Eigen::AlignedBox3d& body,
                                       const geometry::Pose& pose) {
  Eigen::AlignedBox3d world;
  for (int k = 0; k < 8; ++k) {
    const auto corner = static_cast<Eigen::AlignedBox3d::CornerType>(k);
    world.extend(pose.apply(body.corner(corner)));
  }
  return world;
}

MeshWall::MeshWall(std::string name, int material, geometry::MeshScene scene,
                   geometry::MotionTimeline motion)
    : Wall(std::move(name), material),
      scene_(std::move(scene)),
      motion_(std::move(motion)),
      body_bounds_(scene_.bounds()) {
  update(0.0);
}

void MeshWall::update(double t) {
  pose_ = motion_.pose(t);
  twist_ = motion_.twist(t);
  world_bounds_ = transformed_bounds(body_bounds_, pose_);
}

bool MeshWall::may_touch(const Vec3& centre, double reach) const {
  return world_bounds_.squaredExteriorDistance(centre) <= reach * reach;
}

int MeshWall::find(const Vec3& centre, double radius, double margin, WallHit* out, int max) const {
  // Per-thread scratch: find() runs concurrently and must not allocate per call.
  thread_local std::vector<geometry::SurfaceContact> contacts;
  if (max < 1) return 0;
  scene_.query(pose_.to_body(centre), radius + margin, contacts);
  auto deeper = [](const geometry::SurfaceContact& a, const geometry::SurfaceContact& b) {
    return a.distance < b.distance;
  };
  const int kept = std::min<int>(max, static_cast<int>(contacts.size()));
  if (kept < static_cast<int>(contacts.size()))
    std::partial_sort(contacts.begin(), contacts.begin() + kept, contacts.end(), deeper);
  // Distances are invariant under the rigid map; points and normals go back
  // to the world (x_w = R x_b + t, geometry/motion.hpp).
  for (int h = 0; h < kept; ++h) {
    const geometry::SurfaceContact& c = contacts[h];
    out[h] = WallHit{pose_.rotation * c.normal, c.distance, pose_.apply(c.point)};
  }
  return kept;
}

}  // namespace wetmix::core
