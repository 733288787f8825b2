// Invariants of the query against brute force over all triangles: the deepest
// contact is the mesh's true closest point, every contact lies on its triangle,
// nothing beyond the search radius is reported.
#include <gtest/gtest.h>

#include <random>

#include "geometry/closest_point.hpp"
#include "geometry/mesh_generators.hpp"
#include "geometry/mesh_scene.hpp"

namespace wg = wetmix::geometry;
using Eigen::Vector3d;

namespace {

double distance_to_triangle(const wg::TriangleMesh& m, uint32_t t, const Vector3d& c) {
  const auto& tri = m.triangles[t];
  const auto tp =
      wg::closest_point_on_triangle(c, m.vertices[tri[0]], m.vertices[tri[1]], m.vertices[tri[2]]);
  return (c - tp.point).norm();
}

void check_against_brute_force(const wg::MeshScene& scene, const Eigen::AlignedBox3d& region,
                               double radius, int samples) {
  const wg::TriangleMesh& m = scene.mesh();
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<wg::SurfaceContact> cs;
  int touching = 0;
  for (int i = 0; i < samples; ++i) {
    const Vector3d s(u(rng), u(rng), u(rng));
    const Vector3d c = region.min() + s.cwiseProduct(region.sizes());
    double nearest = INFINITY;
    for (uint32_t t = 0; t < m.triangles.size(); ++t) {
      nearest = std::min(nearest, distance_to_triangle(m, t, c));
    }
    scene.query(c, radius, cs);
    ASSERT_EQ(cs.empty(), nearest > radius) << c.transpose();
    if (cs.empty()) continue;
    ++touching;
    double deepest = INFINITY;
    for (const auto& contact : cs) {
      deepest = std::min(deepest, contact.distance);
      EXPECT_LE(contact.distance, radius);
      EXPECT_NEAR(contact.distance, distance_to_triangle(m, contact.triangle, c), 1e-12);
      EXPECT_NEAR((c - contact.point).norm(), contact.distance, 1e-12);
      EXPECT_NEAR(contact.normal.norm(), 1.0, 1e-12);
      if (contact.distance > 1e-9) {
        EXPECT_NEAR((contact.normal - (c - contact.point).normalized()).norm(), 0.0, 1e-9);
      }
    }
    EXPECT_NEAR(deepest, nearest, 1e-12) << c.transpose();
  }
  EXPECT_GT(touching, samples / 10);  // the sample did reach the surface
}

}  // namespace

TEST(ContactInvariants, ClosedDrumAgainstBruteForce) {
  const wg::MeshScene drum(wg::make_cylinder(0.3, 0.0, 0.5, 64, true, wg::NormalDirection::Inward));
  check_against_brute_force(
      drum, Eigen::AlignedBox3d(Vector3d(-0.32, -0.32, -0.02), Vector3d(0.32, 0.32, 0.52)), 0.03,
      3000);
}

TEST(ContactInvariants, BoxAgainstBruteForce) {
  const wg::MeshScene box(wg::make_box({0, 0, 0}, {1, 0.5, 0.25}));
  check_against_brute_force(
      box, Eigen::AlignedBox3d(Vector3d(-0.1, -0.1, -0.1), Vector3d(1.1, 0.6, 0.35)), 0.08, 3000);
}

TEST(ContactInvariants, IrregularPlanarTriangulationGivesOneContact) {
  // A 40 x 40 grid whose interior vertices are moved in the plane by up to 0.3 cells.
  auto grid = wg::make_rectangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 40, 40);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> jitter(-0.3 / 40, 0.3 / 40);
  for (auto& p : grid.vertices) {
    if (p.x() > 1e-9 && p.x() < 1 - 1e-9 && p.y() > 1e-9 && p.y() < 1 - 1e-9) {
      p += Vector3d(jitter(rng), jitter(rng), 0);
    }
  }
  const wg::MeshScene scene(wg::make_mesh(grid.vertices, grid.triangles));
  std::uniform_real_distribution<double> xy(0.1, 0.9), h(0.0005, 0.02);
  std::vector<wg::SurfaceContact> cs;
  for (int i = 0; i < 3000; ++i) {
    const Vector3d c(xy(rng), xy(rng), h(rng));
    scene.query(c, 0.025, cs);
    ASSERT_EQ(cs.size(), 1u) << c.transpose();
    EXPECT_NEAR(cs[0].distance, c.z(), 1e-12);
    EXPECT_NEAR((cs[0].normal - Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  }
}
