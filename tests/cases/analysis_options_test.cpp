// The [[analysis]] options of every shipped case are accepted by the analysis library (the case
// library leaves them to it), converted to JSON the way the app does.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/body_load.hpp"
#include "analysis/input_error.hpp"
#include "analysis/options_json.hpp"
#include "shipped_cases.hpp"

namespace cf = wetmix::casefile;
namespace an = wetmix::analysis;
using wetmix::tests::cases::case_test_name;
using wetmix::tests::cases::load_shipped;
using wetmix::tests::cases::shipped_case_names;

namespace {

nlohmann::json to_json(const cf::Value& v) {
  switch (v.kind) {
    case cf::Value::Kind::boolean:
      return v.boolean;
    case cf::Value::Kind::integer:
      return v.integer;
    case cf::Value::Kind::real:
      return v.real;
    case cf::Value::Kind::string:
      return v.text;
    case cf::Value::Kind::array: {
      nlohmann::json a = nlohmann::json::array();
      for (const auto& item : v.items) a.push_back(to_json(item));
      return a;
    }
    case cf::Value::Kind::table: {
      nlohmann::json t = nlohmann::json::object();
      for (const auto& f : v.fields) t[f.key] = to_json(f.value);
      return t;
    }
  }
  return nullptr;
}

void parse_options(const cf::AnalysisSpec& a, const std::vector<std::string>& materials) {
  nlohmann::json options = nlohmann::json::object();
  for (const auto& [key, value] : a.options) options[key] = to_json(value);
  switch (a.type.value) {
    case cf::AnalysisType::angle_of_repose:
      an::angle_of_repose_options(options, materials);
      break;
    case cf::AnalysisType::sampler_smh:
      an::sampler_options(options, materials);
      break;
    case cf::AnalysisType::mixing_index:
      an::mixing_index_options(options, materials);
      break;
    case cf::AnalysisType::kinetic_energy:
      an::kinetic_energy_options(options);
      break;
    case cf::AnalysisType::body_load:
      an::body_load_options(options);
      break;
  }
}

class ShippedCaseAnalyses : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(ShippedCaseAnalyses, OptionsParse) {
  const cf::CaseSpec spec = load_shipped(GetParam());
  std::vector<std::string> materials;
  for (const auto& m : spec.materials) materials.push_back(m.name.value);
  for (const auto& a : spec.analyses) {
    try {
      parse_options(a, materials);
    } catch (const an::InputError& e) {
      ADD_FAILURE() << "analysis " << a.name.value << " (line " << a.line << "): " << e.what();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, ShippedCaseAnalyses, ::testing::ValuesIn(shipped_case_names()),
                         case_test_name);
