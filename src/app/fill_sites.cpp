// Size sampling and lattice sites for fills.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <unordered_map>

#include "app/fill.hpp"

namespace wetmix::app {

using casefile::DistributionType;
using core::Vec3;

namespace {

double sample_diameter(const casefile::SizeDistribution& d, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  switch (d.type) {
    case DistributionType::fixed:
      return d.diameter;
    case DistributionType::uniform:
      return d.min + (d.max - d.min) * u01(rng);
    case DistributionType::normal: {
      std::normal_distribution<double> n(d.mean, d.sd);
      for (;;) {  // truncated to [min, max]
        const double x = n(rng);
        if (x >= d.min && x <= d.max) return x;
      }
    }
    case DistributionType::sieve: {
      // Mass fraction per sieve class → number fraction ∝ mass / (mean d³) of the class.
      std::vector<double> weight(d.sizes.size() - 1);
      for (std::size_t k = 0; k + 1 < d.sizes.size(); ++k) {
        const double dm = 0.5 * (d.sizes[k] + d.sizes[k + 1]);
        weight[k] = (d.passing[k + 1] - d.passing[k]) / (dm * dm * dm);
      }
      std::discrete_distribution<std::size_t> cls(weight.begin(), weight.end());
      const std::size_t k = cls(rng);
      // Uniform in d³ within the class keeps the class's mass share.
      const double a = std::pow(d.sizes[k], 3), b = std::pow(d.sizes[k + 1], 3);
      return std::cbrt(a + (b - a) * u01(rng));
    }
  }
  return d.diameter;
}

}  // namespace

std::vector<double> sample_diameters(const casefile::SizeDistribution& d, std::int64_t count,
                                     double mass, double density, std::mt19937_64& rng) {
  std::vector<double> out;
  if (count > 0) {
    out.reserve(static_cast<std::size_t>(count));
    for (std::int64_t k = 0; k < count; ++k) out.push_back(sample_diameter(d, rng));
    return out;
  }
  double total = 0.0;
  while (total < mass) {
    const double dia = sample_diameter(d, rng);
    out.push_back(dia);
    total += density * std::numbers::pi / 6.0 * dia * dia * dia;
  }
  return out;
}

namespace {

// Orthonormal u, v perpendicular to a unit axis.
std::pair<Vec3, Vec3> frame_of(const Vec3& axis) {
  const Vec3 helper = std::abs(axis.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
  const Vec3 u = axis.cross(helper).normalized();
  return {u, axis.cross(u)};
}

void box_sites(const Vec3& lo, const Vec3& hi, double r, double pitch,
               const std::function<bool(const Vec3&)>& keep, std::vector<Vec3>& out) {
  const Vec3 a = lo + Vec3::Constant(r), b = hi - Vec3::Constant(r);
  if ((b.array() < a.array()).any()) return;
  for (double z = a.z(); z <= b.z() + 1e-12; z += pitch)
    for (double y = a.y(); y <= b.y() + 1e-12; y += pitch)
      for (double x = a.x(); x <= b.x() + 1e-12; x += pitch) {
        const Vec3 p(x, y, z);
        if (keep(p)) out.push_back(p);
      }
}

}  // namespace

std::vector<Vec3> region_sites(const casefile::RegionSpec& region, double r, double pitch,
                               const std::function<bool(const Vec3&)>& inside,
                               const Eigen::AlignedBox3d& body_bounds) {
  std::vector<Vec3> out;
  switch (region.type) {
    case casefile::RegionType::box:
      box_sites(
          region.box.min, region.box.max, r, pitch, [](const Vec3&) { return true; }, out);
      break;
    case casefile::RegionType::cylinder: {
      const Vec3 axis = region.axis.normalized();
      const auto [u, v] = frame_of(axis);
      const double reach = region.radius - r;
      for (double h = r; h <= region.height - r + 1e-12; h += pitch)
        for (double a = -reach; a <= reach + 1e-12; a += pitch)
          for (double b = -reach; b <= reach + 1e-12; b += pitch)
            if (a * a + b * b <= reach * reach)
              out.push_back(region.base + h * axis + a * u + b * v);
      break;
    }
    case casefile::RegionType::inside: {
      Vec3 lo = body_bounds.min(), hi = body_bounds.max();
      if (region.clip) {
        lo = lo.cwiseMax(region.clip->min);
        hi = hi.cwiseMin(region.clip->max);
      }
      box_sites(lo, hi, r, pitch, inside, out);
      break;
    }
  }
  return out;
}

}  // namespace wetmix::app

namespace wetmix::app {
namespace {

// A uniform point of the region where a sphere of radius r fits (rejection for `inside`).
std::optional<Vec3> random_point(const casefile::RegionSpec& region, double r,
                                 const std::function<bool(const Vec3&)>& inside,
                                 const Eigen::AlignedBox3d& bounds, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  switch (region.type) {
    case casefile::RegionType::box: {
      const Vec3 lo = region.box.min + Vec3::Constant(r), hi = region.box.max - Vec3::Constant(r);
      if ((hi.array() < lo.array()).any()) return std::nullopt;
      return Vec3(lo.x() + (hi.x() - lo.x()) * u01(rng), lo.y() + (hi.y() - lo.y()) * u01(rng),
                  lo.z() + (hi.z() - lo.z()) * u01(rng));
    }
    case casefile::RegionType::cylinder: {
      const Vec3 axis = region.axis.normalized();
      const auto [u, v] = frame_of(axis);
      const double reach = region.radius - r, span = region.height - 2.0 * r;
      if (reach < 0.0 || span < 0.0) return std::nullopt;
      const double rho = reach * std::sqrt(u01(rng)), phi = 2.0 * std::numbers::pi * u01(rng);
      return region.base + (r + span * u01(rng)) * axis + rho * std::cos(phi) * u +
             rho * std::sin(phi) * v;
    }
    case casefile::RegionType::inside: {
      Vec3 lo = bounds.min(), hi = bounds.max();
      if (region.clip) lo = lo.cwiseMax(region.clip->min), hi = hi.cwiseMin(region.clip->max);
      const Vec3 x(lo.x() + (hi.x() - lo.x()) * u01(rng), lo.y() + (hi.y() - lo.y()) * u01(rng),
                   lo.z() + (hi.z() - lo.z()) * u01(rng));
      if (!inside(x)) return Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
      return x;
    }
  }
  return std::nullopt;
}

}  // namespace

std::vector<Vec3> random_region_sites(const casefile::RegionSpec& region, double r,
                                      std::size_t count,
                                      const std::function<bool(const Vec3&)>& inside,
                                      const Eigen::AlignedBox3d& bounds, std::mt19937_64& rng) {
  const double gap = 2.02 * r;  // centre distance with 1 % play
  std::unordered_map<std::int64_t, std::vector<std::size_t>> grid;
  const auto cell_of = [&](const Vec3& x) {
    return (x / gap).array().floor().cast<std::int64_t>();
  };
  const auto key = [](std::int64_t i, std::int64_t j, std::int64_t k) {
    return (i * 73856093) ^ (j * 19349663) ^ (k * 83492791);
  };
  std::vector<Vec3> out;
  const std::size_t attempts = 1000 * count + 1000;
  for (std::size_t a = 0; a < attempts && out.size() < count; ++a) {
    const auto x = random_point(region, r, inside, bounds, rng);
    if (!x) break;
    if (!x->allFinite()) continue;
    const auto c = cell_of(*x);
    bool free = true;
    for (int i = -1; i <= 1 && free; ++i)
      for (int j = -1; j <= 1 && free; ++j)
        for (int k = -1; k <= 1 && free; ++k) {
          const auto it = grid.find(key(c.x() + i, c.y() + j, c.z() + k));
          if (it == grid.end()) continue;
          for (std::size_t q : it->second) free = free && (out[q] - *x).norm() >= gap;
        }
    if (!free) continue;
    grid[key(c.x(), c.y(), c.z())].push_back(out.size());
    out.push_back(*x);
  }
  return out;
}

}  // namespace wetmix::app
