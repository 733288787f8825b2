// The shipped cases and how the tests load them.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "case/case_spec.hpp"

namespace wetmix::tests::cases {

// Folder names under cases/ that hold a case.toml.
std::vector<std::string> shipped_case_names();

// cases/<name>/case.toml through casefile::load_case, validated against the app's effect schema
// when the build has src/models (WETMIX_CASES_EFFECT_SCHEMA), else by the case library alone.
casefile::CaseSpec load_shipped(const std::string& name);

// Test-name suffix of a parameterised test over shipped_case_names().
inline std::string case_test_name(const ::testing::TestParamInfo<std::string>& info) {
  return info.param;
}

// True when load_shipped validates effect keys and options.
bool validates_effects();

}  // namespace wetmix::tests::cases
