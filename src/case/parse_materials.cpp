// [[materials]] and [[interactions]].
#include <fmt/format.h>

#include <algorithm>

#include "case/sections.hpp"

namespace wetmix::casefile {
namespace {

// shear_modulus, or youngs_modulus converted with G = E / (2 (1 + nu)) (physics.md §1).
Sourced<double> read_shear_modulus(TableReader& entry, double poisson_ratio) {
  const bool has_g = entry.has("shear_modulus");
  const bool has_e = entry.has("youngs_modulus");
  if (has_g && has_e) {
    entry.fail("youngs_modulus", "give shear_modulus or youngs_modulus, not both");
  }
  if (!has_e) {
    entry.take("youngs_modulus");
    return entry.number("shear_modulus", positive());
  }
  entry.take("shear_modulus");
  const Sourced<double> e = entry.number("youngs_modulus", positive());
  entry.normal().erase("youngs_modulus");
  const double g = e.value / (2.0 * (1.0 + poisson_ratio));
  entry.normal().insert_or_assign("shear_modulus", g);
  return {g, e.line};
}

MaterialSpec read_material(TableReader& entry) {
  MaterialSpec m;
  m.line = entry.line();
  m.name = read_name(entry);
  entry.rename(fmt::format("materials[{}]", m.name.value));
  m.density = entry.number("density", positive());
  m.poisson_ratio = entry.number("poisson_ratio", open(-1.0, 0.5));
  m.shear_modulus = read_shear_modulus(entry, m.poisson_ratio.value);
  m.moisture = entry.number("moisture", closed_open(0.0, 1.0), 0.0);
  // moisture is the dry-basis mass fraction ω of physics.md §5. Liquid defaults: water at 20 °C
  // (surface tension 0.0728 N/m, density 1000 kg/m³, CRC Handbook of Chemistry and Physics),
  // perfect wetting, and n_c = 6 bridges per particle (physics.md §5), the mean contact number
  // of a random packing of equal spheres (Bernal & Mason 1960). Bridges attract for θ < 90°.
  m.surface_tension = entry.number("surface_tension", non_negative(), 0.0728);
  m.contact_angle_deg = entry.number("contact_angle_deg", closed_open(0.0, 90.0), 0.0);
  m.liquid_density = entry.number("liquid_density", positive(), 1000.0);
  m.coordination_number = entry.number("coordination_number", positive(), 6.0);
  entry.reject_unknown();
  return m;
}

Sourced<std::array<std::string, 2>> read_pair(TableReader& entry) {
  const Sourced<std::vector<std::string>> names = entry.texts("materials");
  if (names.value.size() != 2) {
    entry.fail("materials",
               fmt::format("expected two material names [a, b], got {}", names.value.size()));
  }
  std::array<std::string, 2> sorted{names.value[0], names.value[1]};
  std::sort(sorted.begin(), sorted.end());
  entry.normal().insert_or_assign("materials", toml::array{sorted[0], sorted[1]});
  return {{names.value[0], names.value[1]}, names.line};
}

// cohesion_energy_density = J/m³ (>= 0) or "from_moisture".
Sourced<CohesionEnergyDensity> read_cohesion(TableReader& entry) {
  const toml::node* node = entry.take("cohesion_energy_density");
  if (node != nullptr && node->is_string()) {
    if (node->value<std::string>() != "from_moisture") {
      entry.fail("cohesion_energy_density",
                 fmt::format("expected a number (J/m³) or \"from_moisture\", got \"{}\"",
                             node->value_or(std::string())));
    }
    entry.normal().insert_or_assign("cohesion_energy_density", "from_moisture");
    return {{true, 0.0}, entry.sourced_line(node)};
  }
  const Sourced<double> k = entry.number("cohesion_energy_density", non_negative(), 0.0);
  return {{false, k.value}, k.line};
}

InteractionSpec read_interaction(TableReader& entry, const CaseSpec& spec) {
  InteractionSpec in;
  in.line = entry.line();
  in.materials = read_pair(entry);
  entry.rename(fmt::format("interactions[{}]", in.pair_name()));
  for (int i = 0; i < 2; ++i) {
    in.material_index[i] = resolve_material(entry, spec, "materials", in.materials.value[i]);
  }
  in.restitution = entry.number("restitution", open_closed(0.0, 1.0));
  in.static_friction = entry.number("static_friction", non_negative());
  in.rolling_friction = entry.number("rolling_friction", non_negative(), 0.0);
  in.cohesion_energy_density = read_cohesion(entry);
  for (const std::string& key : entry.unread_keys()) in.extra[key] = entry.generic(key);
  return in;
}

}  // namespace

void read_materials(TableReader& root, CaseSpec& spec) {
  std::vector<TableReader> entries = root.entries("materials");
  if (entries.empty()) root.fail("materials", "at least one [[materials]] entry is required");
  for (TableReader& entry : entries) spec.materials.push_back(read_material(entry));
}

void read_interactions(TableReader& root, CaseSpec& spec) {
  for (TableReader& entry : root.entries("interactions")) {
    spec.interactions.push_back(read_interaction(entry, spec));
  }
}

}  // namespace wetmix::casefile
