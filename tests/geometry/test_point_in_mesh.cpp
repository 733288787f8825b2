// contains(): inside/outside of closed meshes against the analytic solids.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/errors.hpp"
#include "geometry/mesh_generators.hpp"
#include "geometry/mesh_scene.hpp"

namespace wg = wetmix::geometry;
using Eigen::Vector3d;

TEST(PointInMesh, BoxWithEitherOrientation) {
  const Vector3d lower(-0.2, 0.1, 0.0), upper(0.3, 0.4, 0.25);
  const wg::MeshScene out(wg::make_box(lower, upper));
  const wg::MeshScene in(wg::make_box(lower, upper, wg::NormalDirection::Inward));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.5, 0.6);
  int inside_count = 0;
  for (int i = 0; i < 5000; ++i) {
    const Vector3d p(u(rng), u(rng), u(rng));
    const Eigen::AlignedBox3d box(lower, upper);
    const bool inside = box.contains(p);
    const double depth = std::min((p - lower).minCoeff(), (upper - p).minCoeff());
    if (std::abs(depth) < 1e-9) continue;  // on the surface itself
    inside_count += inside;
    ASSERT_EQ(out.contains(p), inside) << p.transpose();
    ASSERT_EQ(in.contains(p), inside) << p.transpose();
  }
  EXPECT_GT(inside_count, 100);  // the sample did probe the inside
}

TEST(PointInMesh, ClosedCylinderMatchesThePrism) {
  constexpr int facets = 64;
  constexpr double radius = 0.3;
  const wg::MeshScene cyl(wg::make_cylinder(radius, 0.0, 0.5, facets, true));
  const double apothem = radius * std::cos(M_PI / facets);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> xy(-0.35, 0.35), z(-0.1, 0.6);
  for (int i = 0; i < 5000; ++i) {
    const Vector3d p(xy(rng), xy(rng), z(rng));
    // Inside a regular prism: below the apothem along every facet normal.
    double margin = std::min(p.z(), 0.5 - p.z());
    for (int k = 0; k < facets; ++k) {
      const double a = 2 * M_PI * (k + 0.5) / facets;
      margin = std::min(margin, apothem - (p.x() * std::cos(a) + p.y() * std::sin(a)));
    }
    if (std::abs(margin) < 1e-9) continue;
    ASSERT_EQ(cyl.contains(p), margin > 0) << p.transpose();
  }
}

TEST(PointInMesh, OpenMeshHasNoVolume) {
  const wg::MeshScene open(wg::make_cylinder(0.3, 0.0, 0.5, 16, false));
  EXPECT_FALSE(open.has_volume());
  EXPECT_THROW((void)open.contains(Vector3d::Zero()), wg::MeshError);
}

TEST(PointInMesh, BoundsAreTheVertexBox) {
  const wg::MeshScene cyl(wg::make_cylinder(0.3, -0.1, 0.5, 4, true));
  EXPECT_NEAR((cyl.bounds().min() - Vector3d(-0.3, -0.3, -0.1)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((cyl.bounds().max() - Vector3d(0.3, 0.3, 0.5)).norm(), 0.0, 1e-15);
}

TEST(PointInMesh, SceneRejectsAMeshWithoutAdjacency) {
  wg::TriangleMesh raw;
  raw.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  raw.triangles = {{0, 1, 2}};
  EXPECT_THROW(wg::MeshScene{raw}, wg::MeshError);
  EXPECT_THROW(wg::MeshScene(wg::make_box({0, 0, 0}, {1, 1, 1}), 90.0), wg::MeshError);
}
