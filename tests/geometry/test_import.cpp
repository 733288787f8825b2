// load_mesh through assimp: round trip over four formats, units, transform, errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "geometry/errors.hpp"
#include "geometry/mesh_export.hpp"
#include "geometry/mesh_generators.hpp"
#include "geometry/mesh_import.hpp"
#include "geometry/mesh_scene.hpp"

namespace wg = wetmix::geometry;
namespace fs = std::filesystem;
using Eigen::Vector3d;

namespace {

fs::path scratch_dir() {
  const fs::path dir = fs::path(WETMIX_BINARY_DIR) / "tests" / "geometry" / "scratch";
  fs::create_directories(dir);
  return dir;
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

// Triangles as sorted triples of vertex coordinates: comparable across vertex numberings.
using CornerSet = std::array<std::array<double, 3>, 3>;
std::vector<CornerSet> corner_sets(const wg::TriangleMesh& m) {
  std::vector<CornerSet> sets;
  for (const auto& t : m.triangles) {
    CornerSet s;
    for (int k = 0; k < 3; ++k) {
      const Vector3d& p = m.vertices[t[k]];
      s[k] = {p.x(), p.y(), p.z()};
    }
    std::rotate(s.begin(), std::min_element(s.begin(), s.end()), s.end());  // keeps orientation
    sets.push_back(s);
  }
  std::sort(sets.begin(), sets.end());
  return sets;
}

std::vector<std::array<double, 3>> sorted_vertices(const wg::TriangleMesh& m) {
  std::vector<std::array<double, 3>> xyz;
  for (const Vector3d& p : m.vertices) xyz.push_back({p.x(), p.y(), p.z()});
  std::sort(xyz.begin(), xyz.end());
  return xyz;
}

// A closed cylinder whose coordinates are exact floats (binary STL stores float32).
wg::TriangleMesh float_exact_cylinder() {
  wg::TriangleMesh m = wg::make_cylinder(0.25, 0.0, 0.5, 12, true);
  for (auto& p : m.vertices) p = p.cast<float>().cast<double>();
  return wg::make_mesh(m.vertices, m.triangles);
}

}  // namespace

TEST(MeshImport, RoundTripThroughFourFormatsGivesTheSameMesh) {
  const wg::TriangleMesh original = float_exact_cylinder();
  const fs::path dir = scratch_dir();
  const std::vector<fs::path> files{dir / "rt_ascii.stl", dir / "rt_binary.stl", dir / "rt.obj",
                                    dir / "rt.ply"};
  wg::write_stl_ascii(original, files[0]);
  wg::write_stl_binary(original, files[1]);
  wg::write_obj(original, files[2]);
  wg::write_ply_ascii(original, files[3]);
  const wg::MeshScene reference(original);
  const std::vector<Vector3d> probes{{0.2, 0.0, 0.25}, {0.0, 0.3, 0.5}, {0.26, 0.01, -0.02}};
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    std::vector<std::string> warnings;
    const wg::TriangleMesh loaded = wg::load_mesh(file, {}, &warnings);
    EXPECT_TRUE(warnings.empty());
    EXPECT_EQ(sorted_vertices(loaded), sorted_vertices(original));
    EXPECT_EQ(corner_sets(loaded), corner_sets(original));
    EXPECT_TRUE(loaded.is_closed());
    const wg::MeshScene scene(loaded);
    for (const Vector3d& c : probes) {
      std::vector<wg::SurfaceContact> got, expected;
      scene.query(c, 0.1, got);
      reference.query(c, 0.1, expected);
      ASSERT_EQ(got.size(), expected.size());
      for (std::size_t i = 0; i < got.size(); ++i) {
        EXPECT_EQ(got[i].distance, expected[i].distance);
        EXPECT_EQ(got[i].point, expected[i].point);
        EXPECT_EQ(got[i].normal, expected[i].normal);
        EXPECT_EQ(got[i].feature, expected[i].feature);
      }
    }
  }
}

TEST(MeshImport, UnitsScaleToMetres) {
  const fs::path file = scratch_dir() / "units.obj";
  write_text(file, "v 0 0 0\nv 10 0 0\nv 0 20 0\nf 1 2 3\n");
  const std::vector<std::pair<std::string, double>> units{
      {"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}, {"in", 0.0254}};
  for (const auto& [unit, scale] : units) {
    const wg::TriangleMesh m = wg::load_mesh(file, {.unit = unit});
    EXPECT_NEAR(m.bounds().max().x(), 10 * scale, 1e-15) << unit;
    EXPECT_NEAR(m.bounds().max().y(), 20 * scale, 1e-15) << unit;
  }
  EXPECT_THROW(wg::load_mesh(file, {.unit = "furlong"}), wg::MeshError);
}

TEST(MeshImport, TransformAppliesAfterUnitScaling) {
  const fs::path file = scratch_dir() / "transform.obj";
  write_text(file, "v 0 0 0\nv 1000 0 0\nv 0 1000 0\nf 1 2 3\n");
  wg::ImportOptions options;
  options.unit = "mm";
  options.transform =
      Eigen::Translation3d(0, 0, 2) * Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitX());
  const wg::TriangleMesh m = wg::load_mesh(file, options);
  // (0, 1 m, 0) rotated 90 deg about x is (0, 0, 1), then lifted by 2.
  const Vector3d top = m.bounds().max();
  EXPECT_NEAR(top.x(), 1.0, 1e-12);
  EXPECT_NEAR(top.z(), 3.0, 1e-12);
  EXPECT_NEAR(m.face_normals[0].dot(Vector3d(0, -1, 0)), 1.0, 1e-12);

  // Mirroring x maps the normal +z to +z; without re-winding it would flip to -z.
  options.transform = Eigen::Scaling(Vector3d(-1, 1, 1));
  const wg::TriangleMesh mirrored = wg::load_mesh(file, options);
  EXPECT_NEAR(mirrored.face_normals[0].z(), 1.0, 1e-12);
}

TEST(MeshImport, DegenerateTrianglesAreDroppedWithAWarning) {
  const fs::path file = scratch_dir() / "degenerate.obj";
  write_text(file, "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nf 1 2 3\nf 1 2 4\n");
  std::vector<std::string> warnings;
  const wg::TriangleMesh m = wg::load_mesh(file, {}, &warnings);
  EXPECT_EQ(m.triangles.size(), 1u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("degenerate"), std::string::npos);
  EXPECT_NE(warnings[0].find(file.string()), std::string::npos);
}

TEST(MeshImport, BadFilesThrowMeshErrorWithThePath) {
  const fs::path dir = scratch_dir();
  const fs::path missing = dir / "does_not_exist.stl";
  const fs::path empty = dir / "empty.stl";
  write_text(empty, "solid nothing\nendsolid nothing\n");
  const fs::path garbage = dir / "garbage.ply";
  write_text(garbage, "this is not a mesh\n");
  const fs::path points = dir / "points.obj";
  write_text(points, "v 0 0 0\nv 1 0 0\n");
  const fs::path nan = dir / "nan.obj";
  write_text(nan, "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
  for (const fs::path& file : {missing, empty, garbage, points, nan}) {
    try {
      wg::load_mesh(file);
      ADD_FAILURE() << "no MeshError for " << file;
    } catch (const wg::MeshError& e) {
      EXPECT_EQ(e.file, file.string());
      EXPECT_FALSE(e.problem.empty());
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
  }
}

TEST(MeshImport, SeveralObjectsAndQuadsBecomeOneTriangleMesh) {
  // Two OBJ objects, the second a quad: assimp triangulates it, load_mesh
  // appends both meshes and welds the shared corners (1,0,0) and (0,1,0).
  const fs::path file = scratch_dir() / "two_objects.obj";
  write_text(file,
             "o first\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"
             "o second\nv 1 0 0\nv 2 0 0\nv 2 1 0\nv 0 1 0\nf 4 5 6 7\n");
  const wg::TriangleMesh m = wg::load_mesh(file);
  EXPECT_EQ(m.triangles.size(), 3u);
  EXPECT_EQ(m.vertices.size(), 5u);
  EXPECT_TRUE(m.is_manifold());
  EXPECT_TRUE(m.is_consistently_oriented());
}
