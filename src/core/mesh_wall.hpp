// A triangle-mesh wall: one rigid body (geometry::MeshScene in its body frame)
// moved by a prescribed geometry::MotionTimeline. Contacts follow the
// one-surface-one-contact rule of docs/geometry.md; the core computes their
// forces like any other wall contact (physics.md §1, R* = R_p, m* = m_p).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/walls.hpp"
#include "geometry/mesh_scene.hpp"
#include "geometry/motion.hpp"

namespace wetmix::core {

class MeshWall final : public Wall {
 public:
  MeshWall(std::string name, int material, geometry::MeshScene scene,
           geometry::MotionTimeline motion = {});

  // Caches the pose, the twist and the world bounding box at time t.
  void update(double t) override;
  // Deepest contacts first when there are more than `max`.
  int find(const Vec3& centre, double radius, double margin, WallHit* out, int max) const override;
  Vec3 velocity_at(const Vec3& p) const override { return twist_.velocity_at(p); }
  Vec3 angular_velocity() const override { return twist_.angular; }
  // False when the sphere of radius `reach` around `centre` misses the body's
  // world bounding box (a broad phase: such particles are never queried).
  bool may_touch(const Vec3& centre, double reach) const override {
    return world_bounds_.squaredExteriorDistance(centre) <= reach * reach;
  }
  // find() from the triangles cached for the particle: Embree is asked again
  // only when the particle has moved, in the body frame, further than the skin
  // from where they were gathered (with radius + margin + skin), or
  // far_skins() for a far cache (gather()).
  int find_for(std::size_t particle, const Vec3& centre, double radius, double margin, WallHit* out,
               int max) override;
  void reset_particles(std::size_t particles, double skin) override;
  // The caches follow their particles; a far cache keeps its claim only where the
  // new reference lies, in the body frame, within half a skin of where it was
  // gathered (proof in mesh_wall.cpp), and is gathered again otherwise. The epoch
  // goes on.
  void renumber_particles(const ParticleRenumbering& r) override;
  // An empty cache gathered in this epoch near the body (far_from's proof in mesh_wall.cpp).
  bool far_from(std::size_t particle) const override {
    return particle < cache_.size() && cache_[particle].far && cache_[particle].epoch == epoch_;
  }
  std::uint64_t epoch() const override { return epoch_; }
  // The bounding box is far_skins() further than `reach` (proof in mesh_wall.cpp).
  bool far_outside(const Vec3& centre, double reach) const override;
  // Off: find_for asks Embree every time (the same contacts; for comparisons).
  void use_triangle_cache(bool on) { cache_enabled_ = on; }

  const geometry::Pose& pose() const { return pose_; }
  const geometry::Twist& twist() const { return twist_; }
  const Eigen::AlignedBox3d& world_bounds() const { return world_bounds_; }
  const geometry::MeshScene& scene() const { return scene_; }
  const geometry::MotionTimeline& motion() const { return motion_; }

 private:
  geometry::MeshScene scene_;
  geometry::MotionTimeline motion_;
  Eigen::AlignedBox3d body_bounds_;
  geometry::Pose pose_;
  geometry::Twist twist_;
  Eigen::AlignedBox3d world_bounds_;

  // The triangles within `reach` of `centre` (body frame); reach < 0: none gathered.
  static constexpr int kCachedTriangles = 14;
  // A far cache reaches one skin beyond the search radius for the particle's own
  // motion since the list rebuild, and twice the epoch's limit for the body's:
  // a skin for a moving body, kRestingDrift of one for a body at rest when its
  // epoch began (a drum, a closed door: its grains near it but not at it are then
  // far, and skipped, until it moves). The claim's margin keeps three skins.
  static constexpr double kReachSkins = 3.0;
  static constexpr double kRestingDrift = 1e-3;
  double far_skins() const { return cache_skin_ + 2.0 * epoch_limit_; }
  struct TriangleCache {
    Vec3 centre = Vec3::Zero();
    double reach = -1.0;
    std::uint16_t count = 0;
    bool overflow = false;  // more than kCachedTriangles: ask Embree every time
    bool far = false;       // nothing within far_skins(): far_from() may say so
    std::uint32_t epoch = 0;
    // No cached triangle is nearer to bound_centre than `nearest`: set at the
    // gathering (bound_centre = centre) and again at every exact query, so that
    // grains beside a wall but not touching it skip the query while they stay so.
    double nearest = 0.0;
    Vec3 bound_centre = Vec3::Zero();
    std::array<std::uint32_t, kCachedTriangles> triangles{};
  };
  std::vector<TriangleCache> cache_, renumbered_;  // renumbered_: renumber_particles' scratch
  double cache_skin_ = 0.0;
  double cache_slack_ = 0.0;  // round-off allowance on the reach test
  bool cache_enabled_ = true;
  // Epochs: far_from() answers hold while the body stays within one skin of its
  // pose at the epoch's start, for every body-frame point within claim_radius_
  // of body_centre_.
  std::uint32_t epoch_ = 0;
  geometry::Pose epoch_pose_;
  double epoch_limit_ = 0.0;  // the body's drift that ends the epoch
  Vec3 body_centre_ = Vec3::Zero();
  double claim_radius_ = 0.0;

  void gather(TriangleCache& cache, const Vec3& centre_body, double search) const;
  double nearest_cached(const TriangleCache& cache) const;
  bool keeps_far_claim(const TriangleCache& cache, const Vec3& reference, double search) const;
  void start_epoch();
  double drift_since_epoch() const;
  inline int to_hits(std::vector<geometry::SurfaceContact>& contacts, WallHit* out,
                     int max) const;  // inline, mesh_wall.cpp only
};

// The axis-aligned box around `body` (body frame) placed at `pose`: the box of
// its eight transformed corners.
Eigen::AlignedBox3d transformed_bounds(const Eigen::AlignedBox3d& body, const geometry::Pose& pose);

}  // namespace wetmix::core
