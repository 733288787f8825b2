// make_mesh: welding, cleaning, adjacency and the closed/manifold predicates.
#include <gtest/gtest.h>

#include "geometry/errors.hpp"
#include "geometry/mesh.hpp"
#include "geometry/mesh_generators.hpp"

namespace wg = wetmix::geometry;
using Eigen::Vector3d;

namespace {

// Two triangles of a unit square, each with its own copy of the shared corners.
wg::TriangleMesh unwelded_square(double jitter) {
  std::vector<Vector3d> v{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, jitter}, {1, 1, 0}, {0, 1, 0}};
  return wg::make_mesh(v, {{0, 1, 2}, {3, 4, 5}});
}

}  // namespace

TEST(MeshBuild, WeldsDuplicateVerticesWithinTolerance) {
  // sqrt(2) diagonal: 1e-9 is within the 1e-7 relative weld tolerance, 1e-3 is not.
  EXPECT_EQ(unwelded_square(1e-9).vertices.size(), 4u);
  EXPECT_EQ(unwelded_square(1e-3).vertices.size(), 5u);
  const wg::TriangleMesh m = unwelded_square(0.0);
  EXPECT_EQ(m.edges.size(), 5u);  // 4 sides + 1 diagonal
}

TEST(MeshBuild, DropsDegenerateAndDuplicateTrianglesWithWarnings) {
  std::vector<Vector3d> v{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}};
  std::vector<std::string> warnings;
  // triangle 1 repeats a corner, triangle 2 is collinear, triangle 3 repeats triangle 0 reversed
  const auto m = wg::make_mesh(v, {{0, 1, 2}, {0, 0, 2}, {0, 1, 3}, {0, 2, 1}}, &warnings, "t");
  EXPECT_EQ(m.triangles.size(), 1u);
  EXPECT_EQ(m.vertices.size(), 3u);  // vertex 3 is no longer used
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("2 degenerate"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find("1 duplicate"), std::string::npos) << warnings[1];
}

TEST(MeshBuild, RejectsBadInput) {
  const std::vector<Vector3d> v{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_THROW(wg::make_mesh(v, {{0, 1, 3}}), wg::MeshError);
  EXPECT_THROW(wg::make_mesh(v, {{0, 0, 1}}), wg::MeshError);  // nothing left
  std::vector<Vector3d> bad = v;
  bad[1].y() = std::numeric_limits<double>::quiet_NaN();
  try {
    wg::make_mesh(bad, {{0, 1, 2}}, nullptr, "label");
    FAIL() << "no throw";
  } catch (const wg::MeshError& e) {
    EXPECT_EQ(e.file, "label");
    EXPECT_NE(e.problem.find("non-finite"), std::string::npos);
  }
}

TEST(MeshBuild, NormalsFollowTheRightHandRule) {
  const auto m = wg::make_rectangle({0, 0, 0}, {2, 0, 0}, {0, 3, 0}, 4, 5);
  EXPECT_EQ(m.triangles.size(), 40u);
  for (const Vector3d& n : m.face_normals) EXPECT_EQ(n, Vector3d(0, 0, 1));
}

TEST(MeshBuild, ClosedAndManifoldPredicates) {
  const auto box = wg::make_box({0, 0, 0}, {1, 2, 3});
  EXPECT_TRUE(box.is_closed());
  EXPECT_TRUE(box.is_consistently_oriented());
  EXPECT_NEAR(box.signed_volume(), 6.0, 1e-12);
  const auto inward = wg::make_box({0, 0, 0}, {1, 2, 3}, wg::NormalDirection::Inward);
  EXPECT_NEAR(inward.signed_volume(), -6.0, 1e-12);

  const auto plate = wg::make_rectangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 3, 3);
  EXPECT_TRUE(plate.is_manifold());
  EXPECT_FALSE(plate.is_closed());
  EXPECT_FALSE(wg::make_cylinder(1, 0, 1, 16, false).is_closed());
  EXPECT_TRUE(wg::make_cylinder(1, 0, 1, 16, true).is_closed());

  // Three triangles on one edge: not manifold.
  std::vector<Vector3d> v{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  EXPECT_FALSE(wg::make_mesh(v, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}}).is_manifold());
  // Two triangles meeting only at a vertex (bow tie): not manifold.
  std::vector<Vector3d> w{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
  EXPECT_FALSE(wg::make_mesh(w, {{0, 1, 2}, {0, 3, 4}}).is_manifold());
  // A flipped triangle in a closed box: closed but not consistently oriented.
  auto flipped = box;
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  EXPECT_FALSE(flipped.is_consistently_oriented());
}

TEST(MeshBuild, AdjacencyCountsOfABox) {
  const auto box = wg::make_box({0, 0, 0}, {1, 1, 1});
  EXPECT_EQ(box.vertices.size(), 8u);
  EXPECT_EQ(box.edges.size(), 18u);  // Euler: E = V + F - 2 = 8 + 12 - 2
  for (std::size_t e = 0; e < box.edges.size(); ++e) EXPECT_EQ(box.edge_triangles.count(e), 2u);
  std::size_t corners = 0;
  for (std::size_t v = 0; v < 8; ++v) corners += box.vertex_triangles.count(v);
  EXPECT_EQ(corners, 36u);
}

TEST(MeshBuild, WeldsFarFromTheOrigin) {
  // Grid keys are relative to the bounding box, so large offsets weld the same way.
  const Vector3d far(3e7, -2e7, 1e7);
  std::vector<Vector3d> v{far,
                          far + Vector3d(1, 0, 0),
                          far + Vector3d(0, 1, 0),
                          far + Vector3d(1, 0, 0),
                          far + Vector3d(1, 1, 0),
                          far + Vector3d(0, 1, 0)};
  const auto m = wg::make_mesh(v, {{0, 1, 2}, {3, 4, 5}});
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_TRUE(m.is_manifold());
}
