// Good cases parse with the documented defaults and the given values, converted to SI.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>

#include "case_test_support.hpp"

namespace wetmix::casefile {
namespace {

TEST(GoodCase, MinimalCaseGetsTheDocumentedDefaults) {
  const CaseSpec spec = load_case(test::data_file("minimal.toml"));
  EXPECT_EQ(spec.name.value, "minimal");  // the file's stem
  EXPECT_EQ(spec.description.value, "");
  const SimulationSpec& s = spec.simulation;
  EXPECT_DOUBLE_EQ(s.duration.value, 1.0);
  EXPECT_FALSE(s.timestep.value.has_value());  // "auto"
  EXPECT_DOUBLE_EQ(s.rayleigh_fraction.value, 0.2);
  EXPECT_EQ(s.gravity.value, Vec3(0.0, 0.0, -9.81));
  EXPECT_EQ(s.seed.value, 1);
  EXPECT_EQ(s.threads.value, 0);
  EXPECT_DOUBLE_EQ(s.skin.value, 0.3 * 0.005);  // 0.3 × smallest diameter
  EXPECT_FALSE(s.domain.has_value());
  EXPECT_FALSE(s.settle.has_value());
}

TEST(GoodCase, MinimalCaseMaterialAndInteractionDefaults) {
  const CaseSpec spec = load_case(test::data_file("minimal.toml"));
  const MaterialSpec& sand = spec.materials.at(0);
  EXPECT_DOUBLE_EQ(sand.moisture.value, 0.0);
  EXPECT_DOUBLE_EQ(sand.surface_tension.value, 0.0728);
  EXPECT_DOUBLE_EQ(sand.contact_angle_deg.value, 0.0);
  EXPECT_DOUBLE_EQ(sand.liquid_density.value, 1000.0);
  EXPECT_DOUBLE_EQ(sand.coordination_number.value, 6.0);

  const InteractionSpec& ss = spec.interactions.at(0);
  EXPECT_DOUBLE_EQ(ss.rolling_friction.value, 0.0);
  EXPECT_FALSE(ss.cohesion_energy_density.value.from_moisture);
  EXPECT_DOUBLE_EQ(ss.cohesion_energy_density.value.joule_per_m3, 0.0);
  EXPECT_TRUE(ss.extra.empty());
  EXPECT_EQ(spec.model.effects.value, std::vector<std::string>{"hertz_mindlin"});
}

TEST(GoodCase, MinimalCaseFillAndOutputDefaults) {
  const CaseSpec spec = load_case(test::data_file("minimal.toml"));
  const FillSpec& fill = spec.fills.at(0);
  EXPECT_EQ(fill.name.value, "sand");  // defaults to the material
  EXPECT_EQ(fill.size.value.type, DistributionType::fixed);
  EXPECT_EQ(fill.count->value, 100);
  EXPECT_FALSE(fill.mass.has_value());
  EXPECT_DOUBLE_EQ(fill.start.value, 0.0);
  EXPECT_FALSE(fill.rate.has_value());
  EXPECT_EQ(fill.velocity.value, Vec3::Zero());

  EXPECT_EQ(spec.output.directory.value, "out/minimal");
  EXPECT_DOUBLE_EQ(spec.output.every->value, 1.0 / 100.0);  // 100 frames per run
  EXPECT_FALSE(spec.output.every_steps.has_value());
  EXPECT_EQ(spec.output.fields.value.size(), 6u);
  EXPECT_FALSE(spec.render.enabled.value);
  EXPECT_EQ(spec.render.camera.value.preset, "iso");
  EXPECT_EQ(spec.render.color_by.value, ColorBy::material);
  EXPECT_TRUE(spec.analyses.empty());
}

TEST(GoodCase, ValuesRememberTheirLines) {
  const CaseSpec spec = load_case(test::data_file("minimal.toml"));
  EXPECT_EQ(spec.simulation.duration.line, 3);
  EXPECT_EQ(spec.materials.at(0).line, 5);
  EXPECT_EQ(spec.materials.at(0).density.line, 7);
  EXPECT_EQ(spec.materials.at(0).moisture.line, kFromDefault);
  EXPECT_EQ(spec.interactions.at(0).restitution.line, 13);
  const InputError e = spec.error_at(spec.materials.at(0).density.line, "materials[sand].density",
                                     "too light for the time step");
  EXPECT_EQ(std::string(e.what()),
            spec.source_file.string() + ":7: materials[sand].density: too light for the time step");
}

TEST(GoodCase, FullCaseConvertsToSi) {
  const CaseSpec spec = load_case(test::data_file("full.toml"), {}, test::test_schema());
  EXPECT_EQ(spec.name.value, "drum_mix");
  EXPECT_DOUBLE_EQ(*spec.simulation.timestep.value, 1.0e-5);
  EXPECT_EQ(spec.simulation.domain->value.min, Vec3(-1.0, -1.0, -1.0));
  EXPECT_DOUBLE_EQ(spec.simulation.settle->after.value, 0.5);

  // G = E / (2 (1 + nu))
  EXPECT_DOUBLE_EQ(spec.materials.at(1).shear_modulus.value, 2.6e8 / (2.0 * 1.3));
  EXPECT_TRUE(spec.interactions.at(0).cohesion_energy_density.value.from_moisture);
  EXPECT_DOUBLE_EQ(spec.interactions.at(1).extra.at("surface_tension").number(), 0.072);
  EXPECT_EQ(spec.model.options.at("rolling_friction").values.at("model").text, "epsd2");
}

TEST(GoodCase, FullCaseBodiesAndMotions) {
  const CaseSpec spec = load_case(test::data_file("full.toml"), {}, test::test_schema());
  EXPECT_EQ(spec.walls.at(0).normal.value, Vec3(0.0, 0.0, 1.0));  // normalised
  const BodySpec& drum = spec.bodies.at(0);
  EXPECT_EQ(drum.mesh.value, test::data_file("tetra.stl"));
  EXPECT_DOUBLE_EQ(meters_per_unit(drum.unit.value), 1e-3);
  EXPECT_DOUBLE_EQ(drum.transform.scale.value, 2.0);
  const MotionSpec& spin = drum.motions.at(0);
  EXPECT_EQ(spin.type, MotionType::rotate);
  EXPECT_DOUBLE_EQ(spin.rad_per_s.value, 30.0 * 2.0 * std::numbers::pi / 60.0);
  EXPECT_EQ(spin.axis.value, Vec3(0.0, 1.0, 0.0));
  EXPECT_TRUE(std::isinf(spin.stop.value));
  const MotionSpec& hinge = spec.bodies.at(1).motions.at(1);
  EXPECT_DOUBLE_EQ(hinge.stop.value, 1.3);
  EXPECT_DOUBLE_EQ(spec.bodies.at(1).flat_angle_deg.value, 1.0);
}

TEST(GoodCase, FullCaseParticlesOutputAndAnalyses) {
  const CaseSpec spec = load_case(test::data_file("full.toml"), {}, test::test_schema());
  const SizeDistribution& normal = spec.fills.at(0).size.value;
  EXPECT_DOUBLE_EQ(normal.min, 0.005 - 3 * 0.0005);  // truncated at mean ± 3 sd
  EXPECT_DOUBLE_EQ(normal.max, 0.005 + 3 * 0.0005);
  EXPECT_EQ(spec.fills.at(1).region.value.body_index, 0);
  EXPECT_TRUE(spec.fills.at(1).region.value.clip.has_value());
  EXPECT_EQ(spec.fills.at(1).name.value, "pebble");

  ASSERT_EQ(spec.particles.size(), 4u);  // one inline, three from particles.csv
  EXPECT_EQ(spec.particles.at(3).material_index, spec.material_index("pebble"));
  EXPECT_EQ(spec.particles.at(3).angular_velocity, Vec3(0.0, 0.0, 3.0));
  EXPECT_EQ(spec.particles.at(3).line, 5);

  EXPECT_EQ(spec.output.every_steps->value, 1000);
  EXPECT_FALSE(spec.output.every.has_value());
  EXPECT_EQ(spec.render.camera.value.preset, "");
  EXPECT_DOUBLE_EQ(spec.render.camera.value.fov_deg, 30.0);
  EXPECT_EQ(spec.analyses.at(0).name.value, "mixing_index");
  EXPECT_EQ(spec.analyses.at(0).options.at("cells").integer, 20);
  EXPECT_EQ(spec.analyses.at(1).at.value, AnalysisAt::every_frame);
  EXPECT_NE(spec.interaction(spec.material_index("steel"), spec.material_index("pebble")), nullptr);
  EXPECT_EQ(spec.interaction(spec.material_index("steel"), spec.material_index("steel")), nullptr);
}

TEST(GoodCase, CaseTextRoundTripsToTheSameSpec) {
  const CaseSpec spec = load_case(test::data_file("full.toml"));
  const CaseSpec again = parse_case(spec.case_text, test::data_file("full.toml"));
  EXPECT_EQ(again.fingerprint(), spec.fingerprint());
  EXPECT_EQ(again.case_text, spec.case_text);
}

constexpr std::string_view kOneParticleCase =
    "[simulation]\nduration = 1.0\n[[materials]]\nname = \"s\"\ndensity = 1.0\n"
    "shear_modulus = 1.0\npoisson_ratio = 0.2\n[[interactions]]\nmaterials = [\"s\", \"s\"]\n"
    "restitution = 1.0\nstatic_friction = 0.0\n[[particles]]\nmaterial = \"s\"\n"
    "diameter = 0.01\nposition = [0, 0, 0]\n";

TEST(GoodCase, CaseFolderNamesACaseToml) {
  const CaseSpec spec = parse_case(kOneParticleCase, "cases/repose_sand/case.toml");
  EXPECT_EQ(spec.name.value, "repose_sand");
  EXPECT_EQ(spec.output.directory.value, "out/repose_sand");
  EXPECT_DOUBLE_EQ(spec.simulation.skin.value, 0.003);
}

TEST(GoodCase, DefaultNameIsUsableInSetPaths) {
  EXPECT_EQ(parse_case(kOneParticleCase, "runs/v1.2 test.toml").name.value, "v1_2_test");
}

}  // namespace
}  // namespace wetmix::casefile

namespace wetmix::casefile {
namespace {

// The complete example of docs/case-format.md is a valid case (its mesh replaced by tetra.stl).
TEST(GoodCase, DocumentedExampleIsValid) {
  std::ifstream in(std::filesystem::path(WETMIX_SOURCE_DIR) / "docs" / "case-format.md");
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto heading = doc.find("## A complete example");
  ASSERT_NE(heading, std::string::npos);
  const auto begin = doc.find("```toml\n", heading) + 8;
  std::string example = doc.substr(begin, doc.find("```", begin) - begin);
  example.replace(example.find("drum.stl"), 8, "tetra.stl");
  const CaseSpec spec = parse_case(example, test::data_file("example.toml"));
  EXPECT_NO_THROW(validate_effects(spec, test::test_schema()));
  EXPECT_EQ(spec.fills.size(), 2u);
  EXPECT_DOUBLE_EQ(spec.output.every->value, 0.02);
}

}  // namespace
}  // namespace wetmix::casefile
