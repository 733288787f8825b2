#include "synthetic_heaps.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>

namespace wetmix::analysis::testing {
namespace {

double radians(double degrees) {
  return degrees * std::numbers::pi / 180.0;
}

// Uniform grid of cells of edge 2R over a box, for overlap checks during placement.
class PlacementGrid {
 public:
  PlacementGrid(const Eigen::Vector3d& low, const Eigen::Vector3d& high, double cell)
      : low_(low), cell_(cell) {
    for (int a = 0; a < 3; ++a) count_[a] = static_cast<int>((high[a] - low[a]) / cell) + 1;
    cells_.resize(static_cast<std::size_t>(count_[0]) * count_[1] * count_[2]);
  }

  bool overlaps(const SphereSet& set, const Eigen::Vector3d& p, double diameter) const {
    const Eigen::Array3i c = cell_of(p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const Eigen::Array3i n = c + Eigen::Array3i(dx, dy, dz);
          if ((n < 0).any() || (n >= count_).any()) continue;
          for (int index : cells_[flat(n)]) {
            if ((set.positions[index] - p).squaredNorm() < diameter * diameter) return true;
          }
        }
    return false;
  }

  void insert(const Eigen::Vector3d& p, int index) { cells_[flat(cell_of(p))].push_back(index); }

 private:
  Eigen::Array3i cell_of(const Eigen::Vector3d& p) const {
    return ((p - low_) / cell_).array().floor().cast<int>().min(count_ - 1).max(0);
  }
  std::size_t flat(const Eigen::Array3i& c) const {
    return (static_cast<std::size_t>(c.z()) * count_.y() + c.y()) * count_.x() + c.x();
  }

  Eigen::Vector3d low_;
  double cell_;
  Eigen::Array3i count_;
  std::vector<std::vector<int>> cells_;
};

}  // namespace

void SphereSet::add(const Eigen::Vector3d& position, double radius, int material) {
  positions.push_back(position);
  radii.push_back(radius);
  materials.push_back(material);
}

SphereSet random_cone(double radius, double apex_height, double angle_deg, std::uint64_t seed,
                      bool surface_first, double attempts_per_diameter_cubed) {
  const double tan_a = std::tan(radians(angle_deg));
  const double cos_a = std::cos(radians(angle_deg));
  const double z_max = apex_height - radius / cos_a;  // centre height under the apex
  const double r_max = (z_max - radius) / tan_a;      // a centre resting on the floor
  const double d = 2.0 * radius;
  SphereSet set;
  if (r_max <= 0.0) return set;
  PlacementGrid grid({-r_max, -r_max, radius}, {r_max, r_max, z_max}, d);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> horizontal(-r_max, r_max), vertical(radius, z_max);
  auto try_place = [&](const Eigen::Vector3d& p) {
    if (grid.overlaps(set, p, d)) return;
    grid.insert(p, static_cast<int>(set.positions.size()));
    set.add(p, radius);
  };
  const double floor_area = std::numbers::pi * r_max * r_max;
  const auto surface_attempts = static_cast<long>(surface_first ? 40.0 * floor_area / (d * d) : 0);
  for (long attempt = 0; attempt < surface_attempts; ++attempt) {
    const Eigen::Vector2d xy(horizontal(random), horizontal(random));
    const double r = xy.norm();
    if (r > r_max) continue;
    try_place({xy.x(), xy.y(), apex_height - r * tan_a - radius / cos_a});  // touches the surface
  }
  const double volume = floor_area * (z_max - radius);
  const auto attempts = static_cast<long>(attempts_per_diameter_cubed * volume / (d * d * d));
  for (long attempt = 0; attempt < attempts; ++attempt) {
    const Eigen::Vector3d p(horizontal(random), horizontal(random), vertical(random));
    const double r = p.head<2>().norm();
    if ((apex_height - r * tan_a - p.z()) * cos_a < radius) continue;  // pokes through the cone
    try_place(p);
  }
  return set;
}

SphereSet ring_cone(double radius, double apex_height, double angle_deg, double spacing,
                    int per_ring) {
  const double tan_a = std::tan(radians(angle_deg));
  const double cos_a = std::cos(radians(angle_deg));
  SphereSet set;
  for (int k = 1;; ++k) {
    const double r = k * spacing;
    const double z = apex_height - r * tan_a - radius / cos_a;  // touches the surface
    if (z < radius) break;
    for (int j = 0; j < per_ring; ++j) {
      const double theta = (j + 0.5) * 2.0 * std::numbers::pi / per_ring;
      set.add({r * std::cos(theta), r * std::sin(theta), z}, radius);
    }
  }
  return set;
}

SphereSet flat_monolayer(double radius, double disc_radius) {
  return flat_topped_deposit(radius, {disc_radius});
}

SphereSet flat_topped_deposit(double radius, const std::vector<double>& layer_disc_radii) {
  const double d = 2.0 * radius;
  SphereSet set;
  for (std::size_t layer = 0; layer < layer_disc_radii.size(); ++layer) {
    const double disc = layer_disc_radii[layer];
    const int n = static_cast<int>(disc / d);
    for (int i = -n; i <= n; ++i)
      for (int j = -n; j <= n; ++j) {
        const Eigen::Vector2d xy(i * d, j * d);
        if (xy.norm() + radius <= disc) set.add({xy.x(), xy.y(), radius + layer * d}, radius);
      }
  }
  return set;
}

SphereSet rotated_about_vertical(const SphereSet& set, double angle_deg,
                                 const Eigen::Vector2d& axis_xy) {
  const Eigen::Rotation2Dd rotation(radians(angle_deg));
  SphereSet out = set;
  for (auto& p : out.positions) {
    const Eigen::Vector2d xy = axis_xy + rotation * (p.head<2>() - axis_xy);
    p.head<2>() = xy;
  }
  return out;
}

}  // namespace wetmix::analysis::testing
