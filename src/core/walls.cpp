#include "core/walls.hpp"

#include <cmath>

namespace wetmix::core {

PlaneWall::PlaneWall(std::string name, int material, const Vec3& point, const Vec3& normal,
                     const Vec3& velocity)
    : Wall(std::move(name), material),
      origin_(point),
      point_(point),
      normal_(normal.normalized()),
      velocity_(velocity) {}

void PlaneWall::update(double t) {
  point_ = origin_ + velocity_ * t;
  // An epoch lasts while the plane stays within one skin (along its normal, the
  // only motion that changes distances) of where it began.
  if (skin_ > 0.0 && std::abs((point_ - epoch_point_).dot(normal_)) > skin_) {
    ++epoch_;
    epoch_point_ = point_;
  }
}

void PlaneWall::reset_particles(std::size_t, double skin) {
  skin_ = skin;
  ++epoch_;
  epoch_point_ = point_;
}

bool PlaneWall::may_touch(const Vec3& c, double reach) const {
  return std::abs(signed_distance(c)) < reach;
}

// A grain whose distance d exceeds reach + 3 skins when the caller asks cannot
// come within reach before the bit expires: until the next list rebuild (which
// calls reset_particles) it moves less than one skin (within half a skin of its
// position at the rebuild, the Verlet rule), and while the epoch lasts the plane
// moves at most two skins between any two of its poses (each within one of the
// epoch's start). The slack covers the round-off of d (|c| ≲ 10³ m).
bool PlaneWall::far_outside(const Vec3& c, double reach) const {
  constexpr double slack = 1e-9;
  return skin_ > 0.0 && signed_distance(c) > reach + kReachSkins * skin_ + slack;
}

int PlaneWall::find(const Vec3& c, double radius, double margin, WallHit* out, int max) const {
  const double d = signed_distance(c);
  if (max < 1 || d >= radius + margin || d <= -radius) return 0;
  out[0] = WallHit{normal_, d, c - d * normal_};
  return 1;
}

}  // namespace wetmix::core
