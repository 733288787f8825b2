// slurry_cohesion_loss against its closed form: added to a from_moisture linear_cohesion, the
// pair's total cohesion is linear_cohesion's alone up to the capillary-to-slurry threshold and
// f(w) = exp(−(w − w_t)/Δw) times it above (paper §3.1.2 thresholds), continuous at w_t, nothing
// when disabled; bad values are refused with the key named.
#include <gtest/gtest.h>

#include <cmath>

#include "models/moisture_report.hpp"
#include "models/registry.hpp"
#include "wet_fixture.hpp"

using namespace wetmix;
using namespace wetmix::testing;

namespace {

constexpr double kSandThreshold = 0.109;     // paper §3.1.2
constexpr double kPebbleThreshold = 0.0075;  // paper §3.1.2

core::Material sand(double moisture) {
  return wet_material("sand", 1e8, 0.25, 2500.0, 0.0025, moisture);
}
core::Material pebble(double moisture) {
  return wet_material("pebble", 8e9, 0.35, 2680.0, 0.006, moisture);
}

models::PairInputs inputs(const core::Material& a, const core::Material& b,
                          std::map<std::string, double> numbers = {}) {
  return {a.props, b.props, std::move(numbers), {{"cohesion_energy_density", "from_moisture"}}, {}};
}

const auto kBoth = effects({"hertz_mindlin", "linear_cohesion", "slurry_cohesion_loss"});
const auto kLinearOnly = effects({"hertz_mindlin", "linear_cohesion"});
const auto kSlurryBit = models::EffectMask{1} << *models::effect_index("slurry_cohesion_loss");

// The attraction the kernel sums for one resting contact of overlap δ between radii r_i, r_j.
double total_cohesion(const models::PairModel& pm, double r_i, double r_j, double overlap) {
  models::ContactKinematics k{};
  k.normal = models::Vec3::UnitZ();
  k.overlap = overlap;
  k.relative_velocity = k.damping_velocity = models::Vec3::Zero();
  k.omega_i = k.omega_j = models::Vec3::Zero();
  k.radius_i = r_i;
  k.radius_j = r_j;
  k.wall = r_j == 0.0;
  k.r_eff = k.wall ? r_i : r_i * r_j / (r_i + r_j);  // physics.md §1
  k.lever_i = r_i - overlap / 2;
  k.lever_j = k.wall ? 0.0 : r_j - overlap / 2;
  k.m_eff = 1e-4;
  k.dt = 1e-6;
  models::Effects::States states{};
  models::ContactResult r;
  models::Effects::evaluate(k, pm.mask, pm.params, states, r);
  return r.normal_cohesion;
}

double sand_pair_cohesion(const std::vector<std::size_t>& enabled, const models::PairInputs& in,
                          const models::EffectOptions& options = {}) {
  return total_cohesion(models::configure_pair(enabled, options, in), 0.0025, 0.0025, 1e-7);
}

// linear_cohesion's own F = k_m π R* δ for the sand pair (paper eq. 10, hertz area).
double linear_alone(const models::PairInputs& in) {
  return models::LinearCohesion::configure(in).k * std::numbers::pi * 0.00125 * 1e-7;
}

}  // namespace

TEST(SlurryCohesionLoss, BelowTheThresholdTotalIsLinearCohesionAlone) {
  for (double w : {0.011, 0.05, 0.101, kSandThreshold}) {
    const auto in = inputs(sand(w), sand(w));
    const auto pm = models::configure_pair(kBoth, {}, in);
    EXPECT_EQ(pm.mask & kSlurryBit, 0u) << w << ": inactive, costs nothing";
    EXPECT_GT(linear_alone(in), 0.0);
    EXPECT_EQ(total_cohesion(pm, 0.0025, 0.0025, 1e-7), sand_pair_cohesion(kLinearOnly, in)) << w;
  }
}

TEST(SlurryCohesionLoss, AboveTheThresholdTotalIsRetainedFractionTimesLinear) {
  for (double width : {0.005, 0.02, 0.1})
    for (double w : {0.110, 0.115, 0.121, 0.15}) {
      const auto in = inputs(sand(w), sand(w), {{"slurry_decay_width", width}});
      const double f = std::exp(-(w - kSandThreshold) / width);
      EXPECT_NEAR(sand_pair_cohesion(kBoth, in) / linear_alone(in), f, 1e-9)
          << "w " << w << " width " << width;
    }
}

TEST(SlurryCohesionLoss, ContinuousAtTheThreshold) {
  const double below =
      sand_pair_cohesion(kBoth, inputs(sand(kSandThreshold), sand(kSandThreshold)));
  const double w_above = kSandThreshold * (1.0 + 1e-9);
  const double above = sand_pair_cohesion(
      kBoth, inputs(sand(w_above), sand(w_above), {{"slurry_decay_width", 0.001}}));
  EXPECT_NEAR(above / below, 1.0, 1e-6);
}

TEST(SlurryCohesionLoss, DisabledChangesNothing) {
  const auto in = inputs(sand(0.121), sand(0.121));
  EXPECT_DOUBLE_EQ(sand_pair_cohesion(kLinearOnly, in), linear_alone(in));
  EXPECT_LT(sand_pair_cohesion(kBoth, in), 0.9 * linear_alone(in)) << "enabled, it does act";
}

// k_m and A come from [model.linear_cohesion], the table linear_cohesion itself reads: with
// other conventions the loss still removes exactly (1 − f) of linear_cohesion's attraction.
TEST(SlurryCohesionLoss, UsesLinearCohesionsOptions) {
  const models::EffectOptions options{
      {"linear_cohesion", {{"area", "sjkr"}, {"k_reference", "bridge"}, {"k_force", "mikami"}}}};
  const auto in = inputs(sand(0.121), sand(0.121), {{"slurry_decay_width", 0.02}});
  const double f = std::exp(-(0.121 - kSandThreshold) / 0.02);
  EXPECT_NEAR(sand_pair_cohesion(kBoth, in, options) / sand_pair_cohesion(kLinearOnly, in, options),
              f, 1e-9);
}

// Each grain material has its own threshold; the one furthest past it sets f. Walls carry no
// water. An explicit slurry_threshold replaces the paper's for both grains of the pair.
TEST(SlurryCohesionLoss, PairMoistureOfUnlikeGrainsAndWalls) {
  const double width = 0.01;
  const auto f_of = [&](const models::PairInputs& in) {
    return models::SlurryCohesionLoss::configure(in).retained_fraction;
  };
  const auto with_width = [&](std::map<std::string, double> n = {}) {
    n["slurry_decay_width"] = width;
    return n;
  };
  EXPECT_DOUBLE_EQ(f_of(inputs(sand(0.121), pebble(0.005), with_width())),
                   std::exp(-(0.121 - kSandThreshold) / width));
  EXPECT_DOUBLE_EQ(f_of(inputs(sand(0.05), pebble(0.010), with_width())),
                   std::exp(-(0.010 - kPebbleThreshold) / width));
  EXPECT_DOUBLE_EQ(f_of(inputs(sand(0.121), wall_material("steel"), with_width())),
                   std::exp(-(0.121 - kSandThreshold) / width));
  EXPECT_DOUBLE_EQ(f_of(inputs(sand(0.105), sand(0.105), with_width({{"slurry_threshold", 0.1}}))),
                   std::exp(-(0.105 - 0.1) / width));
  // Against a wall the loss is (1 − f) of the wall pair's own k_m A (R* = R_p).
  const auto wall_in = inputs(sand(0.121), wall_material("steel"), with_width());
  const auto wall = models::configure_pair(kBoth, {}, wall_in);
  const double linear = models::LinearCohesion::configure(wall_in).k * std::numbers::pi * 0.0025;
  EXPECT_NEAR(total_cohesion(wall, 0.0025, 0.0, 1e-7) / (linear * 1e-7), f_of(wall_in), 1e-9);
}

TEST(SlurryCohesionLoss, OnlyAMoistureDerivedKFades) {
  models::PairInputs constant{
      sand(0.121).props, sand(0.121).props, {{"cohesion_energy_density", 1e6}}, {}, {}};
  EXPECT_EQ(models::configure_pair(kBoth, {}, constant).mask & kSlurryBit, 0u);
  EXPECT_EQ(models::configure_pair(kBoth, {}, inputs(sand(0.0), sand(0.0))).mask & kSlurryBit, 0u);
}

TEST(SlurryCohesionLoss, BadValuesNameTheirKey) {
  for (double width : {0.0, -0.01, std::nan(""), kInfinity}) {
    try {
      models::configure_pair(kBoth, {},
                             inputs(sand(0.121), sand(0.121), {{"slurry_decay_width", width}}));
      ADD_FAILURE() << "accepted slurry_decay_width = " << width;
    } catch (const models::EffectConfigError& e) {
      EXPECT_EQ(e.key, "slurry_decay_width");
      EXPECT_NE(std::string(e.what()).find("> 0"), std::string::npos) << e.what();
    }
  }
  for (double threshold : {-0.1, 1.0})
    EXPECT_THROW(models::SlurryCohesionLoss::configure(
                     inputs(sand(0.05), sand(0.05), {{"slurry_threshold", threshold}})),
                 models::EffectConfigError)
        << threshold;
}

// What diagnose reads: one fitted parameter, in log space, inside its physical range.
TEST(SlurryCohesionLoss, DeclaresOneFittedParameterForDiagnose) {
  const auto infos = models::effect_infos();
  const auto it = std::find_if(infos.begin(), infos.end(),
                               [](const auto& i) { return i.name == "slurry_cohesion_loss"; });
  ASSERT_NE(it, infos.end());
  ASSERT_EQ(it->diagnose_forms.size(), 1u);
  const auto& form = it->diagnose_forms[0];
  EXPECT_TRUE(form.reads_moisture);
  ASSERT_EQ(form.fitted, std::vector<std::string>{"slurry_decay_width"});
  const auto p = std::find_if(it->parameters.begin(), it->parameters.end(),
                              [](const auto& q) { return q.key == "slurry_decay_width"; });
  ASSERT_NE(p, it->parameters.end());
  EXPECT_TRUE(p->log_scale);
  EXPECT_GT(p->min, 0.0) << "a log-scale search needs a positive lower bound";
  EXPECT_LT(p->min, p->max);
  EXPECT_GE(p->prior_mean, p->min);
  EXPECT_LE(p->prior_mean, p->max);
  EXPECT_GT(p->prior_sd, 0.0);
  EXPECT_GE(p->default_value, p->min);
  EXPECT_LE(p->default_value, p->max);
}

// The run's log: the derived-k line of a slurry pair gives w − w_t and f, and the regime warning
// says the cohesion is faded above the threshold.
TEST(SlurryCohesionLoss, TheRunLogNamesTheRetainedFraction) {
  const std::vector<core::Material> mats{sand(0.121)};
  const core::PairTable table(mats, kBoth, {}, [](std::size_t, std::size_t) {
    core::InteractionValues v;
    v.numbers = {{"restitution", 0.5}, {"static_friction", 0.5}, {"slurry_decay_width", 0.02}};
    v.strings = {{"cohesion_energy_density", "from_moisture"}};
    return v;
  });
  const auto lines = models::derived_cohesion_lines(mats, table);
  ASSERT_EQ(lines.size(), 1u);
  char expected[64];
  std::snprintf(expected, sizeof expected, "w - w_t = 0.012, f = %.4g,",
                std::exp(-(0.121 - kSandThreshold) / 0.02));
  EXPECT_NE(lines[0].find(expected), std::string::npos) << lines[0];
  const auto warnings = models::moisture_warnings(mats, kBoth);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("slurry_cohesion_loss fades its cohesion above"), std::string::npos)
      << warnings[0];
  EXPECT_EQ(models::moisture_warnings(mats, kLinearOnly)[0].find("slurry_cohesion_loss"),
            std::string::npos);
}
