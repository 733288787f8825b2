#pragma once
// Shared helpers of the case-library tests: data paths and a hand-made effect schema.

#include <filesystem>
#include <string>

#include "case/effect_schema.hpp"

namespace wetmix::casefile::test {

std::filesystem::path data_dir();       // tests/case/data
std::filesystem::path bad_cases_dir();  // tests/case/bad_cases
std::filesystem::path data_file(const std::string& name);

// hertz_mindlin (option cap_normal_force ∈ {elastic, total}), rolling_friction (option model ∈
// {cdt, epsd2, type_a}; interaction key rolling_friction ∈ [0, 1]), linear_cohesion (option
// area ∈ {hertz, sjkr, sjkr2}), liquid_bridge (interaction keys surface_tension,
// contact_angle_deg).
EffectSchema test_schema();

}  // namespace wetmix::casefile::test
