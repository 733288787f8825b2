// The shipped cases carry the paper's numbers: Table 5 materials, Table 6 contacts, the cylinder
// lift of §4 and the mixing schedule of §4.3; their fills lie inside their containers.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <string>

#include "case/case_spec.hpp"
#include "cases/tools/case_meshes.hpp"
#include "shipped_cases.hpp"

namespace cf = wetmix::casefile;
namespace wc = wetmix::cases;
using wetmix::tests::cases::case_test_name;
using wetmix::tests::cases::load_shipped;
using wetmix::tests::cases::shipped_case_names;

namespace {

struct Table5Row {
  double poisson, density, shear_modulus;
};
// Paper Table 5, "Properties of raw material".
const std::map<std::string, Table5Row> kTable5{
    {"pebble", {0.35, 2680, 8e9}}, {"sand", {0.25, 2500, 1e8}}, {"wall", {0.30, 7850, 1e10}}};

struct Table6Row {
  double restitution, static_friction, rolling_friction;
};
// Paper Table 6, "Contact parameters" (pairs named in sorted order).
const std::map<std::string, Table6Row> kTable6{{"pebble-pebble", {0.10, 0.20, 0.10}},
                                               {"sand-sand", {0.05, 0.32, 0.15}},
                                               {"pebble-wall", {0.10, 0.20, 0.18}},
                                               {"sand-wall", {0.05, 0.17, 0.10}}};

// The quickstart's softened stiffness (cases/quickstart/README.md): G divided by these.
const std::map<std::string, double> kQuickstartSoftening{{"pebble", 1000.0}, {"sand", 100.0}};

std::string sorted_pair(const cf::InteractionSpec& i) {
  auto a = i.materials.value[0], b = i.materials.value[1];
  return a < b ? a + "-" + b : b + "-" + a;
}

double apothem(double r, int n) {
  return r * std::cos(std::numbers::pi / n);
}

class PaperValues : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(PaperValues, MaterialsAreTable5) {
  const cf::CaseSpec spec = load_shipped(GetParam());
  for (const auto& m : spec.materials) {
    SCOPED_TRACE(m.name.value);
    const auto row = kTable5.find(m.name.value);
    ASSERT_NE(row, kTable5.end());
    EXPECT_DOUBLE_EQ(m.density.value, row->second.density);
    EXPECT_DOUBLE_EQ(m.poisson_ratio.value, row->second.poisson);
    double softening = 1.0;
    if (GetParam() == "quickstart" && kQuickstartSoftening.count(m.name.value))
      softening = kQuickstartSoftening.at(m.name.value);
    EXPECT_DOUBLE_EQ(m.shear_modulus.value, row->second.shear_modulus / softening);
    EXPECT_EQ(m.moisture.value, 0.0);  // dry; the studies set the moisture
  }
}

TEST_P(PaperValues, ContactsAreTable6) {
  const cf::CaseSpec spec = load_shipped(GetParam());
  for (const auto& i : spec.interactions) {
    const std::string pair = sorted_pair(i);
    SCOPED_TRACE(pair);
    const auto row = kTable6.find(pair);
    if (row == kTable6.end()) {
      // Only the pebble-sand pair is missing from Table 6; the cases take the like pairs' mean.
      ASSERT_EQ(pair, "pebble-sand");
      const auto& pp = kTable6.at("pebble-pebble");
      const auto& ss = kTable6.at("sand-sand");
      EXPECT_DOUBLE_EQ(i.restitution.value, 0.5 * (pp.restitution + ss.restitution));
      EXPECT_DOUBLE_EQ(i.static_friction.value, 0.5 * (pp.static_friction + ss.static_friction));
      EXPECT_DOUBLE_EQ(i.rolling_friction.value, 0.5 * (pp.rolling_friction + ss.rolling_friction));
      continue;
    }
    EXPECT_DOUBLE_EQ(i.restitution.value, row->second.restitution);
    EXPECT_DOUBLE_EQ(i.static_friction.value, row->second.static_friction);
    EXPECT_DOUBLE_EQ(i.rolling_friction.value, row->second.rolling_friction);
    EXPECT_FALSE(i.cohesion_energy_density.value.from_moisture);
    EXPECT_EQ(i.cohesion_energy_density.value.joule_per_m3, 0.0);
  }
  const std::vector<std::string> effects{"hertz_mindlin", "rolling_friction"};
  EXPECT_EQ(spec.model.effects.value, effects);
}

INSTANTIATE_TEST_SUITE_P(Cases, PaperValues, ::testing::ValuesIn(shipped_case_names()),
                         case_test_name);

namespace {

// Every point of a box or cylinder fill region (particles reach its boundary) lies inside a
// cylindrical container of `radius` about `axis` (through the origin), within `half_length`.
void expect_region_inside(const cf::RegionSpec& r, const Eigen::Vector3d& axis, double radius,
                          double half_length) {
  std::vector<Eigen::Vector3d> corners;
  if (r.type == cf::RegionType::box) {
    for (int k = 0; k < 8; ++k)
      corners.emplace_back(k & 1 ? r.box.max.x() : r.box.min.x(),
                           k & 2 ? r.box.max.y() : r.box.min.y(),
                           k & 4 ? r.box.max.z() : r.box.min.z());
  } else if (r.type == cf::RegionType::cylinder) {
    const Eigen::Vector3d u = r.axis.unitOrthogonal(), v = r.axis.cross(u);
    for (int k = 0; k < 360; ++k) {
      const double a = k * std::numbers::pi / 180.0;
      const Eigen::Vector3d rim = r.radius * (std::cos(a) * u + std::sin(a) * v);
      corners.push_back(r.base + rim);
      corners.push_back(r.base + r.height * r.axis + rim);
    }
  }
  for (const auto& p : corners) {
    const double along = p.dot(axis);
    EXPECT_LE((p - along * axis).norm(), radius) << p.transpose();
    EXPECT_LE(std::abs(along), half_length) << p.transpose();
  }
}

}  // namespace

TEST(PaperValues, ReposeCasesLiftTheTubeAsThePaper) {
  for (const std::string name : {"repose_pebble", "repose_sand"}) {
    SCOPED_TRACE(name);
    const cf::CaseSpec spec = load_shipped(name);
    ASSERT_EQ(spec.bodies.size(), 1u);
    ASSERT_EQ(spec.bodies[0].motions.size(), 1u);
    const cf::MotionSpec& lift = spec.bodies[0].motions[0];
    ASSERT_EQ(lift.type, cf::MotionType::translate);
    // Paper §4: "moved vertically upwards at a velocity of 200 mm/s".
    EXPECT_TRUE(lift.velocity.value.isApprox(Eigen::Vector3d(0, 0, 0.2)));
    EXPECT_GE(lift.start.value, 0.3);
    EXPECT_LE(lift.start.value, 0.5);
    // It stops only once its bottom edge is above the full 150 mm column.
    EXPECT_GT((lift.stop.value - lift.start.value) * 0.2, wc::kReposeTubeHeight);
    ASSERT_TRUE(spec.simulation.settle.has_value());
    EXPECT_GE(spec.simulation.settle->after.value, lift.stop.value);
    EXPECT_GT(spec.simulation.duration.value, lift.stop.value);
    ASSERT_EQ(spec.walls.size(), 1u);  // the slab, at the tube's foot
    EXPECT_EQ(spec.walls[0].point.value.z(), 0.0);
    EXPECT_EQ(spec.walls[0].material.value, "wall");
    ASSERT_EQ(spec.fills.size(), 1u);
    const double bore = apothem(wc::kReposeTubeInnerRadius, wc::kReposeTubeFacets);
    expect_region_inside(spec.fills[0].region.value, Eigen::Vector3d::UnitZ(), bore, 1.0);
    EXPECT_GE(spec.fills[0].region.value.base.z(), 0.0);  // on the slab
  }
  EXPECT_EQ(load_shipped("repose_pebble").fills[0].count->value, 740);
  EXPECT_EQ(load_shipped("repose_sand").fills[0].count->value, 10500);
}

namespace {

const cf::BodySpec& body_named(const cf::CaseSpec& spec, const std::string& name) {
  for (const auto& b : spec.bodies)
    if (b.name.value == name) return b;
  throw std::runtime_error("no body " + name);
}

const cf::AnalysisSpec& analysis_of(const cf::CaseSpec& spec, cf::AnalysisType type) {
  for (const auto& a : spec.analyses)
    if (a.type.value == type) return a;
  throw std::runtime_error("no such analysis");
}

std::vector<double> numbers(const cf::Value& v) {
  std::vector<double> out;
  for (const auto& item : v.items) out.push_back(item.number());
  return out;
}

}  // namespace

TEST(PaperValues, MixerFollowsTheSchedule) {
  const cf::CaseSpec spec = load_shipped("mixer");
  // Paper §4.3: 2144 pebbles first, then 19 862 sand grains on top.
  ASSERT_EQ(spec.fills.size(), 2u);
  EXPECT_EQ(spec.fills[0].material.value, "pebble");
  EXPECT_EQ(spec.fills[0].count->value, 2144);
  EXPECT_EQ(spec.fills[1].material.value, "sand");
  EXPECT_EQ(spec.fills[1].count->value, 19862);
  EXPECT_LT(spec.fills[0].start.value, spec.fills[1].start.value);
  // "At 7 s, the mixer initiates rotation with a rotational velocity of 48 rpm for 25 s."
  const auto& spin = body_named(spec, "shaft").motions.at(0);
  ASSERT_EQ(spin.type, cf::MotionType::rotate);
  EXPECT_DOUBLE_EQ(spin.rad_per_s.value, 48.0 * 2.0 * std::numbers::pi / 60.0);
  EXPECT_DOUBLE_EQ(spin.start.value, 7.0);
  EXPECT_DOUBLE_EQ(spin.stop.value, 32.0);
  // "At 28 s, the door of the mixer is opened": hinged on the opening's edge.
  const auto& door = body_named(spec, "door").motions.at(0);
  ASSERT_EQ(door.type, cf::MotionType::hinge);
  EXPECT_DOUBLE_EQ(door.start.value, 28.0);
  EXPECT_LT((door.axis_point.value - wc::door_hinge_point(wc::mixer_drum_shape())).norm(), 1e-9);
  EXPECT_TRUE(door.axis.value.isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_DOUBLE_EQ(spec.simulation.duration.value, 35.0);
}

TEST(PaperValues, MixerFillsLieInsideTheDrum) {
  const cf::CaseSpec spec = load_shipped("mixer");
  const double bore = apothem(wc::kMixerDrumRadius, wc::kMixerDrumFacets);
  for (const auto& fill : spec.fills) {
    SCOPED_TRACE(fill.name.value);
    expect_region_inside(fill.region.value, Eigen::Vector3d::UnitY(), bore,
                         0.5 * wc::kMixerDrumLength);
  }
  // Pebbles at the bottom: their region reaches lower than the sand's.
  EXPECT_LT(spec.fills[0].region.value.base.z() - spec.fills[0].region.value.radius,
            spec.fills[1].region.value.box.min.z());
}

TEST(PaperValues, MixerAnalysesUseTheSamplerAndTheDrum) {
  const cf::CaseSpec spec = load_shipped("mixer");
  const auto& smh = analysis_of(spec, cf::AnalysisType::sampler_smh);
  EXPECT_EQ(smh.at.value, cf::AnalysisAt::end);
  // Paper §3.2.2: 20 cells over 612 mm x 610 mm; the grid is the sampler mesh's floor.
  const auto sampler = wc::mixer_sampler_shape();
  EXPECT_EQ(numbers(smh.options.at("origin")),
            (std::vector<double>{sampler.origin.x(), sampler.origin.y()}));
  EXPECT_EQ(numbers(smh.options.at("size")), (std::vector<double>{0.612, 0.610}));
  EXPECT_EQ(numbers(smh.options.at("cells")), (std::vector<double>{4, 5}));
  // Counted: grains below the drum's bottom, above the sampler floor.
  const double max_height = smh.options.at("max_height").number();
  EXPECT_LT(max_height, -wc::kMixerDrumRadius);
  EXPECT_GT(max_height, wc::kSamplerFloorZ + wc::kSamplerWallHeight);
  // Figure 16: S_mh every frame over the drum's inside.
  const auto& mix = analysis_of(spec, cf::AnalysisType::mixing_index);
  EXPECT_EQ(mix.at.value, cf::AnalysisAt::every_frame);
  const double r = wc::kMixerDrumRadius, h = 0.5 * wc::kMixerDrumLength;
  EXPECT_EQ(numbers(mix.options.at("region_min")), (std::vector<double>{-r, -h, -r}));
  EXPECT_EQ(numbers(mix.options.at("region_max")), (std::vector<double>{r, h, r}));
}

TEST(PaperValues, QuickstartIsSmallAndRenders) {
  const cf::CaseSpec spec = load_shipped("quickstart");
  std::int64_t particles = 0;
  for (const auto& fill : spec.fills) particles += fill.count->value;
  EXPECT_LE(particles, 3000);
  EXPECT_TRUE(spec.render.enabled.value);
  EXPECT_TRUE(spec.render.cut_plane.has_value());
  EXPECT_EQ(analysis_of(spec, cf::AnalysisType::mixing_index).at.value,
            cf::AnalysisAt::every_frame);
}
