#include "app/effect_schema.hpp"

#include <fmt/format.h>

#include <set>

#include "models/registry.hpp"

namespace wetmix::app {

namespace {

// The base model's keys are read by the case format itself for every pair; the
// other effects' keys (rolling_friction, cohesion_energy_density, …) are checked
// against the effects enabled.
const std::set<std::string> kBuiltinKeys{"restitution", "static_friction"};

casefile::KeySchema option_schema(const models::OptionInfo& o) {
  casefile::KeySchema k;
  k.key = o.key;
  k.type = casefile::KeyType::string;
  k.choices = o.choices;
  k.default_value = casefile::Value::of_string(o.default_value);
  k.description = o.description;
  return k;
}

casefile::KeySchema parameter_schema(const models::ParameterInfo& p) {
  casefile::KeySchema k;
  k.key = p.key;
  k.type = casefile::KeyType::number;
  k.min = p.min;
  k.max = p.max;
  k.default_value = casefile::Value::of_real(p.default_value);
  k.description = p.description;
  return k;
}

}  // namespace

casefile::EffectSchema effect_schema() {
  casefile::EffectSchema schema;
  for (const auto& info : models::effect_infos()) {
    casefile::EffectInfo e;
    e.name = info.name;
    e.description = info.summary;
    for (const auto& o : info.options) e.options.push_back(option_schema(o));
    for (const auto& p : info.parameters)
      if (!kBuiltinKeys.count(p.key)) e.interaction_keys.push_back(parameter_schema(p));
    schema.effects.push_back(std::move(e));
  }
  return schema;
}

std::string describe_effects() {
  std::string out;
  for (const auto& info : models::effect_infos()) {
    out += fmt::format("{}{}\n  {}\n  equations: {}\n", info.name,
                       info.base_model ? " (base model)" : "", info.summary, info.equations);
    for (const auto& p : info.parameters)
      out += fmt::format(
          "  parameter {:<26} [{}] default {:g}, range [{:g}, {:g}], prior {:g} ± {:g}{}{}\n",
          p.key, p.unit, p.default_value, p.min, p.max, p.prior_mean, p.prior_sd,
          p.log_scale ? ", log scale" : "",
          p.accepts_from_moisture ? ", or \"from_moisture\"" : "");
    for (const auto& o : info.options)
      out += fmt::format("  option    {:<26} one of {{{}}}, default {}: {}\n", o.key,
                         fmt::join(o.choices, ", "), o.default_value, o.description);
  }
  return out;
}

}  // namespace wetmix::app
