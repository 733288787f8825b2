#include "models/moisture_report.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <type_traits>

namespace wetmix::models {
namespace {

bool name_contains(std::string name, const std::string& word) {
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return name.find(word) != std::string::npos;
}

bool enabled_effect(const std::vector<std::size_t>& enabled, const char* name) {
  const auto index = effect_index(name);
  return index && std::find(enabled.begin(), enabled.end(), *index) != enabled.end();
}

std::string format(const char* pattern, auto... values) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, pattern, values...);
  return buffer;
}

}  // namespace

std::optional<moisture::RegimeTable> regime_table_for(const std::string& name,
                                                      const MaterialProps& props) {
  if (props.is_wall) return std::nullopt;
  if (name_contains(name, "pebble")) return moisture::pebble_regime_table();
  if (name_contains(name, "sand")) return moisture::sand_regime_table();
  // The paper's two grains are 12 mm pebbles and 5 mm sand (§4); 4 mm radius lies between.
  if (props.nominal_radius >= 0.004) return moisture::pebble_regime_table();
  if (props.nominal_radius > 0.0) return moisture::sand_regime_table();
  return std::nullopt;
}

std::vector<std::string> moisture_warnings(const std::vector<NamedMaterial>& materials,
                                           const std::vector<std::size_t>& enabled) {
  const bool cohesion = enabled_effect(enabled, LinearCohesion::name);
  const bool bridge = enabled_effect(enabled, LiquidBridge::name);
  const bool slurry = enabled_effect(enabled, SlurryCohesionLoss::name);
  std::vector<std::string> lines;
  for (const auto& m : materials) {
    const auto table = regime_table_for(m.name, m.props);
    if (!table || !(m.props.moisture > 0.0)) continue;
    const auto regime = moisture::bridge_regime(m.props.moisture, *table);
    std::string beyond;
    if (cohesion && !moisture::linear_cohesion_applicable(m.props.moisture, *table))
      beyond += format("linear_cohesion (up to %g%s)", table->capillary_max,
                       slurry ? "; slurry_cohesion_loss fades its cohesion above" : "");
    if (bridge && regime != moisture::BridgeRegime::pendular)
      beyond += format("%sliquid_bridge (pendular bridges up to %g)", beyond.empty() ? "" : ", ",
                       table->pendular_max);
    if (beyond.empty()) continue;
    const bool pebble = table->capillary_max == moisture::pebble_regime_table().capillary_max;
    lines.push_back(
        format("material %s: moisture %g is in the %s regime (paper §3.1.2, %s table): "
               "beyond the range of %s",
               m.name.c_str(), m.props.moisture, std::string(moisture::to_string(regime)).c_str(),
               pebble ? "pebble" : "sand", beyond.c_str()));
  }
  return lines;
}

std::optional<LinearCohesion::Params> derived_cohesion(const PairModel& pair) {
  std::optional<LinearCohesion::Params> out;
  Effects::for_each([&]<std::size_t I, class Effect>() {
    if constexpr (std::is_same_v<Effect, LinearCohesion>) {
      if (std::get<I>(pair.params).from_moisture) out = std::get<I>(pair.params);
    }
  });
  return out;
}

std::optional<SlurryCohesionLoss::Params> slurry_loss(const PairModel& pair) {
  std::optional<SlurryCohesionLoss::Params> out;
  Effects::for_each([&]<std::size_t I, class Effect>() {
    if constexpr (std::is_same_v<Effect, SlurryCohesionLoss>) {
      if (pair.mask & (EffectMask{1} << I)) out = std::get<I>(pair.params);
    }
  });
  return out;
}

std::string describe_slurry_loss(const SlurryCohesionLoss::Params& p) {
  return format("; slurry_cohesion_loss: w - w_t = %.4g, f = %.4g, k in contact = %.4g J/m^3",
                p.excess_moisture, p.retained_fraction, p.retained_fraction * p.cohesion_k);
}

std::string describe_derived_cohesion(const std::string& material_a, const std::string& material_b,
                                      const LinearCohesion::Params& p) {
  if (p.k <= 0.0)
    return format("%s-%s: k = 0 J/m^3 from_moisture (dry pair)", material_a.c_str(),
                  material_b.c_str());
  return format(
      "%s-%s: k = %.4g J/m^3 from_moisture (V_b = %.4g m^3, F_bridge = %.4g N, delta_ref = %.4g m, "
      "R* = %.4g m)",
      material_a.c_str(), material_b.c_str(), p.k, p.bridge_volume, p.bridge_force,
      p.reference_overlap, p.reference_radius);
}

}  // namespace wetmix::models
