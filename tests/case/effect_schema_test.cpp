// validate_effects against the hand-made schema of case_test_support.
#include <gtest/gtest.h>

#include "case_test_support.hpp"

namespace wetmix::casefile {
namespace {

TEST(EffectSchema, FullCaseSatisfiesTheSchema) {
  EXPECT_NO_THROW(load_case(test::data_file("full.toml"), {}, test::test_schema()));
}

TEST(EffectSchema, OptionsFallBackToSchemaDefaults) {
  const EffectSchema schema = test::test_schema();
  const CaseSpec spec = load_case(test::data_file("full.toml"), {}, schema);
  EXPECT_EQ(effect_option(spec, schema, "rolling_friction", "model").text, "epsd2");
  EXPECT_EQ(effect_option(spec, schema, "linear_cohesion", "area").text, "sjkr");
  EXPECT_THROW(effect_option(spec, schema, "linear_cohesion", "volume"), std::out_of_range);
  const InteractionSpec& pebble_sand = spec.interactions.at(1);
  EXPECT_DOUBLE_EQ(interaction_value(pebble_sand, schema, "surface_tension").number(), 0.072);
  EXPECT_DOUBLE_EQ(interaction_value(pebble_sand, schema, "contact_angle_deg").number(), 0.0);
  EXPECT_DOUBLE_EQ(interaction_value(pebble_sand, schema, "rolling_friction").number(), 0.1);
}

TEST(EffectSchema, DisablingAnEffectByOverrideRejectsItsKeys) {
  try {
    load_case(test::data_file("full.toml"),
              {"model.effects=[\"hertz_mindlin\", \"rolling_friction\"]"}, test::test_schema());
    FAIL() << "surface_tension accepted without liquid_bridge";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 50) << e.what();  // the key's line in full.toml
    EXPECT_NE(
        std::string(e.what()).find("interactions[pebble-sand]: key surface_tension: no enabled "
                                   "effect uses it (effects: hertz_mindlin, rolling_friction)"),
        std::string::npos)
        << e.what();
  }
}

TEST(EffectSchema, UnknownEffectFromAnOverrideNamesTheSetPath) {
  try {
    load_case(test::data_file("minimal.toml"), {"model.effects=[\"hertz_mindlin\", \"glue\"]"},
              test::test_schema());
    FAIL() << "unknown effect accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.override_path(), "model.effects") << e.what();
    EXPECT_NE(std::string(e.what()).find("unknown effect \"glue\""), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace wetmix::casefile
