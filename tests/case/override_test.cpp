// --set PATH=VALUE: entries named by name or material pair, validated like the file.
#include <gtest/gtest.h>

#include <numbers>

#include "case_test_support.hpp"

namespace wetmix::casefile {
namespace {

CaseSpec full_with(std::vector<std::string> overrides) {
  return load_case(test::data_file("full.toml"), overrides);
}

std::string override_error(const std::string& file, std::vector<std::string> overrides) {
  try {
    load_case(test::data_file(file), overrides);
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 0) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "override accepted";
  return {};
}

TEST(Override, NamesArrayEntriesByName) {
  const CaseSpec spec = full_with({"materials.pebble.moisture=0.005", "simulation.duration=0.5",
                                   "bodies.drum.motion.0.rpm=48"});
  EXPECT_DOUBLE_EQ(spec.materials.at(1).moisture.value, 0.005);
  EXPECT_EQ(spec.materials.at(1).moisture.line, kFromOverride);
  EXPECT_DOUBLE_EQ(spec.simulation.duration.value, 0.5);
  EXPECT_DOUBLE_EQ(spec.bodies.at(0).motions.at(0).rad_per_s.value,
                   48.0 * 2.0 * std::numbers::pi / 60.0);
  EXPECT_NE(spec.case_text.find("moisture = 0.005"), std::string::npos);
}

TEST(Override, NamesInteractionsByTheirPairInEitherOrder) {
  const CaseSpec a = full_with({"interactions.pebble-sand.static_friction=0.3"});
  const CaseSpec b = full_with({"interactions.sand-pebble.static_friction=0.3"});
  EXPECT_DOUBLE_EQ(a.interactions.at(1).static_friction.value, 0.3);
  EXPECT_DOUBLE_EQ(b.interactions.at(1).static_friction.value, 0.3);
}

TEST(Override, ParsesTomlValuesAndBareWords) {
  const CaseSpec spec = full_with({"model.effects=[\"hertz_mindlin\", \"liquid_bridge\"]",
                                   "simulation.timestep=auto", "render.enabled=false",
                                   "simulation.gravity=[0, -9.81, 0]", "output.directory=runs/x"});
  EXPECT_EQ(spec.model.effects.value, (std::vector<std::string>{"hertz_mindlin", "liquid_bridge"}));
  EXPECT_FALSE(spec.simulation.timestep.value.has_value());
  EXPECT_FALSE(spec.render.enabled.value);
  EXPECT_EQ(spec.simulation.gravity.value, Vec3(0.0, -9.81, 0.0));
  EXPECT_EQ(spec.output.directory.value, "runs/x");
}

TEST(Override, AddsKeysAndTablesTheFileLeftOut) {
  const CaseSpec spec =
      load_case(test::data_file("minimal.toml"),
                {"simulation.seed=42", "simulation.settle.kinetic_energy_per_particle=1e-6"});
  EXPECT_EQ(spec.simulation.seed.value, 42);
  ASSERT_TRUE(spec.simulation.settle.has_value());
  EXPECT_DOUBLE_EQ(spec.simulation.settle->kinetic_energy_per_particle.value, 1e-6);
  EXPECT_DOUBLE_EQ(spec.simulation.settle->after.value, 0.0);
}

TEST(Override, LaterOverridesWin) {
  const CaseSpec spec = full_with({"simulation.duration=0.5", "simulation.duration=0.25"});
  EXPECT_DOUBLE_EQ(spec.simulation.duration.value, 0.25);
}

TEST(Override, BadOverridesNameTheSetPath) {
  EXPECT_NE(override_error("full.toml", {"simulation.duration"}).find("expected PATH=VALUE"),
            std::string::npos);
  EXPECT_NE(
      override_error("full.toml", {"bodies.drum.motion.5.rpm=1"})
          .find("--set bodies.drum.motion.5.rpm: index 5 is out of range (motion has 1 entries)"),
      std::string::npos);
  EXPECT_NE(override_error("full.toml", {"simulation.duration.x=1"})
                .find("simulation.duration is a value (number), not a table"),
            std::string::npos);
  EXPECT_NE(override_error("full.toml", {"model.effects=[hertz"}).find("VALUE is not a TOML value"),
            std::string::npos);
  EXPECT_NE(
      override_error("minimal.toml", {"simulation.settle.after=1"})
          .find("--set simulation.settle.after: simulation.settle.kinetic_energy_per_particle: "
                "missing (required)"),
      std::string::npos);
  EXPECT_NE(override_error("full.toml", {"materials.pebble.density=-1"})
                .find("--set materials.pebble.density: materials[pebble].density: must be > 0"),
            std::string::npos);
}

TEST(Override, ErrorAtMapsOverriddenValuesToTheirPath) {
  const CaseSpec spec = full_with({"materials.pebble.moisture=0.005"});
  const InputError e = spec.error_at(spec.materials.at(1).moisture.line,
                                     "materials[pebble].moisture", "bridge too large");
  EXPECT_EQ(e.override_path(), "materials.pebble.moisture");
  EXPECT_EQ(e.line(), 0);
}

}  // namespace
}  // namespace wetmix::casefile
