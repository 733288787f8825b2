// Checks across sections: duplicate names, interaction pairs, defaults derived from others.
#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <tuple>

#include "case/sections.hpp"

namespace wetmix::casefile {
namespace {

// Reports the second use of a name; `names` holds (name, line, key path of the entry).
void check_unique(const CaseSpec& spec,
                  const std::vector<std::tuple<std::string, int, std::string>>& names) {
  std::map<std::string, int> first_line;
  for (const auto& [name, line, key] : names) {
    auto [it, inserted] = first_line.emplace(name, line);
    if (!inserted) {
      throw spec.error_at(
          line, fmt::format("{}[{}].name", key, name),
          fmt::format("duplicate name \"{}\" (first used at line {})", name, it->second));
    }
  }
}

void check_names(const CaseSpec& spec) {
  std::vector<std::tuple<std::string, int, std::string>> materials, boundaries, fills, analyses;
  for (const auto& m : spec.materials)
    materials.emplace_back(m.name.value, m.name.line, "materials");
  for (const auto& w : spec.walls) boundaries.emplace_back(w.name.value, w.name.line, "walls");
  for (const auto& b : spec.bodies) boundaries.emplace_back(b.name.value, b.name.line, "bodies");
  for (const auto& f : spec.fills) fills.emplace_back(f.name.value, f.line, "fill");
  for (const auto& a : spec.analyses) analyses.emplace_back(a.name.value, a.line, "analysis");
  check_unique(spec, materials);
  check_unique(spec, boundaries);
  check_unique(spec, fills);
  check_unique(spec, analyses);
}

using Pair = std::pair<int, int>;
Pair ordered(int a, int b) {
  return {std::min(a, b), std::max(a, b)};
}

std::set<Pair> check_interaction_duplicates(const CaseSpec& spec) {
  std::map<Pair, int> seen;
  for (const auto& in : spec.interactions) {
    const Pair pair = ordered(in.material_index[0], in.material_index[1]);
    auto [it, inserted] = seen.emplace(pair, in.materials.line);
    if (!inserted) {
      throw spec.error_at(
          in.materials.line, fmt::format("interactions[{}].materials", in.pair_name()),
          fmt::format("duplicate entry for this pair (first at line {})", it->second));
    }
  }
  std::set<Pair> pairs;
  for (const auto& [pair, line] : seen) pairs.insert(pair);
  return pairs;
}

using ErrorAt = std::function<InputError(const std::string&)>;

void require_pair(const CaseSpec& spec, const std::set<Pair>& pairs, int a, int b,
                  const ErrorAt& error_at) {
  if (pairs.contains(ordered(a, b))) return;
  const std::string& na = spec.materials[static_cast<std::size_t>(a)].name.value;
  const std::string& nb = spec.materials[static_cast<std::size_t>(b)].name.value;
  throw error_at(fmt::format(
      "materials {} and {} can meet but no [[interactions]] entry has materials = [\"{}\", \"{}\"]",
      na, nb, na, nb));
}

// Every pair that can meet: particle materials among themselves and with each boundary's.
void check_interaction_pairs(const CaseSpec& spec) {
  const std::set<Pair> pairs = check_interaction_duplicates(spec);
  std::vector<int> particle_materials;
  auto add_particle_material = [&](int m, const ErrorAt& error_at) {
    if (std::find(particle_materials.begin(), particle_materials.end(), m) !=
        particle_materials.end()) {
      return;
    }
    particle_materials.push_back(m);
    for (int other : particle_materials) require_pair(spec, pairs, m, other, error_at);
  };
  for (const auto& f : spec.fills) {
    add_particle_material(f.material_index, [&](const std::string& message) {
      return spec.error_at(f.material.line, fmt::format("fill[{}].material", f.name.value),
                           message);
    });
  }
  for (const auto& p : spec.particles) {
    add_particle_material(p.material_index, [&](const std::string& message) {
      if (!p.file.empty()) return InputError(p.file.string(), p.line, "material", message);
      return spec.error_at(p.line, "particles.material", message);
    });
  }
  auto check_boundary = [&](int material, int line, const std::string& key) {
    for (int m : particle_materials) {
      require_pair(spec, pairs, m, material,
                   [&](const std::string& message) { return spec.error_at(line, key, message); });
    }
  };
  for (const auto& w : spec.walls) {
    check_boundary(w.material_index, w.material.line,
                   fmt::format("walls[{}].material", w.name.value));
  }
  for (const auto& b : spec.bodies) {
    check_boundary(b.material_index, b.material.line,
                   fmt::format("bodies[{}].material", b.name.value));
  }
}

double smallest_diameter(const CaseSpec& spec) {
  double smallest = std::numeric_limits<double>::infinity();
  for (const auto& f : spec.fills) smallest = std::min(smallest, f.size.value.min);
  for (const auto& p : spec.particles) smallest = std::min(smallest, p.diameter);
  return smallest;
}

}  // namespace

void cross_check(TableReader& root, CaseSpec& spec) {
  check_names(spec);
  if (spec.fills.empty() && spec.particles.empty()) {
    throw spec.error_at(kFromDefault, "fill",
                        "the case has no particles: add [[fill]] or [[particles]]");
  }
  check_interaction_pairs(spec);
  toml::table& simulation = *root.normal().get_as<toml::table>("simulation");
  if (spec.simulation.skin.line == kFromDefault) {
    // Default skin 0.3 d_min (docs/case-format.md): rebuilds stay rare, the list short.
    spec.simulation.skin.value = 0.3 * smallest_diameter(spec);
    simulation.insert_or_assign("skin", spec.simulation.skin.value);
  }
  if (spec.output.directory.value.empty()) {
    spec.output.directory.value = "out/" + spec.name.value;
    root.normal().get_as<toml::table>("output")->insert_or_assign("directory",
                                                                  spec.output.directory.value);
  }
}

}  // namespace wetmix::casefile
