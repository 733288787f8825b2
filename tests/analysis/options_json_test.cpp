// Analysis options read from the JSON form of a case's [[analysis]] table.

#include "analysis/options_json.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/input_error.hpp"

namespace wetmix::analysis {
namespace {

const std::vector<std::string> kMaterials{"sand", "pebble", "steel"};

template <class Parse>
std::string error_key(Parse parse) {
  try {
    parse();
  } catch (const InputError& error) {
    return error.key();
  }
  return "no error";
}

TEST(OptionsJson, AngleOfReposeReadsEveryOption) {
  const auto json = nlohmann::json::parse(R"({
    "sectors": 24, "bin_width": 0.012, "shape": "wedge", "strip_width": 0.03,
    "flank_fraction": [0.3, 0.7], "floor_z": 0.01, "material": "pebble",
    "min_particles_per_bin": 2, "hole_depth_diameters": 0.0, "base_radius_quantile": 0.97,
    "axis": [0.1, -0.2], "min_points_per_sector": 4, "min_fitted_sector_fraction": 0.75,
    "min_flank_drop_diameters": 1.0, "min_flank_drop_height_fraction": 0.3,
    "min_r_squared": 0.8})");
  const AngleOfReposeOptions o = angle_of_repose_options(json, kMaterials);
  EXPECT_EQ(o.sectors, 24);
  EXPECT_EQ(o.shape, SectorShape::wedge);
  EXPECT_EQ(o.flank_min_fraction, 0.3);
  EXPECT_EQ(o.flank_max_fraction, 0.7);
  EXPECT_EQ(o.materials, std::vector<int>{1});
  EXPECT_EQ(o.axis, HeapAxis::fixed);
  EXPECT_EQ(o.axis_xy, Eigen::Vector2d(0.1, -0.2));
  EXPECT_EQ(o.hole_depth_diameters, 0.0);
  EXPECT_EQ(o.min_r_squared, 0.8);
}

TEST(OptionsJson, EmptyTableGivesDefaults) {
  const AngleOfReposeOptions o = angle_of_repose_options(nlohmann::json::object(), kMaterials);
  EXPECT_EQ(o.sectors, AngleOfReposeOptions{}.sectors);
  EXPECT_TRUE(o.materials.empty());
  const SamplerOptions s = sampler_options(nlohmann::json::object(), kMaterials);
  EXPECT_EQ(s.nx * s.ny, 20);                          // the paper's 20-cell sampler
  EXPECT_EQ(s.pebble_materials, std::vector<int>{1});  // the material named "pebble"
}

TEST(OptionsJson, SamplerAndMixingIndex) {
  const auto sampler = sampler_options(
      nlohmann::json::parse(R"({"origin": [-0.3, -0.3], "size": [0.6, 0.6], "cells": [3, 2],
        "max_height": 0.2, "pebble_material": "steel", "materials": ["steel", "sand"],
        "empty_cells": "as_zero"})"),
      kMaterials);
  EXPECT_EQ(sampler.nx, 3);
  EXPECT_EQ(sampler.ny, 2);
  EXPECT_EQ(sampler.pebble_materials, std::vector<int>{2});
  EXPECT_EQ(sampler.counted_materials, (std::vector<int>{2, 0}));
  EXPECT_EQ(sampler.empty_cells, EmptyCells::as_zero);
  const auto mixing = mixing_index_options(
      nlohmann::json::parse(R"({"region_min": [0, 0, 0], "region_max": [1, 1, 0.5],
        "cell_size": 0.05, "min_particles_per_cell": 20})"),
      kMaterials);
  EXPECT_EQ(mixing.region_max, Eigen::Vector3d(1, 1, 0.5));
  EXPECT_EQ(mixing.min_particles_per_cell, 20);
}

TEST(OptionsJson, ErrorsNameTheOption) {
  auto parse_angle = [](const char* text) {
    return [text] { angle_of_repose_options(nlohmann::json::parse(text), kMaterials); };
  };
  EXPECT_EQ(error_key(parse_angle(R"({"colour": 1})")), "angle_of_repose.colour");
  EXPECT_EQ(error_key(parse_angle(R"({"sectors": "many"})")), "angle_of_repose.sectors");
  EXPECT_EQ(error_key(parse_angle(R"({"sectors": 0})")), "angle_of_repose.sectors");
  EXPECT_EQ(error_key(parse_angle(R"({"materials": ["mud"]})")), "angle_of_repose.materials");
  EXPECT_EQ(error_key(parse_angle(R"({"axis": "top"})")), "angle_of_repose.axis");
  EXPECT_EQ(error_key(parse_angle(R"({"flank_fraction": [0.5]})")),
            "angle_of_repose.flank_fraction");
  const std::vector<std::string> no_pebble{"sand"};
  EXPECT_EQ(error_key([&] { sampler_options(nlohmann::json::object(), no_pebble); }),
            "sampler_smh.pebble_material");
  EXPECT_EQ(error_key([] {
              sampler_options(nlohmann::json::parse(R"({"cells": [4.5, 5]})"), kMaterials);
            }),
            "sampler_smh.cells");
  EXPECT_EQ(error_key([] { mixing_index_options(nlohmann::json::object(), kMaterials); }),
            "mixing_index.region_min");
  EXPECT_EQ(error_key([] {
              kinetic_energy_options(nlohmann::json::parse(R"({"settle_threshold": -1})"));
            }),
            "kinetic_energy.settle_threshold");
}

TEST(OptionsJson, ErrorTakesCaseLocation) {
  try {
    angle_of_repose_options(nlohmann::json::parse(R"({"sectors": 0})"), kMaterials);
    FAIL() << "no error";
  } catch (const InputError& error) {
    try {
      rethrow_with_location(error, "cases/heap/case.toml", 42);
    } catch (const InputError& located) {
      EXPECT_EQ(std::string(located.what()),
                "cases/heap/case.toml:42: angle_of_repose.sectors: must be between 1 and 360");
      EXPECT_EQ(located.line(), 42);
    }
  }
}

TEST(OptionsJson, KineticEnergyThreshold) {
  const auto o = kinetic_energy_options(nlohmann::json::parse(R"({"settle_threshold": 1e-7})"));
  ASSERT_TRUE(o.settle_threshold.has_value());
  EXPECT_EQ(*o.settle_threshold, 1e-7);
  EXPECT_FALSE(kinetic_energy_options(nlohmann::json::object()).settle_threshold.has_value());
}

}  // namespace
}  // namespace wetmix::analysis
