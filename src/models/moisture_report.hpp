// What a run logs about moisture: the liquid-bridge regime warnings of paper §3.1.2 (the linear
// cohesion model holds up to the capillary regime; bridges are pendular only in the first one)
// and the cohesion energy densities derived "from_moisture", per material pair.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "models/registry.hpp"
#include "moisture/regime.hpp"

namespace wetmix::models {

struct NamedMaterial {
  std::string name;
  MaterialProps props;
};

// The paper's regime table for a material: "pebble" in the name (any case) → pebble table,
// else "sand" → sand table, else by nominal radius: ≥ 4 mm → pebble (the paper's 12 mm grains),
// > 0 → sand (its 5 mm grains). Walls and materials without particles (no name match, radius 0)
// have none.
std::optional<moisture::RegimeTable> regime_table_for(const std::string& name,
                                                      const MaterialProps& props);

// One line per wet particle material whose moisture is beyond the range of an enabled moisture
// effect (registry indices): linear_cohesion beyond the capillary regime (slurry; said to be faded
// when slurry_cohesion_loss is enabled), liquid_bridge beyond the pendular regime (funicular,
// capillary, slurry: bridges merge). Names the regime.
std::vector<std::string> moisture_warnings(const std::vector<NamedMaterial>& materials,
                                           const std::vector<std::size_t>& enabled);

// The same for any material type with .name and .props (core::Material).
template <class Material>
std::vector<std::string> moisture_warnings(const std::vector<Material>& materials,
                                           const std::vector<std::size_t>& enabled) {
  std::vector<NamedMaterial> named;
  for (const auto& m : materials) named.push_back({m.name, m.props});
  return moisture_warnings(named, enabled);
}

// The linear-cohesion constants of a pair when k came "from_moisture", else nothing.
std::optional<LinearCohesion::Params> derived_cohesion(const PairModel& pair);

// "sand-pebble: k = 1.03e+06 J/m^3 from_moisture (V_b = ..., F_bridge = ..., delta_ref = ...)".
std::string describe_derived_cohesion(const std::string& material_a, const std::string& material_b,
                                      const LinearCohesion::Params& p);

// The slurry_cohesion_loss constants of a pair when the loss acts on it, else nothing.
std::optional<SlurryCohesionLoss::Params> slurry_loss(const PairModel& pair);

// "; slurry_cohesion_loss: w - w_t = 0.012, f = 0.5488, k in contact = 2.777e+05 J/m^3".
std::string describe_slurry_loss(const SlurryCohesionLoss::Params& p);

// One line per material pair (a <= b) with a derived k, and its slurry loss when it has one;
// `table.get(a, b)` gives its PairModel (core::PairTable).
template <class Material, class Table>
std::vector<std::string> derived_cohesion_lines(const std::vector<Material>& materials,
                                                const Table& table) {
  std::vector<std::string> lines;
  for (std::size_t a = 0; a < materials.size(); ++a)
    for (std::size_t b = a; b < materials.size(); ++b) {
      const PairModel& pair = table.get(static_cast<int>(a), static_cast<int>(b));
      auto p = derived_cohesion(pair);
      if (!p) continue;
      lines.push_back(describe_derived_cohesion(materials[a].name, materials[b].name, *p));
      if (auto loss = slurry_loss(pair)) lines.back() += describe_slurry_loss(*loss);
    }
  return lines;
}

}  // namespace wetmix::models
