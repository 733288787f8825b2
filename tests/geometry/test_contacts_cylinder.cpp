// A 64-facet cylinder (5.6 degrees per facet) is one smooth surface: a sphere
// inside (drum) or outside (shaft) gets one contact, at the polygon distance.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/mesh_generators.hpp"
#include "geometry/mesh_scene.hpp"

namespace wg = wetmix::geometry;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

constexpr double kRadius = 0.3;
constexpr int kFacets = 64;

// Distance in the xy plane from q to the polygon with corners on the circle:
// the minimum over its sides of the point-to-segment distance.
double polygon_distance(const Vector2d& q) {
  double best = INFINITY;
  for (int k = 0; k < kFacets; ++k) {
    const double a0 = 2 * M_PI * k / kFacets, a1 = 2 * M_PI * (k + 1) / kFacets;
    const Vector2d p0 = kRadius * Vector2d(std::cos(a0), std::sin(a0));
    const Vector2d p1 = kRadius * Vector2d(std::cos(a1), std::sin(a1));
    const double s = std::clamp((q - p0).dot(p1 - p0) / (p1 - p0).squaredNorm(), 0.0, 1.0);
    best = std::min(best, (q - (p0 + s * (p1 - p0))).norm());
  }
  return best;
}

void check_one_contact(const wg::MeshScene& scene, double rho_min, double rho_max,
                       double radial_sign) {
  const double facet_angle = 2 * M_PI / kFacets;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> rho(rho_min, rho_max), phi(0, 2 * M_PI), z(0.1, 0.4);
  std::vector<wg::SurfaceContact> cs;
  for (int i = 0; i < 3000; ++i) {
    const double r = rho(rng), a = phi(rng);
    const Vector3d c(r * std::cos(a), r * std::sin(a), z(rng));
    scene.query(c, 0.008, cs);
    ASSERT_EQ(cs.size(), 1u) << "rho " << r << " phi " << a;
    EXPECT_NEAR(cs[0].distance, polygon_distance(c.head<2>()), 1e-12);
    const Vector3d radial = radial_sign * Vector3d(std::cos(a), std::sin(a), 0);
    EXPECT_LE(std::acos(std::min(1.0, cs[0].normal.dot(radial))), facet_angle);
    EXPECT_NEAR(cs[0].normal.z(), 0.0, 1e-12);
  }
}

}  // namespace

TEST(CylinderContact, InsideTheDrumOneContactAtTheFacetDistance) {
  const wg::MeshScene drum(
      wg::make_cylinder(kRadius, 0.0, 0.5, kFacets, false, wg::NormalDirection::Inward));
  const double apothem = kRadius * std::cos(M_PI / kFacets);
  check_one_contact(drum, apothem - 0.007, apothem - 0.0005, -1.0);
}

TEST(CylinderContact, OutsideTheShaftOneContactAtThePolygonDistance) {
  const wg::MeshScene shaft(wg::make_cylinder(kRadius, 0.0, 0.5, kFacets, false));
  check_one_contact(shaft, kRadius + 0.0005, kRadius + 0.007, 1.0);
}

TEST(CylinderContact, DrumFloorCornerIsTwoSurfaces) {
  // Closed drum: the side and the end cap meet at 90 degrees.
  const wg::MeshScene drum(
      wg::make_cylinder(kRadius, 0.0, 0.5, kFacets, true, wg::NormalDirection::Inward));
  const Vector3d c(0.295, 0.0, 0.004);  // side about 4.6 mm away
  std::vector<wg::SurfaceContact> cs;
  drum.query(c, 0.008, cs);
  ASSERT_EQ(cs.size(), 2u);
  const auto& cap = cs[0].normal.z() > 0.5 ? cs[0] : cs[1];
  const auto& side = cs[0].normal.z() > 0.5 ? cs[1] : cs[0];
  EXPECT_NEAR(cap.distance, 0.004, 1e-12);
  EXPECT_NEAR((cap.normal - Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(side.distance, polygon_distance(c.head<2>()), 1e-12);
}
