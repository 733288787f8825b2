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
  return to_hits(contacts, out, max);
}

int MeshWall::to_hits(std::vector<geometry::SurfaceContact>& contacts, WallHit* out,
                      int max) const {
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

void MeshWall::reset_particles(std::size_t particles, double skin) {
  cache_.assign(particles, TriangleCache{});
  cache_skin_ = skin;
  cache_slack_ = 4.0 * scene_.length_tolerance();
}

void MeshWall::gather(TriangleCache& cache, const Vec3& centre_body, double reach) const {
  thread_local std::vector<std::uint32_t> near;
  scene_.triangles_near(centre_body, reach, near);
  cache.centre = centre_body;
  cache.reach = reach;
  cache.overflow = near.size() > cache.triangles.size();
  cache.count = static_cast<std::uint16_t>(cache.overflow ? 0 : near.size());
  std::copy_n(near.begin(), cache.count, cache.triangles.begin());
}

int MeshWall::find_for(std::size_t particle, const Vec3& centre, double radius, double margin,
                       WallHit* out, int max) {
  if (!cache_enabled_ || particle >= cache_.size() || cache_skin_ <= 0.0)
    return find(centre, radius, margin, out, max);
  if (max < 1) return 0;
  const Vec3 c = pose_.to_body(centre);
  const double search = radius + margin;
  TriangleCache& cache = cache_[particle];
  // Every triangle within `search` of c lies within |c − c0| + search of the
  // gathering centre c0 (triangle inequality), so it is in the cache while
  // |c − c0| stays below reach − search; the slack absorbs round-off.
  const double allowed = cache.reach - search - cache_slack_;
  if (cache.reach < 0.0 || allowed < 0.0 || (c - cache.centre).squaredNorm() > allowed * allowed)
    gather(cache, c, search + cache_slack_ + cache_skin_);
  if (cache.count == 0 && !cache.overflow) return 0;  // nothing within reach: most particles
  thread_local std::vector<geometry::SurfaceContact> contacts;
  if (cache.overflow)
    scene_.query(c, search, contacts);
  else
    scene_.query_among(c, search, cache.triangles.data(), cache.count, contacts);
  return to_hits(contacts, out, max);
}

}  // namespace wetmix::core
