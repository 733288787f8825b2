// triangles_near + query_among against query(): a centre that moved less than
// the extra reach since its triangles were gathered gets exactly the contacts a
// fresh Embree query gives, bit for bit (MeshWall's per-particle cache).
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

#include "geometry/closest_point.hpp"
#include "geometry/mesh_generators.hpp"
#include "geometry/mesh_scene.hpp"

namespace wg = wetmix::geometry;
using Eigen::Vector3d;

namespace {

void expect_same(const std::vector<wg::SurfaceContact>& a,
                 const std::vector<wg::SurfaceContact>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].point, b[k].point);
    EXPECT_EQ(a[k].normal, b[k].normal);
    EXPECT_EQ(a[k].distance, b[k].distance);
    EXPECT_EQ(a[k].triangle, b[k].triangle);
    EXPECT_EQ(a[k].feature, b[k].feature);
  }
}

// Centres in `region`, each moved by up to `skin` after gathering with reach
// search + skin: the cached answer equals query() at the moved centre.
void check_cache(const wg::MeshScene& scene, const Eigen::AlignedBox3d& region, double search,
                 double skin, int samples) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0), signed_unit(-1.0, 1.0);
  std::vector<uint32_t> near;
  std::vector<wg::SurfaceContact> fresh, cached;
  int touching = 0;
  for (int i = 0; i < samples; ++i) {
    const Vector3d c0 =
        region.min() + Vector3d(u(rng), u(rng), u(rng)).cwiseProduct(region.sizes());
    scene.triangles_near(c0, search + skin, near);
    Vector3d step(signed_unit(rng), signed_unit(rng), signed_unit(rng));
    const Vector3d c = c0 + skin * u(rng) * step.normalized();
    scene.query(c, search, fresh);
    scene.query_among(c, search, near.data(), near.size(), cached, nullptr);
    expect_same(fresh, cached);
    touching += !fresh.empty();
  }
  EXPECT_GT(touching, samples / 10);  // the samples do reach the surface
}

}  // namespace

TEST(TriangleCache, GatheredTrianglesAreEachWithinReachOnce) {
  const wg::MeshScene scene(wg::make_cylinder(0.1, 0.0, 0.2, 48, true));
  std::vector<uint32_t> near;
  const Vector3d c(0.095, 0.0, 0.1);
  scene.triangles_near(c, 0.01, near);
  ASSERT_FALSE(near.empty());
  const auto& m = scene.mesh();
  for (std::size_t k = 0; k < near.size(); ++k) {
    if (k > 0) {
      EXPECT_LT(near[k - 1], near[k]);
    }
    const auto& t = m.triangles[near[k]];
    const auto tp =
        wg::closest_point_on_triangle(c, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]);
    EXPECT_LE((c - tp.point).norm(), 0.01 + 1e-12);
  }
  // Brute force: no triangle within the reach is missing.
  std::size_t within = 0;
  for (uint32_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tri = m.triangles[t];
    const auto tp = wg::closest_point_on_triangle(c, m.vertices[tri[0]], m.vertices[tri[1]],
                                                  m.vertices[tri[2]]);
    within += (c - tp.point).norm() <= 0.01;
  }
  EXPECT_EQ(near.size(), within);
}

TEST(TriangleCache, CylinderBoreAndCapsAsFreshQueries) {
  const wg::MeshScene scene(wg::make_cylinder(0.1, 0.0, 0.2, 64, true, wg::NormalDirection::Inward),
                            10.0);
  check_cache(scene, Eigen::AlignedBox3d(Vector3d(-0.1, -0.1, -0.01), Vector3d(0.1, 0.1, 0.21)),
              0.004, 0.0015, 4000);
}

TEST(TriangleCache, BoxEdgesAndCornersAsFreshQueries) {
  const wg::MeshScene scene(wg::make_box(Vector3d(0, 0, 0), Vector3d(0.06, 0.03, 0.006)));
  check_cache(scene,
              Eigen::AlignedBox3d(Vector3d(-0.01, -0.01, -0.01), Vector3d(0.07, 0.04, 0.016)),
              0.006, 0.0015, 4000);
}

// query_among's `nearest` against the distance to the nearest listed triangle, by
// brute force over closest_point_on_triangle: MeshWall reuses it as a bound, so it
// must never exceed the true distance beyond round-off; it is that distance when a
// triangle is within the search, and above the search when none is (else the bound
// would never clear a grain).
TEST(TriangleCache, QueryAmongReportsTheNearestListedTriangle) {
  const wg::MeshScene scene(wg::make_box(Vector3d(0, 0, 0), Vector3d(0.06, 0.03, 0.006)));
  const auto& m = scene.mesh();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.01, 0.07);
  std::vector<uint32_t> near;
  std::vector<wg::SurfaceContact> contacts;
  int touching = 0, separated = 0, bounded_below = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vector3d c(u(rng), 0.5 * u(rng), 0.25 * u(rng));
    scene.triangles_near(c, 0.02, near);
    double nearest = -1.0;
    scene.query_among(c, 0.004, near.data(), near.size(), contacts, &nearest);
    double brute = std::numeric_limits<double>::infinity();
    for (uint32_t t : near) {
      const auto& tri = m.triangles[t];
      const auto tp = wg::closest_point_on_triangle(c, m.vertices[tri[0]], m.vertices[tri[1]],
                                                    m.vertices[tri[2]]);
      brute = std::min(brute, (c - tp.point).norm());
    }
    if (near.empty()) {
      EXPECT_EQ(nearest, std::numeric_limits<double>::infinity());
      continue;
    }
    EXPECT_LE(nearest, brute + 1e-15);
    for (const auto& k : contacts) EXPECT_GE(k.distance, nearest);
    EXPECT_EQ(!contacts.empty(), nearest <= 0.004);
    if (!contacts.empty()) {
      EXPECT_NEAR(nearest, brute, 1e-15);
    }
    bounded_below += contacts.empty() && nearest < brute - 1e-12;
    touching += !contacts.empty();
    separated += contacts.empty();
  }
  EXPECT_GT(touching, 100);  // both kinds of centre occur
  EXPECT_GT(separated, 100);
  EXPECT_GT(bounded_below, 100);  // the plane's distance stood in for a far triangle's
}
