// slurry_cohesion_loss as a case sees it: listed by `wetmix effects`, its keys accepted by the
// case schema on the shipped sand case, out-of-range values refused naming the pair and key.
#include <gtest/gtest.h>

#include <filesystem>

#include "app/effect_schema.hpp"
#include "case/input_error.hpp"

using namespace wetmix;

namespace {

const std::filesystem::path kSandCase =
    std::filesystem::path(WETMIX_SOURCE_DIR) / "cases" / "repose_sand" / "case.toml";

// The paper's wettest sand with from_moisture cohesion and the effect enabled.
std::vector<std::string> slurry_sand(const std::string& extra = "") {
  std::vector<std::string> o{
      "materials.sand.moisture=0.121",
      "model.effects=[\"hertz_mindlin\", \"rolling_friction\", \"linear_cohesion\", "
      "\"slurry_cohesion_loss\"]",
      "interactions.sand-sand.cohesion_energy_density=\"from_moisture\""};
  if (!extra.empty()) o.push_back(extra);
  return o;
}

std::string load_error(const std::vector<std::string>& overrides) {
  try {
    casefile::load_case(kSandCase, overrides, app::effect_schema());
  } catch (const casefile::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SlurryCohesionLossSchema, ListedByWetmixEffects) {
  const std::string listing = app::describe_effects();
  EXPECT_NE(listing.find("slurry_cohesion_loss\n"), std::string::npos) << listing;
  EXPECT_NE(listing.find("parameter slurry_decay_width"), std::string::npos);
  EXPECT_NE(listing.find("parameter slurry_threshold"), std::string::npos);
}

TEST(SlurryCohesionLossSchema, ItsKeysAreAcceptedWhenEnabled) {
  EXPECT_EQ(load_error(slurry_sand()), "");
  EXPECT_EQ(load_error(slurry_sand("interactions.sand-sand.slurry_decay_width=0.02")), "");
  EXPECT_EQ(load_error(slurry_sand("interactions.sand-sand.slurry_threshold=0.1")), "");
  // linear_cohesion's options are the ones it reads.
  EXPECT_EQ(load_error(slurry_sand("model.linear_cohesion.area=\"sjkr\"")), "");
}

TEST(SlurryCohesionLossSchema, BadValuesAreRefusedNamingTheKey) {
  for (const char* width : {"0", "-0.01", "0.5"}) {
    const std::string e =
        load_error(slurry_sand(std::string("interactions.sand-sand.slurry_decay_width=") + width));
    EXPECT_NE(e.find("interactions[sand-sand].slurry_decay_width"), std::string::npos) << e;
    EXPECT_NE(e.find("must be in [0.001, 0.2]"), std::string::npos) << e;
  }
  const std::string off = load_error(
      {"materials.sand.moisture=0.121", "interactions.sand-sand.slurry_decay_width=0.02"});
  EXPECT_NE(off.find("used by slurry_cohesion_loss, which is not enabled"), std::string::npos)
      << off;
  const std::string own_option =
      load_error(slurry_sand("model.slurry_cohesion_loss.area=\"sjkr\""));
  EXPECT_NE(own_option.find("unknown option of slurry_cohesion_loss"), std::string::npos)
      << own_option;
}
