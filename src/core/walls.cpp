#include "core/walls.hpp"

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
}

int PlaneWall::find(const Vec3& c, double radius, double margin, WallHit* out, int max) const {
  const double d = (c - point_).dot(normal_);
  if (max < 1 || d >= radius + margin || d <= -radius) return 0;
  out[0] = WallHit{normal_, d, c - d * normal_};
  return 1;
}

}  // namespace wetmix::core
