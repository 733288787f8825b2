// A sphere above a flat tessellated surface has exactly one contact, with the
// plane's normal and distance, wherever it is over seams and shared vertices.
#include <gtest/gtest.h>

#include <random>

#include "geometry/mesh_generators.hpp"
#include "geometry/mesh_scene.hpp"

namespace wg = wetmix::geometry;
using Eigen::Vector3d;

namespace {

constexpr double kExact = 1e-12;

// Square plate [0, 1] x [0, 1] at z = 0 with n x n cells (2 n^2 triangles).
wg::MeshScene plate(int cells) {
  return wg::MeshScene(wg::make_rectangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, cells, cells));
}

void expect_single_plane_contact(const wg::MeshScene& scene, const Vector3d& c, double radius) {
  std::vector<wg::SurfaceContact> contacts;
  scene.query(c, radius, contacts);
  ASSERT_EQ(contacts.size(), 1u) << "centre " << c.transpose();
  EXPECT_NEAR(contacts[0].distance, c.z(), kExact);
  EXPECT_NEAR((contacts[0].normal - Vector3d::UnitZ()).norm(), 0.0, kExact);
  EXPECT_NEAR((contacts[0].point - Vector3d(c.x(), c.y(), 0)).norm(), 0.0, kExact);
}

void check_random_positions(int cells, double radius, int samples) {
  const wg::MeshScene scene = plate(cells);
  EXPECT_EQ(scene.mesh().triangles.size(), std::size_t(2 * cells * cells));
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> xy(0.1, 0.9), height(0.05 * radius, 0.95 * radius);
  for (int i = 0; i < samples; ++i) {
    expect_single_plane_contact(scene, {xy(rng), xy(rng), height(rng)}, radius);
  }
}

}  // namespace

TEST(PlaneContact, TwoTrianglesAnyPosition) {
  check_random_positions(1, 0.08, 500);
}

TEST(PlaneContact, TwoHundredTrianglesAnyPosition) {
  check_random_positions(10, 0.08, 500);
}

TEST(PlaneContact, TwentyThousandTrianglesAnyPosition) {
  // Cells of 1 cm under a 6 mm sphere with a 2 mm margin: about 10 triangles in reach.
  check_random_positions(100, 0.008, 2000);
}

TEST(PlaneContact, ExactlyOnSeamsAndVertices) {
  const wg::MeshScene scene = plate(10);
  for (double x : {0.3, 0.35, 0.5}) {
    for (double y : {0.3, 0.35, 0.6}) expect_single_plane_contact(scene, {x, y, 0.02}, 0.08);
  }
  // On a diagonal seam of cell (3, 3).
  expect_single_plane_contact(scene, {0.325, 0.325, 0.02}, 0.08);
}

TEST(PlaneContact, VertexSharedByEightTriangles) {
  const wg::MeshScene scene(wg::make_fan({0, 0, 0}, 0.1, 8));
  for (const Vector3d& c : {Vector3d(0, 0, 0.01), Vector3d(1e-4, 0, 0.01),
                            Vector3d(0.01, 0.01, 0.005), Vector3d(-0.02, 0.003, 0.012)}) {
    expect_single_plane_contact(scene, c, 0.05);
  }
  std::vector<wg::SurfaceContact> contacts;
  scene.query({0, 0, 0.01}, 0.05, contacts);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].feature, wg::Feature::Vertex);
}

TEST(PlaneContact, SphereBelowThePlateSeesTheOtherSide) {
  const wg::MeshScene scene = plate(4);
  std::vector<wg::SurfaceContact> contacts;
  scene.query({0.4, 0.6, -0.03}, 0.05, contacts);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_NEAR(contacts[0].distance, 0.03, kExact);
  EXPECT_NEAR((contacts[0].normal + Vector3d::UnitZ()).norm(), 0.0, kExact);
}

TEST(PlaneContact, RollingPathHasConstantDistanceAndNormal) {
  // A path crossing cell sides, diagonals and vertices of a 20 x 20 plate.
  const wg::MeshScene scene = plate(20);
  const double height = 0.004;
  std::vector<wg::SurfaceContact> contacts;
  for (int i = 0; i <= 4000; ++i) {
    const double s = i / 4000.0;
    const Vector3d c(0.2 + 0.6 * s, 0.25 + 0.5 * s * s, height);
    scene.query(c, 0.006, contacts);
    ASSERT_EQ(contacts.size(), 1u) << "step " << i;
    ASSERT_NEAR(contacts[0].distance, height, kExact) << "step " << i;
    ASSERT_NEAR((contacts[0].normal - Vector3d::UnitZ()).norm(), 0.0, kExact) << "step " << i;
  }
}

TEST(PlaneContact, NothingOutOfReachAndRimContactBesideThePlate) {
  const wg::MeshScene scene = plate(5);
  std::vector<wg::SurfaceContact> contacts;
  scene.query({0.5, 0.5, 0.2}, 0.1, contacts);
  EXPECT_TRUE(contacts.empty());
  // Beside the rim x = 1, level with the plate: the rim edge at distance 0.03.
  scene.query({1.03, 0.5, 0.0}, 0.05, contacts);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].feature, wg::Feature::Edge);
  EXPECT_NEAR(contacts[0].distance, 0.03, kExact);
  EXPECT_NEAR((contacts[0].normal - Vector3d::UnitX()).norm(), 0.0, kExact);
}

TEST(PlaneContact, NonConformingSeamStillGivesOneContact) {
  // Left half: two triangles with the seam x = 0.5 as one edge. Right half: four
  // triangles with a vertex at (0.5, 0.5) on that edge (a T-junction), so the
  // halves share no edge and only the corner vertices are welded.
  const std::vector<Vector3d> v{{0, 0, 0},     {0.5, 0, 0}, {0.5, 1, 0}, {0, 1, 0},
                                {0.5, 0.5, 0}, {1, 0, 0},   {1, 1, 0}};
  const std::vector<wg::Triangle> t{{0, 1, 2}, {0, 2, 3}, {1, 5, 4},
                                    {5, 6, 4}, {6, 2, 4}, {1, 4, 2}};
  const auto mesh = wg::make_mesh(v, t);
  ASSERT_EQ(mesh.triangles.size(), 5u);  // {1, 4, 2} is collinear and dropped
  const wg::MeshScene scene(mesh);
  for (const Vector3d& c :
       {Vector3d(0.45, 0.3, 0.02), Vector3d(0.55, 0.3, 0.02), Vector3d(0.5, 0.3, 0.02),
        Vector3d(0.5, 0.5, 0.02), Vector3d(0.49, 0.52, 0.01)}) {
    expect_single_plane_contact(scene, c, 0.1);
  }
}
