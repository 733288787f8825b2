// The candidates of diagnose come from the registry (validate/candidates.hpp): every effect the
// case lacks on each pair scope it can attach to, the case's own parameters as controls, and
// overrides that set exactly the scope's pairs.
#include "validate/candidates.hpp"

#include <gtest/gtest.h>

#include <algorithm>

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
