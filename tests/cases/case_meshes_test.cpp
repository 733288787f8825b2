// The committed meshes of cases/ are what the generator makes, and they have
// the shapes their constants describe (closed where they must be, volumes of
// the polygon prisms, clearances for a pebble).
#include "cases/tools/case_meshes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>

#include "geometry/mesh_export.hpp"
#include "geometry/mesh_import.hpp"

namespace wc = wetmix::cases;
namespace fs = std::filesystem;
using wetmix::geometry::TriangleMesh;

namespace {

const fs::path kCasesDir = fs::path(WETMIX_SOURCE_DIR) / "cases";
constexpr double kPebbleDiameter = 0.012;  // paper §4

fs::path scratch_dir() {
  std::random_device device;
  const fs::path dir =
      fs::temp_directory_path() / ("wetmix_case_meshes_" + std::to_string(device()));
  fs::create_directories(dir);
  return dir;
}

// Area of a regular n-gon with corners on a circle of radius r.
double polygon_area(double r, int n) {
  return 0.5 * n * r * r * std::sin(2 * std::numbers::pi / n);
}
// Distance from the centre to the middle of a side of that polygon.
double apothem(double r, int n) {
  return r * std::cos(std::numbers::pi / n);
}

std::size_t boundary_edges(const TriangleMesh& mesh) {
  std::size_t open = 0;
  for (std::size_t e = 0; e < mesh.edges.size(); ++e) open += mesh.edge_triangles.count(e) == 1;
  return open;
}

}  // namespace

TEST(CaseMeshes, RegeneratedMeshesEqualCommittedFiles) {
  const fs::path dir = scratch_dir();
  for (const auto& item : wc::case_meshes()) {
    SCOPED_TRACE(item.relative_path.string());
    const fs::path fresh = dir / item.relative_path.filename();
    wetmix::geometry::write_stl_binary(item.mesh, fresh);
    const TriangleMesh a = wetmix::geometry::load_mesh(fresh);
    const TriangleMesh b = wetmix::geometry::load_mesh(kCasesDir / item.relative_path);
    ASSERT_EQ(a.triangles.size(), b.triangles.size());
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    EXPECT_EQ(a.triangles, b.triangles);
    double worst = 0.0;
    for (std::size_t i = 0; i < a.vertices.size(); ++i)
      worst = std::max(worst, (a.vertices[i] - b.vertices[i]).norm());
    EXPECT_LT(worst, 1e-7);  // float32 storage (~4e-8 m at 0.6 m) rounds alike on both sides
  }
  fs::remove_all(dir);
}

TEST(CaseMeshes, FilesStayWithinTheSizeBudget) {
  std::uintmax_t total = 0;
  for (const auto& item : wc::case_meshes()) {
    const auto size = fs::file_size(kCasesDir / item.relative_path);
    EXPECT_LT(size, 1'500'000u) << item.relative_path;
    total += size;
  }
  EXPECT_LT(total, 6'000'000u);
}

TEST(CaseMeshes, ReposeTubeIsAClosedShellOfTheAnnulusVolume) {
  const TriangleMesh tube =
      wc::annular_tube(wc::kReposeTubeInnerRadius, wc::kReposeTubeInnerRadius + wc::kReposeTubeWall,
                       wc::kReposeTubeHeight, wc::kReposeTubeFacets);
  EXPECT_TRUE(tube.is_closed());
  EXPECT_TRUE(tube.is_consistently_oriented());
  const int n = wc::kReposeTubeFacets;
  const double annulus = polygon_area(wc::kReposeTubeInnerRadius + wc::kReposeTubeWall, n) -
                         polygon_area(wc::kReposeTubeInnerRadius, n);
  EXPECT_NEAR(tube.signed_volume(), annulus * wc::kReposeTubeHeight, 1e-12);
  EXPECT_GE(n, 64);
  // The bore: 104 mm across (paper §3.2.1) to within 0.1 mm.
  EXPECT_NEAR(2 * apothem(wc::kReposeTubeInnerRadius, n), 0.104, 1e-4);
}

TEST(CaseMeshes, MixerDrumAndClosedDoorMakeAClosedPrism) {
  const auto shape = wc::mixer_drum_shape();
  const TriangleMesh drum = wc::drum(shape), door = wc::door_patch(shape);
  EXPECT_TRUE(drum.is_manifold());
  EXPECT_FALSE(drum.is_closed());
  // The opening's rim: 8 facet edges on each end, one axial edge on each side.
  EXPECT_EQ(boundary_edges(drum), 2u * wc::kMixerOpeningFacets + 2u);
  EXPECT_EQ(boundary_edges(door), 2u * wc::kMixerOpeningFacets + 2u);
  wc::MeshPieces both;
  both.add(drum);
  both.add(door);
  const TriangleMesh closed = both.build("drum+door");
  EXPECT_TRUE(closed.is_closed());
  EXPECT_TRUE(closed.is_consistently_oriented());
  EXPECT_NEAR(closed.signed_volume(),
              polygon_area(wc::kMixerDrumRadius, wc::kMixerDrumFacets) * wc::kMixerDrumLength,
              1e-12);
  // The opening is centred on the bottom: its middle lies at x = 0, z = -apothem.
  const Eigen::Vector3d centre = door.bounds().center();
  EXPECT_NEAR(centre.x(), 0.0, 1e-12);
  EXPECT_NEAR(centre.y(), 0.0, 1e-12);
  EXPECT_NEAR(door.bounds().min().z(), -wc::kMixerDrumRadius, 1e-12);
  // The hinge is a corner of the opening.
  const Eigen::Vector3d hinge = wc::door_hinge_point(shape);
  EXPECT_NEAR(hinge.x(), door.bounds().min().x(), 1e-12);
}

TEST(CaseMeshes, QuickstartDrumIsClosedWithThePrismVolume) {
  const TriangleMesh drum = wc::drum(wc::quickstart_drum_shape());
  EXPECT_TRUE(drum.is_closed());
  EXPECT_TRUE(drum.is_consistently_oriented());
  EXPECT_NEAR(drum.signed_volume(), polygon_area(wc::kQuickDrumRadius, 64) * wc::kQuickDrumLength,
              1e-12);
}

namespace {

// Every vertex of the arms and blades (those off the shaft's surface) keeps a pebble diameter
// from the drum's sides and end discs, so no pebble wedges between a blade and the drum.
void expect_pebble_clearance(const TriangleMesh& shaft, double shaft_radius, double drum_radius,
                             double drum_length) {
  int paddle_vertices = 0;
  for (const auto& v : shaft.vertices) {
    const double radial = std::hypot(v.x(), v.z());
    if (radial <= shaft_radius * 1.0001) continue;
    ++paddle_vertices;
    EXPECT_LT(radial + kPebbleDiameter, apothem(drum_radius, 64));
    EXPECT_LT(std::abs(v.y()) + kPebbleDiameter, 0.5 * drum_length);
  }
  EXPECT_GT(paddle_vertices, 0);
}

}  // namespace

TEST(CaseMeshes, PaddlesLeaveAPebbleOfClearance) {
  const auto mixer = wc::paddle_shaft(wc::mixer_shaft_shape());
  EXPECT_TRUE(mixer.is_closed());  // overlapping closed parts, each watertight
  expect_pebble_clearance(mixer, wc::kMixerShaftRadius, wc::kMixerDrumRadius, wc::kMixerDrumLength);
  const auto quick = wc::paddle_shaft(wc::quickstart_shaft_shape());
  expect_pebble_clearance(quick, wc::kQuickShaftRadius, wc::kQuickDrumRadius, wc::kQuickDrumLength);
}

TEST(CaseMeshes, SamplerHasTheCellsOfThePaper) {
  const TriangleMesh s = wc::sampler(wc::mixer_sampler_shape());
  const auto box = s.bounds();
  EXPECT_NEAR(box.sizes().x(), 0.612, 1e-12);  // paper §3.2.2: 612 mm × 610 mm, 20 cells
  EXPECT_NEAR(box.sizes().y(), 0.610, 1e-12);
  EXPECT_NEAR(box.center().x(), 0.0, 1e-12);  // centred under the opening
  EXPECT_NEAR(box.center().y(), 0.0, 1e-12);
  EXPECT_EQ(wc::kSamplerCellsX * wc::kSamplerCellsY, 20);
  // Floor: 2 triangles per cell; walls: (nx + 1) lines of ny panels and (ny + 1) of nx panels.
  const int nx = wc::kSamplerCellsX, ny = wc::kSamplerCellsY;
  EXPECT_EQ(s.triangles.size(), std::size_t(2 * nx * ny + 2 * (nx + 1) * ny + 2 * (ny + 1) * nx));
  // The floor lies below the drum's bottom by more than the swung door's reach.
  EXPECT_LT(box.max().z(), -wc::kMixerDrumRadius - 0.1);
}
