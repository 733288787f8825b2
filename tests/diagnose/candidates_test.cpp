// The candidates of diagnose come from the registry (validate/candidates.hpp): every effect the
// case lacks on each pair scope it can attach to, the case's own parameters as controls, and
// overrides that set exactly the scope's pairs.
#include "validate/candidates.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "case/input_error.hpp"
#include "models/registry.hpp"

namespace wetmix::validate {
namespace {

const Candidate* find(const std::vector<Candidate>& all, const std::string& id) {
  const auto it = std::find_if(all.begin(), all.end(), [&](const auto& c) { return c.id == id; });
  return it == all.end() ? nullptr : &*it;
}

casefile::CaseSpec rolling_case() {
  return casefile::load_case(std::filesystem::path(WETMIX_SOURCE_DIR) /
                             "tests/diagnose/data/rolling/case.toml");
}

TEST(Candidates, EveryRegisteredFormFitsOneDeclaredParameter) {
  for (const auto& e : models::effect_infos()) {
    for (const auto& form : e.diagnose_forms) {
      ASSERT_EQ(form.fitted.size(), 1u) << e.name;
      const auto& key = form.fitted.front();
      const auto p = std::find_if(e.parameters.begin(), e.parameters.end(),
                                  [&](const auto& q) { return q.key == key; });
      ASSERT_NE(p, e.parameters.end()) << e.name << " fits undeclared " << key;
      EXPECT_LT(p->min, p->max) << e.name << "." << key;
    }
  }
}

TEST(Candidates, EffectsTheCaseLacksAreAddedPerScope) {
  const auto all = enumerate_candidates(rolling_case(), models::effect_infos());
  const Candidate* wall = find(all, "rolling_friction@wall");
  ASSERT_NE(wall, nullptr);
  EXPECT_FALSE(wall->control);
  EXPECT_EQ(wall->pairs, std::vector<std::string>{"ball-steel"});
  const auto o = wall->overrides({0.125});
  EXPECT_EQ(o.front(), "model.effects=[\"hertz_mindlin\",\"rolling_friction\"]");
  EXPECT_EQ(o.back(), "interactions.ball-steel.rolling_friction=0.125");
  const Candidate* particle = find(all, "rolling_friction@particle");
  ASSERT_NE(particle, nullptr);
  EXPECT_EQ(particle->pairs, std::vector<std::string>{"ball-ball"});
}

TEST(Candidates, TheCasesOwnParametersAreControlsAroundTheirValue) {
  const auto all = enumerate_candidates(rolling_case(), models::effect_infos());
  const Candidate* mu = find(all, "static_friction@wall");
  ASSERT_NE(mu, nullptr);
  EXPECT_TRUE(mu->control);
  EXPECT_TRUE(mu->base_overrides.empty());  // hertz_mindlin is there already
  const auto& p = mu->parameters.front();
  EXPECT_DOUBLE_EQ(p.baseline, 0.5);
  EXPECT_LE(p.low, 0.5);
  EXPECT_GE(p.high, 0.5);
}

TEST(Candidates, FromMoistureFormsFixTheirKeyAndReadTheMoisture) {
  const auto all = enumerate_candidates(rolling_case(), models::effect_infos());
  const Candidate* c = find(all, "linear_cohesion/from_moisture@particle");
  ASSERT_NE(c, nullptr);
  EXPECT_TRUE(c->reads_moisture);
  EXPECT_NE(std::find(c->base_overrides.begin(), c->base_overrides.end(),
                      "interactions.ball-ball.cohesion_energy_density=\"from_moisture\""),
            c->base_overrides.end());
  EXPECT_FALSE(find(all, "rolling_friction@wall")->reads_moisture);
  EXPECT_FALSE(case_reads_moisture(rolling_case(), models::effect_infos()));
  const auto wet = casefile::load_case(std::filesystem::path(WETMIX_SOURCE_DIR) /
                                       "tests/diagnose/data/generator/collision_truth.toml");
  EXPECT_TRUE(case_reads_moisture(wet, models::effect_infos()));
}

TEST(Candidates, AFormThatModifiesAnotherEffectNeedsItEnabled) {
  const auto dry = enumerate_candidates(rolling_case(), models::effect_infos());
  EXPECT_EQ(find(dry, "slurry_cohesion_loss@particle"), nullptr);
  const auto wet = casefile::load_case(std::filesystem::path(WETMIX_SOURCE_DIR) /
                                       "tests/diagnose/data/generator/collision_truth.toml");
  const auto all = enumerate_candidates(wet, models::effect_infos());
  EXPECT_NE(find(all, "slurry_cohesion_loss@particle"), nullptr);
  // The case's own from_moisture cohesion is now a control: its wetting angle is re-fitted.
  const Candidate* own = find(all, "linear_cohesion/from_moisture@particle");
  ASSERT_NE(own, nullptr);
  EXPECT_TRUE(own->control);
  EXPECT_DOUBLE_EQ(own->parameters.front().baseline, 40.0);
}

TEST(Candidates, LogScaleParametersSpanTheirRangeGeometrically) {
  FitParameter p;
  p.low = 1e3, p.high = 1e7, p.log_scale = true;
  EXPECT_DOUBLE_EQ(p.at(0.5), 1e5);
  p.log_scale = false, p.low = 0.0, p.high = 0.4;
  EXPECT_DOUBLE_EQ(p.at(0.25), 0.1);
}

// The cohesion energy density is searched a factor 100 either side of the k whose force holds
// a grain's weight at the overlap the weight causes (Bond number 1), worked here by hand for the
// pebble heap's Table 5 materials: the search follows the case's stiffness (a 1 MPa probe and
// the 8 GPa pebble need k 10^2.6 apart) instead of one fixed prior.
TEST(Candidates, CohesionIsSearchedAroundTheWeightBalanceOfTheCasesGrains) {
  const auto spec = casefile::load_case(std::filesystem::path(WETMIX_SOURCE_DIR) /
                                        "cases/repose_pebble/case.toml");
  const auto all = enumerate_candidates(spec, models::effect_infos());
  const double pi = 3.14159265358979323846, r = 0.006, rho = 2680.0;
  const double weight = rho * 4.0 / 3.0 * pi * r * r * r * 9.81;
  const auto young = [](double g, double nu) { return 2.0 * g * (1.0 + nu); };
  const double ep = young(8e9, 0.35), ew = young(1e10, 0.30);
  const auto k_weight = [&](double e_star, double r_eff) {  // F = k π R* δ (paper eq. 10)
    const double overlap = std::pow(3.0 * weight / (4.0 * e_star * std::sqrt(r_eff)), 2.0 / 3.0);
    return weight / (pi * r_eff * overlap);
  };
  const double pp = k_weight(ep / (2.0 * (1.0 - 0.35 * 0.35)), r / 2.0);
  const double pw = k_weight(1.0 / ((1.0 - 0.35 * 0.35) / ep + (1.0 - 0.09) / ew), r);
  EXPECT_NEAR(pp, 2.84e7, 0.01e7);  // docs/validation.md §7 (c)
  for (const auto& [id, k] :
       {std::pair{"linear_cohesion@particle", pp}, {"linear_cohesion@wall", pw}}) {
    const Candidate* c = find(all, id);
    ASSERT_NE(c, nullptr) << id;
    const FitParameter& p = c->parameters.front();
    EXPECT_TRUE(p.prior_from_case) << id;
    EXPECT_NEAR(p.prior_mean / k, 1.0, 1e-9) << id;
    EXPECT_NEAR(p.low / k, 0.01, 1e-9) << id;
    EXPECT_DOUBLE_EQ(p.high, std::min(1e8, 100.0 * k)) << id;  // the physical range's top
  }
}

// --candidates: by id, by effect (all its scopes and forms), by a control's parameter; in the
// order named, without repeats; an unknown name is bad input naming what there is.
TEST(Candidates, SelectionByIdEffectOrParameterKeepsTheOrderNamed) {
  const auto all = enumerate_candidates(rolling_case(), models::effect_infos());
  EXPECT_EQ(select_candidates(all, {}).size(), all.size());
  const auto by_id = select_candidates(all, {"rolling_friction@wall", "rolling_friction@wall"});
  ASSERT_EQ(by_id.size(), 1u);
  EXPECT_EQ(by_id[0].id, "rolling_friction@wall");
  const auto by_effect = select_candidates(all, {"static_friction", "rolling_friction"});
  ASSERT_GE(by_effect.size(), 3u);  // the friction controls, then both rolling scopes
  EXPECT_TRUE(by_effect.front().control);
  EXPECT_EQ(by_effect.front().parameters.front().key, "static_friction");
  EXPECT_EQ(std::count_if(by_effect.begin(), by_effect.end(),
                          [](const auto& c) { return c.effect == "rolling_friction"; }),
            2);
  try {
    select_candidates(all, {"magnetism"});
    FAIL() << "an unknown candidate must be rejected";
  } catch (const casefile::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("--candidates"), std::string::npos) << what;
    EXPECT_NE(what.find("magnetism"), std::string::npos) << what;
    EXPECT_NE(what.find("rolling_friction@wall"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace wetmix::validate
