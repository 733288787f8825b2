#include "validate/model_description.hpp"

#include <fmt/format.h>

namespace wetmix::validate {
namespace {

void add(std::string& out, const std::string& key, const std::string& value) {
  if (!out.empty()) out += "; ";
  out += key + "=" + value;
}

void add_interactions(std::string& out, const casefile::CaseSpec& spec) {
  for (const auto& in : spec.interactions) {
    const std::string pair = in.pair_name() + ".";
    add(out, pair + "restitution", fmt::format("{}", in.restitution.value));
    add(out, pair + "static_friction", fmt::format("{}", in.static_friction.value));
    if (in.rolling_friction.value != 0.0)
      add(out, pair + "rolling_friction", fmt::format("{}", in.rolling_friction.value));
    const auto& k = in.cohesion_energy_density.value;
    if (k.from_moisture)
      add(out, pair + "cohesion_energy_density", "from_moisture");
    else if (k.joule_per_m3 != 0.0)
      add(out, pair + "cohesion_energy_density", fmt::format("{}", k.joule_per_m3));
    for (const auto& [key, value] : in.extra) add(out, pair + key, casefile::to_toml_text(value));
  }
}

}  // namespace

ModelDescription describe_model(const casefile::CaseSpec& spec) {
  ModelDescription d;
  d.fingerprint = spec.model_fingerprint();
  for (const auto& effect : spec.model.effects.value) {
    if (!d.effects.empty()) d.effects += "+";
    d.effects += effect;
  }
  for (const auto& m : spec.materials)
    if (m.moisture.value != 0.0)
      add(d.parameters, m.name.value + ".moisture", fmt::format("{}", m.moisture.value));
  add_interactions(d.parameters, spec);
  for (const auto& [effect, options] : spec.model.options)
    for (const auto& [key, value] : options.values)
      add(d.parameters, "model." + effect + "." + key, casefile::to_toml_text(value));
  return d;
}

}  // namespace wetmix::validate
