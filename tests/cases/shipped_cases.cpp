#include "shipped_cases.hpp"

#include <filesystem>

#include "case/effect_schema.hpp"
#if WETMIX_CASES_EFFECT_SCHEMA
#include "app/effect_schema.hpp"
#endif

namespace wetmix::tests::cases {

std::vector<std::string> shipped_case_names() {
  return {"repose_pebble", "repose_sand", "mixer", "quickstart"};
}

casefile::CaseSpec load_shipped(const std::string& name) {
  const auto file = std::filesystem::path(WETMIX_SOURCE_DIR) / "cases" / name / "case.toml";
#if WETMIX_CASES_EFFECT_SCHEMA
  static const casefile::EffectSchema schema = app::effect_schema();
  return casefile::load_case(file, {}, schema);
#else
  return casefile::load_case(file);
#endif
}

bool validates_effects() {
  return WETMIX_CASES_EFFECT_SCHEMA != 0;
}

}  // namespace wetmix::tests::cases
