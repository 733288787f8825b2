// Corners and edges of a box: one contact per wall inside a concave corner,
// one edge or vertex contact outside a convex one.
#include <gtest/gtest.h>

#include <algorithm>

#include "geometry/mesh_generators.hpp"
#include "geometry/mesh_scene.hpp"

namespace wg = wetmix::geometry;
using Eigen::Vector3d;

namespace {

constexpr double kExact = 1e-12;

std::vector<wg::SurfaceContact> contacts_at(const wg::MeshScene& scene, const Vector3d& c,
                                            double radius) {
  std::vector<wg::SurfaceContact> out;
  scene.query(c, radius, out);
  return out;
}

// The contact whose normal is closest to `normal`; fails the test if none is within 1e-12.
const wg::SurfaceContact* find_normal(const std::vector<wg::SurfaceContact>& cs,
                                      const Vector3d& normal) {
  for (const auto& c : cs) {
    if ((c.normal - normal).norm() < kExact) return &c;
  }
  ADD_FAILURE() << "no contact with normal " << normal.transpose();
  return nullptr;
}

const wg::MeshScene& container() {  // unit cube seen from inside (inward normals)
  static const wg::MeshScene scene(wg::make_box({0, 0, 0}, {1, 1, 1}, wg::NormalDirection::Inward));
  return scene;
}

}  // namespace

TEST(BoxContact, ConcaveCornerOfTwoWallsGivesTwoContacts) {
  const Vector3d c(0.05, 0.03, 0.5);
  const auto cs = contacts_at(container(), c, 0.1);
  ASSERT_EQ(cs.size(), 2u);
  const auto* wall_x = find_normal(cs, Vector3d::UnitX());
  const auto* wall_y = find_normal(cs, Vector3d::UnitY());
  ASSERT_TRUE(wall_x && wall_y);
  EXPECT_NEAR(wall_x->distance, 0.05, kExact);
  EXPECT_NEAR(wall_y->distance, 0.03, kExact);
  EXPECT_EQ(wall_x->feature, wg::Feature::Face);
}

TEST(BoxContact, ConcaveCornerOfThreeWallsGivesThreeContacts) {
  for (const Vector3d& c :
       {Vector3d(0.05, 0.06, 0.07), Vector3d(0.95, 0.04, 0.97), Vector3d(0.02, 0.98, 0.02)}) {
    const auto cs = contacts_at(container(), c, 0.1);
    ASSERT_EQ(cs.size(), 3u) << c.transpose();
    for (int axis = 0; axis < 3; ++axis) {
      const bool low = c[axis] < 0.5;
      const Vector3d n = (low ? 1.0 : -1.0) * Vector3d::Unit(axis);
      const auto* contact = find_normal(cs, n);
      ASSERT_TRUE(contact);
      EXPECT_NEAR(contact->distance, low ? c[axis] : 1.0 - c[axis], kExact);
    }
  }
}

TEST(BoxContact, ConvexEdgeFromOutsideGivesOneEdgeContact) {
  const wg::MeshScene box(wg::make_box({0, 0, 0}, {1, 1, 1}));
  for (const Vector3d& c :
       {Vector3d(1.03, 0.5, 1.04), Vector3d(0.37, -0.02, 1.01), Vector3d(-0.001, 0.71, -0.03)}) {
    const auto cs = contacts_at(box, c, 0.1);
    ASSERT_EQ(cs.size(), 1u) << c.transpose();
    const Vector3d p = c.cwiseMax(Vector3d::Zero()).cwiseMin(Vector3d::Ones());  // clamp onto box
    EXPECT_EQ(cs[0].feature, wg::Feature::Edge);
    EXPECT_NEAR((cs[0].point - p).norm(), 0.0, kExact);
    EXPECT_NEAR(cs[0].distance, (c - p).norm(), kExact);
    EXPECT_NEAR((cs[0].normal - (c - p).normalized()).norm(), 0.0, kExact);
  }
}

TEST(BoxContact, ConvexVertexFromOutsideGivesOneVertexContact) {
  const wg::MeshScene box(wg::make_box({0, 0, 0}, {1, 1, 1}));
  const Vector3d c(1.02, 1.03, 1.04), corner(1, 1, 1);
  const auto cs = contacts_at(box, c, 0.1);
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_EQ(cs[0].feature, wg::Feature::Vertex);
  EXPECT_EQ(cs[0].point, corner);
  EXPECT_NEAR(cs[0].distance, (c - corner).norm(), kExact);
  EXPECT_NEAR((cs[0].normal - (c - corner).normalized()).norm(), 0.0, kExact);
}

TEST(BoxContact, OverAFaceNearAnEdgeOnlyTheFaceCounts) {
  // The side x = 1 is within reach (its closest point is the top edge), but
  // the top face holds a closer point: one face contact.
  const wg::MeshScene box(wg::make_box({0, 0, 0}, {1, 1, 1}));
  const auto cs = contacts_at(box, {0.93, 0.5, 1.03}, 0.1);
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_EQ(cs[0].feature, wg::Feature::Face);
  EXPECT_NEAR(cs[0].distance, 0.03, kExact);
  EXPECT_NEAR((cs[0].normal - Vector3d::UnitZ()).norm(), 0.0, kExact);
}

TEST(BoxContact, FlatAngleDecidesWhetherACreaseIsOneSurface) {
  // Two plates meeting at y = 0 with a concave crease of 10 degrees.
  const double tilt = 10.0 * M_PI / 180.0;
  const Vector3d up_slope(0, std::cos(tilt), std::sin(tilt));
  auto a = wg::make_rectangle({0, -1, 0}, {1, 0, 0}, {0, 1, 0}, 1, 1);
  auto b = wg::make_rectangle({0, 0, 0}, {1, 0, 0}, up_slope, 1, 1);
  std::vector<Vector3d> v = a.vertices;
  std::vector<wg::Triangle> t = a.triangles;
  for (auto tri : b.triangles) {
    for (auto& k : tri) k += static_cast<uint32_t>(a.vertices.size());
    t.push_back(tri);
  }
  v.insert(v.end(), b.vertices.begin(), b.vertices.end());
  const wg::TriangleMesh crease = wg::make_mesh(v, t);
  EXPECT_EQ(crease.vertices.size(), 6u);  // welded along the crease
  const Vector3d c(0.5, -0.001, 0.02);    // projects inside both plates
  EXPECT_EQ(contacts_at(wg::MeshScene(crease, 15.0), c, 0.05).size(), 1u);
  const auto sharp = contacts_at(wg::MeshScene(crease, 5.0), c, 0.05);
  ASSERT_EQ(sharp.size(), 2u);
  // One surface keeps the deeper of the two face contacts.
  const double to_slope =
      (c - Vector3d(0.5, 0, 0)).dot(Vector3d(0, -std::sin(tilt), std::cos(tilt)));
  const auto smooth = contacts_at(wg::MeshScene(crease, 15.0), c, 0.05);
  EXPECT_NEAR(smooth[0].distance, std::min(c.z(), to_slope), kExact);
}

TEST(BladeContact, ZeroThicknessBladeOnAFloorSharesANonManifoldEdge) {
  // Floor [-1, 1] x [0, 1] at z = 0 with an edge line at x = 0; a blade in the
  // plane x = 0 standing on that line, 0.5 high. The foot edge has three triangles.
  auto floor = wg::make_rectangle({-1, 0, 0}, {2, 0, 0}, {0, 1, 0}, 2, 1);
  auto blade = wg::make_rectangle({0, 0, 0}, {0, 1, 0}, {0, 0, 0.5}, 1, 1);
  std::vector<Vector3d> v = floor.vertices;
  std::vector<wg::Triangle> t = floor.triangles;
  for (auto tri : blade.triangles) {
    for (auto& k : tri) k += static_cast<uint32_t>(floor.vertices.size());
    t.push_back(tri);
  }
  v.insert(v.end(), blade.vertices.begin(), blade.vertices.end());
  const wg::TriangleMesh mesh = wg::make_mesh(v, t);
  EXPECT_FALSE(mesh.is_manifold());
  const wg::MeshScene scene(mesh);
  for (double side : {1.0, -1.0}) {
    const auto cs = contacts_at(scene, {0.03 * side, 0.5, 0.04}, 0.1);
    ASSERT_EQ(cs.size(), 2u) << "side " << side;
    const auto* on_floor = find_normal(cs, Vector3d::UnitZ());
    const auto* on_blade = find_normal(cs, side * Vector3d::UnitX());
    ASSERT_TRUE(on_floor && on_blade);
    EXPECT_NEAR(on_floor->distance, 0.04, kExact);
    EXPECT_NEAR(on_blade->distance, 0.03, kExact);
  }
  const auto top = contacts_at(scene, {0.0, 0.5, 0.53}, 0.1);  // above the blade's free edge
  ASSERT_EQ(top.size(), 1u);
  EXPECT_EQ(top[0].feature, wg::Feature::Edge);
  EXPECT_NEAR(top[0].distance, 0.03, kExact);
}

TEST(BoxContact, CentreOfTheBoxReachesAllSixWalls) {
  // Each wall's closest point is its centre, on the diagonal seam of its two triangles.
  const auto cs = contacts_at(container(), {0.5, 0.5, 0.5}, 0.6);
  ASSERT_EQ(cs.size(), 6u);
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {1.0, -1.0}) {
      const auto* wall = find_normal(cs, sign * Vector3d::Unit(axis));
      ASSERT_TRUE(wall);
      EXPECT_NEAR(wall->distance, 0.5, kExact);
    }
  }
}
