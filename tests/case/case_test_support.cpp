#include "case_test_support.hpp"

namespace wetmix::casefile::test {

std::filesystem::path data_dir() {
  return std::filesystem::path(WETMIX_SOURCE_DIR) / "tests" / "case" / "data";
}

std::filesystem::path bad_cases_dir() {
  return std::filesystem::path(WETMIX_SOURCE_DIR) / "tests" / "case" / "bad_cases";
}

std::filesystem::path data_file(const std::string& name) {
  return data_dir() / name;
}

namespace {

KeySchema choice(std::string key, std::vector<std::string> choices, std::string default_value) {
  KeySchema k;
  k.key = std::move(key);
  k.type = KeyType::string;
  k.choices = std::move(choices);
  k.default_value = Value::of_string(std::move(default_value));
  return k;
}

KeySchema number(std::string key, double min, double max, double default_value) {
  KeySchema k;
  k.key = std::move(key);
  k.type = KeyType::number;
  k.min = min;
  k.max = max;
  k.default_value = Value::of_real(default_value);
  return k;
}

}  // namespace

EffectSchema test_schema() {
  EffectSchema schema;
  schema.effects.push_back({"hertz_mindlin",
                            "Hertz normal, Mindlin tangential",
                            {choice("cap_normal_force", {"elastic", "total"}, "elastic")},
                            {}});
  schema.effects.push_back({"rolling_friction",
                            "rolling resistance torque",
                            {choice("model", {"cdt", "epsd2", "type_a"}, "cdt")},
                            {number("rolling_friction", 0.0, 1.0, 0.0)}});
  schema.effects.push_back(
      {"linear_cohesion", "F = k A", {choice("area", {"hertz", "sjkr", "sjkr2"}, "sjkr")}, {}});
  schema.effects.push_back(
      {"liquid_bridge",
       "capillary bridge force",
       {},
       {number("surface_tension", 0.0, 1.0, 0.0728), number("contact_angle_deg", 0.0, 90.0, 0.0)}});
  return schema;
}

}  // namespace wetmix::casefile::test
