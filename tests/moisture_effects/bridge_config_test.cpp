// Configuration of the moisture effects: from_moisture k against the moisture library, dry pairs
// inactive, ranges, regime warnings, self-description and bad input.
#include <gtest/gtest.h>

#include <algorithm>

#include "models/moisture_report.hpp"
#include "moisture/cohesion.hpp"
#include "moisture/mikami.hpp"
#include "moisture/willett.hpp"
#include "wet_fixture.hpp"

using namespace wetmix;
using namespace wetmix::testing;

namespace {

// Paper Table 5 materials at the §4 simulation radii.
core::Material pebble(double moisture) {
  return wet_material("pebble", 8e9, 0.35, 2680.0, 0.006, moisture);
}
core::Material sand(double moisture) {
  return wet_material("sand", 1e8, 0.25, 2500.0, 0.0025, moisture);
}

moisture::WetGrain grain(const core::Material& m) {
  return {m.props.nominal_radius, m.props.density, m.props.moisture, 6.0};
}

double grain_weight(const core::Material& m) {
  return sphere_mass(m.props.nominal_radius, m.props.density) * 9.81;
}

models::PairInputs inputs(const core::Material& a, const core::Material& b,
                          std::map<std::string, std::string> options = {}) {
  models::PairInputs in{a.props, b.props, {}, {{"cohesion_energy_density", "from_moisture"}}, {}};
  in.options = std::move(options);
  return in;
}

double r_star(const core::Material& a, const core::Material& b) {
  const double ra = a.props.nominal_radius, rb = b.props.nominal_radius;
  return ra * rb / (ra + rb);  // paper eq. 4
}

}  // namespace

// docs/moisture.md §4's convention: edem_v2 area, Willett at contact, δ_ref = Hertz overlap under
// the lighter grain's weight. The effect's k equals the library's for the same convention.
TEST(FromMoisture, KEqualsMoistureLibraryForTheChosenConvention) {
  const std::vector<std::pair<core::Material, core::Material>> pairs{
      {pebble(0.005), pebble(0.005)}, {sand(0.03), sand(0.03)}, {sand(0.03), pebble(0.005)}};
  for (const auto& [a, b] : pairs) {
    const double delta_ref = moisture::hertz_overlap_under_load(
        std::min(grain_weight(a), grain_weight(b)), e_star(a, b), r_star(a, b));
    const double expected = moisture::cohesion_energy_density(
        grain(a), grain(b), {}, {}, {moisture::CohesionArea::edem_v2, delta_ref, 0.0});
    const auto p = models::LinearCohesion::configure(inputs(a, b));
    EXPECT_NEAR(p.k / expected, 1.0, 1e-12) << a.name << "-" << b.name;
    EXPECT_TRUE(p.from_moisture);
    const auto swapped = models::LinearCohesion::configure(inputs(b, a));
    EXPECT_DOUBLE_EQ(swapped.k, p.k) << "symmetric in the pair";
  }
}

// The alternatives: sjkr area, δ_ref under the bridge force itself, Mikami's force law.
TEST(FromMoisture, AlternativeConventionsMatchTheLibrary) {
  const core::Material a = sand(0.02), b = pebble(0.004);
  moisture::CapillaryModel mikami;
  mikami.law = moisture::CapillaryLaw::mikami;
  const double volume = moisture::bridge_volume(grain(a), grain(b), 1000.0);
  const double force = moisture::capillary_force(0.0, volume, 0.0025, 0.006, {}, mikami);
  const double delta_ref = moisture::hertz_overlap_under_load(force, e_star(a, b), r_star(a, b));
  const double expected = moisture::cohesion_energy_density(
      grain(a), grain(b), {}, mikami, {moisture::CohesionArea::sjkr, delta_ref, 0.0});
  const auto p = models::LinearCohesion::configure(
      inputs(a, b, {{"area", "sjkr"}, {"k_reference", "bridge"}, {"k_force", "mikami"}}));
  EXPECT_NEAR(p.k / expected, 1.0, 1e-12);
}

// Paper eq. 10 at the reference overlap gives back the bridge force, and the reference overlap
// carries the lighter grain's weight by Hertz (paper eq. 1): the two defining invariants.
TEST(FromMoisture, ReferenceOverlapInvariants) {
  const core::Material a = sand(0.05), b = pebble(0.006);
  for (const char* area : {"hertz", "sjkr", "sjkr2"}) {
    const auto p = models::LinearCohesion::configure(inputs(a, b, {{"area", area}}));
    EXPECT_NEAR(p.k * p.area_factor * p.reference_radius * p.reference_overlap / p.bridge_force,
                1.0, 1e-12)
        << area;
    const double hertz = 4.0 / 3.0 * e_star(a, b) * std::sqrt(p.reference_radius) *
                         std::pow(p.reference_overlap, 1.5);
    EXPECT_NEAR(hertz / grain_weight(a), 1.0, 1e-12) << "sand is the lighter grain";
  }
  // Against a wall the grain is the only weight; R* = R_p (physics.md §3).
  const auto w = models::LinearCohesion::configure(inputs(pebble(0.005), wall_material("steel")));
  EXPECT_DOUBLE_EQ(w.reference_radius, 0.006);
  EXPECT_NEAR(w.k * w.area_factor * w.reference_radius * w.reference_overlap / w.bridge_force, 1.0,
              1e-12);
}

// Dry pairs (both moistures 0, no explicit volume) switch both moisture effects off.
TEST(MoistureEffects, DryPairsHaveAnEmptyMask) {
  const auto enabled = effects({"hertz_mindlin", "linear_cohesion", "liquid_bridge"});
  const auto hertz_bit = models::EffectMask{1} << *models::effect_index("hertz_mindlin");
  const auto dry = models::configure_pair(enabled, {}, inputs(pebble(0.0), sand(0.0)));
  EXPECT_EQ(dry.mask, hertz_bit);
  EXPECT_EQ(dry.range, 0.0);
  const auto dry_wall =
      models::configure_pair(enabled, {}, inputs(pebble(0.0), wall_material("w")));
  EXPECT_EQ(dry_wall.mask, hertz_bit);
  // The moisture-effect part of the mask is empty: nothing to evaluate.
  EXPECT_EQ(dry.mask & models::Effects::gap_mask(), 0u);
}

// A wet pair reaches as far as its bridge's rupture distance (Lian: V^(1/3) at θ = 0), a wall
// pair with the grain's share V_w/n_c; an explicit bridge_volume wets a dry pair.
TEST(MoistureEffects, RangeIsTheRuptureDistance) {
  const auto enabled = effects({"hertz_mindlin", "liquid_bridge"});
  const auto bridge_bit = models::EffectMask{1} << *models::effect_index("liquid_bridge");
  const auto wet = models::configure_pair(enabled, {}, inputs(pebble(0.005), pebble(0.005)));
  EXPECT_TRUE(wet.mask & bridge_bit);
  EXPECT_NEAR(wet.range / std::cbrt(eq5_volume(2680.0, 0.006, 0.005)), 1.0, 1e-12);
  const auto wall = models::configure_pair(enabled, {}, inputs(pebble(0.005), wall_material("w")));
  EXPECT_NEAR(wall.range / std::cbrt(wall_bridge_volume(2680.0, 0.006, 0.005)), 1.0, 1e-12);
  auto in = inputs(pebble(0.0), pebble(0.0));
  in.numbers["bridge_volume"] = 1e-9;
  const auto given = models::configure_pair(enabled, {}, in);
  EXPECT_TRUE(given.mask & bridge_bit);
  EXPECT_NEAR(given.range, 1e-3, 1e-15);
  // A contact angle widens the Lian distance by (1 + θ/2).
  in.numbers["contact_angle_deg"] = 30.0;
  const auto wetting = models::configure_pair(enabled, {}, in);
  EXPECT_NEAR(wetting.range, 1e-3 * (1.0 + std::numbers::pi / 12.0), 1e-15);
}

// The pair table reports one line per pair whose k came from_moisture.
TEST(FromMoisture, DerivedCohesionIsReportedPerPair) {
  const std::vector<core::Material> mats{pebble(0.005), sand(0.0)};
  const auto enabled = effects({"hertz_mindlin", "linear_cohesion"});
  const core::PairTable table(mats, enabled, {}, [](std::size_t a, std::size_t b) {
    core::InteractionValues v;
    v.numbers = {{"restitution", 0.5}, {"static_friction", 0.5}};
    if (a == 0 && b == 0) v.strings = {{"cohesion_energy_density", "from_moisture"}};
    if (a == 1 && b == 1) v.strings = {{"cohesion_energy_density", "from_moisture"}};
    return v;
  });
  const auto lines = models::derived_cohesion_lines(mats, table);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NE(lines[0].find("pebble-pebble: k = "), std::string::npos) << lines[0];
  EXPECT_NE(lines[1].find("sand-sand: k = 0 "), std::string::npos) << lines[1];
  EXPECT_FALSE(models::derived_cohesion(table.get(0, 1)).has_value());
  const auto p = models::derived_cohesion(table.get(0, 0));
  ASSERT_TRUE(p.has_value());
  EXPECT_GT(p->k, 0.0);
}

namespace {

models::NamedMaterial named(const std::string& name, double radius, double moisture) {
  models::NamedMaterial m{name, {}};
  m.props.nominal_radius = radius;
  m.props.moisture = moisture;
  return m;
}

}  // namespace

// Paper §3.1.2: linear cohesion holds up to 0.75 % (pebbles) and 10.9 % (sand); the table follows
// the name, or the nominal radius (>= 4 mm: pebble) when the name says neither.
TEST(MoistureWarnings, SlurryMaterialsAreNamedWithTheirRegime) {
  const auto cohesion = effects({"hertz_mindlin", "linear_cohesion"});
  const std::vector<models::NamedMaterial> mats{
      named("sand", 0.0025, 0.162),        // series 1 sand (Table 3): slurry
      named("pebble", 0.006, 0.0075),      // at the bound: still capillary
      named("Wet_Pebbles", 0.006, 0.026),  // series 1 pebbles: slurry, name in any case
      named("gravel", 0.006, 0.009),       // radius rule → pebble table → slurry
      named("fines", 0.0025, 0.009),       // radius rule → sand table → pendular
      named("unused", 0.0, 0.5)};          // no particles, no table
  const auto lines = models::moisture_warnings(mats, cohesion);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_NE(lines[0].find("material sand: moisture 0.162 is in the slurry regime"),
            std::string::npos)
      << lines[0];
  EXPECT_NE(lines[0].find("linear_cohesion"), std::string::npos);
  EXPECT_NE(lines[1].find("Wet_Pebbles"), std::string::npos) << lines[1];
  EXPECT_NE(lines[2].find("gravel"), std::string::npos) << lines[2];
  EXPECT_NE(lines[2].find("pebble table"), std::string::npos) << lines[2];
  EXPECT_TRUE(models::moisture_warnings(mats, effects({"hertz_mindlin"})).empty());
}

// Liquid bridges are pendular only up to 0.4 % (pebbles) and 1.1 % (sand).
TEST(MoistureWarnings, BridgesBeyondThePendularRegime) {
  const auto bridge = effects({"hertz_mindlin", "liquid_bridge"});
  const std::vector<models::NamedMaterial> mats{named("pebble", 0.006, 0.005),
                                                named("sand", 0.0025, 0.011)};
  const auto lines = models::moisture_warnings(mats, bridge);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NE(lines[0].find("funicular"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("liquid_bridge"), std::string::npos) << lines[0];
  const std::vector<core::Material> core_mats{pebble(0.005), wall_material("steel")};
  EXPECT_EQ(models::moisture_warnings(core_mats, bridge).size(), 1u)
      << "core materials, walls skipped";
}

// The effect describes itself for `wetmix effects` and diagnose.
TEST(MoistureEffects, SelfDescription) {
  const auto index = models::effect_index("liquid_bridge");
  ASSERT_TRUE(index.has_value());
  EXPECT_TRUE(models::Effects::gap_mask() & (models::EffectMask{1} << *index));
  const auto infos = models::effect_infos();
  const auto& bridge = infos[*index];
  EXPECT_FALSE(bridge.equations.empty());
  ASSERT_EQ(bridge.parameters.size(), 3u);
  for (const auto& p : bridge.parameters) {
    EXPECT_LT(p.min, p.max) << p.key;
    EXPECT_TRUE(p.default_value >= p.min && p.default_value <= p.max) << p.key;
    EXPECT_TRUE(p.prior_mean >= p.min && p.prior_mean <= p.max) << p.key;
    EXPECT_GT(p.prior_sd, 0.0) << p.key;
  }
  for (const auto& o : bridge.options)
    EXPECT_NE(std::find(o.choices.begin(), o.choices.end(), o.default_value), o.choices.end())
        << o.key;
  const auto& cohesion = infos[*models::effect_index("linear_cohesion")];
  EXPECT_TRUE(cohesion.parameters.at(0).accepts_from_moisture);
}

// Bad options and keys name themselves.
TEST(MoistureEffects, BadInputNamesTheKey) {
  const auto key_of = [](auto&& configure) -> std::string {
    try {
      configure();
    } catch (const models::EffectConfigError& e) {
      return e.key;
    }
    return "no error";
  };
  const auto wet = inputs(pebble(0.005), pebble(0.005));
  auto in = wet;
  in.options = {{"force", "laplace"}};
  EXPECT_EQ(key_of([&] { models::LiquidBridge::configure(in); }), "force");
  in.options = {{"rupture", "never"}};
  EXPECT_EQ(key_of([&] { models::LiquidBridge::configure(in); }), "rupture");
  in = wet;
  in.numbers["contact_angle_deg"] = 95.0;
  EXPECT_EQ(key_of([&] { models::LiquidBridge::configure(in); }), "contact_angle_deg");
  in = wet;
  in.numbers["bridge_volume"] = -1e-9;
  EXPECT_EQ(key_of([&] { models::LiquidBridge::configure(in); }), "bridge_volume");
  in = wet;
  in.options = {{"k_reference", "fitted"}};
  EXPECT_EQ(key_of([&] { models::LinearCohesion::configure(in); }), "k_reference");
  in = inputs(pebble(-0.1), pebble(0.005));
  EXPECT_EQ(key_of([&] { models::LiquidBridge::configure(in); }), "moisture");
}

// Across a gap the force is the library's law at the contact's own radii: nominal (the cached
// Willett coefficients), polydisperse (other radii) and a wall (R2 = ∞).
TEST(MoistureEffects, GapForceUsesTheContactsRadii) {
  const auto pair = models::LiquidBridge::configure(inputs(pebble(0.005), pebble(0.005)));
  const auto wall = models::LiquidBridge::configure(inputs(pebble(0.005), wall_material("steel")));
  const double gap = 2e-4;
  const auto force = [&](const models::LiquidBridge::Params& p, double ri, double rj,
                         bool at_wall) {
    models::ContactKinematics k{};
    k.overlap = -gap;
    k.radius_i = ri;
    k.radius_j = rj;
    k.wall = at_wall;
    models::LiquidBridge::State s{true, 0.0};
    models::ContactResult r;
    models::LiquidBridge::gap(k, p, s, r);
    EXPECT_TRUE(r.holds_state);
    return r.normal_cohesion;
  };
  const double v = eq5_volume(2680.0, 0.006, 0.005);
  EXPECT_NEAR(force(pair, 0.006, 0.006, false) / moisture::willett_force(gap, v, 0.006, 0.006, {}),
              1.0, 1e-12);
  EXPECT_NEAR(force(pair, 0.005, 0.007, false) / moisture::willett_force(gap, v, 0.005, 0.007, {}),
              1.0, 1e-12);
  const double vw = wall_bridge_volume(2680.0, 0.006, 0.005);
  EXPECT_NEAR(
      force(wall, 0.006, 0.0, true) / moisture::willett_force(gap, vw, 0.006, kInfinity, {}), 1.0,
      1e-12);
}
