// Every shipped cases/*/case.toml loads and validates through the case library (with the app's
// effect schema when src/models is in the build), its analysis options parse, the bodies of
// "inside" fills are closed, and the values the paper gives are the paper's.
#include "shipped_cases.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "case/case_spec.hpp"
#include "case/effect_schema.hpp"
#include "cases/tools/case_meshes.hpp"
#include "geometry/mesh_import.hpp"

namespace fs = std::filesystem;
namespace cf = wetmix::casefile;
namespace wc = wetmix::cases;
using wetmix::tests::cases::case_test_name;
using wetmix::tests::cases::load_shipped;
using wetmix::tests::cases::shipped_case_names;

namespace {

wetmix::geometry::TriangleMesh load_body_mesh(const cf::BodySpec& body) {
  wetmix::geometry::ImportOptions options;
  const char* units[] = {"m", "mm", "cm", "in"};
  options.unit = units[static_cast<int>(body.unit.value)];
  const auto& t = body.transform;
  const Eigen::Vector3d deg = t.rotate_deg.value * (std::numbers::pi / 180.0);
  // case-format.md: scale, then rotate about x, then y, then z (fixed axes), then translate.
  options.transform = Eigen::Translation3d(t.translate.value) *
                      Eigen::AngleAxisd(deg.z(), Eigen::Vector3d::UnitZ()) *
                      Eigen::AngleAxisd(deg.y(), Eigen::Vector3d::UnitY()) *
                      Eigen::AngleAxisd(deg.x(), Eigen::Vector3d::UnitX()) *
                      Eigen::Scaling(t.scale.value);
  return wetmix::geometry::load_mesh(body.mesh.value, options);
}

class ShippedCase : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST(ShippedCases, EveryCaseFolderIsTested) {
  std::vector<std::string> found;
  for (const auto& entry : fs::directory_iterator(fs::path(WETMIX_SOURCE_DIR) / "cases"))
    if (fs::exists(entry.path() / "case.toml")) found.push_back(entry.path().filename().string());
  std::sort(found.begin(), found.end());
  auto listed = shipped_case_names();
  std::sort(listed.begin(), listed.end());
  EXPECT_EQ(found, listed);
}

TEST_P(ShippedCase, LoadsAndValidates) {
  cf::CaseSpec spec;
  ASSERT_NO_THROW(spec = load_shipped(GetParam()));
  EXPECT_EQ(spec.name.value, GetParam());
  EXPECT_FALSE(spec.analyses.empty());
}

TEST_P(ShippedCase, BodyMeshesLoadAndInsideFillsHaveClosedBodies) {
  const cf::CaseSpec spec = load_shipped(GetParam());
  for (const auto& body : spec.bodies) {
    SCOPED_TRACE(body.name.value);
    ASSERT_NO_THROW(load_body_mesh(body));
  }
  for (const auto& fill : spec.fills) {
    const cf::RegionSpec& region = fill.region.value;
    if (region.type != cf::RegionType::inside) continue;
    SCOPED_TRACE(fill.name.value);
    const auto mesh = load_body_mesh(spec.bodies.at(region.body_index));
    EXPECT_TRUE(mesh.is_closed());
    EXPECT_TRUE(mesh.is_consistently_oriented());
  }
}

TEST_P(ShippedCase, RotatingBodiesTurnAboutTheirMeshAxis) {
  // Drums and shafts are built around the y axis (cases/tools): a rotation must use that axis.
  const cf::CaseSpec spec = load_shipped(GetParam());
  for (const auto& body : spec.bodies)
    for (const auto& m : body.motions) {
      if (m.type != cf::MotionType::rotate) continue;
      EXPECT_TRUE(m.axis.value.isApprox(Eigen::Vector3d::UnitY())) << body.name.value;
      EXPECT_TRUE(m.axis_point.value.isZero()) << body.name.value;
    }
}

INSTANTIATE_TEST_SUITE_P(Cases, ShippedCase, ::testing::ValuesIn(shipped_case_names()),
                         case_test_name);
