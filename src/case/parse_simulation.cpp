// [simulation] and the top-level name helpers.
#include <fmt/format.h>

#include <fstream>
#include <iterator>

#include "case/sections.hpp"

namespace wetmix::casefile {
namespace {

// timestep = seconds or "auto" (a fraction of the Rayleigh time step, see rayleigh_fraction).
Sourced<std::optional<double>> read_timestep(TableReader& sim) {
  const toml::node* node = sim.take("timestep");
  if (node == nullptr || (node->is_string() && node->value<std::string>() == "auto")) {
    sim.normal().insert_or_assign("timestep", "auto");
    return {std::nullopt, node == nullptr ? kFromDefault : sim.sourced_line(node)};
  }
  if (node->is_string()) {
    sim.fail("timestep", fmt::format("expected a number of seconds or \"auto\", got \"{}\"",
                                     node->value_or(std::string())));
  }
  const Sourced<double> dt = sim.number("timestep", positive());
  return {dt.value, dt.line};
}

// domain = [[xmin, ymin, zmin], [xmax, ymax, zmax]] or { min = [...], max = [...] }.
std::optional<Sourced<Box>> read_domain(TableReader& sim) {
  const toml::node* node = sim.take("domain");
  if (node == nullptr) return std::nullopt;
  if (node->is_table()) {
    TableReader box_reader = *sim.sub_table("domain");
    const Box box = read_box(box_reader);
    box_reader.reject_unknown();
    return Sourced<Box>{box, box_reader.line()};
  }
  const auto* corners = node->as_array();
  if (corners == nullptr || corners->size() != 2) {
    sim.fail("domain", "expected [[xmin, ymin, zmin], [xmax, ymax, zmax]] or {min, max}");
  }
  toml::table as_table;
  as_table.insert("min", (*corners)[0]);
  as_table.insert("max", (*corners)[1]);
  auto [it, inserted] = sim.normal().insert_or_assign("domain", toml::table{});
  TableReader box_reader(as_table, sim.key_path("domain"), sim.context(), sim.locate(node),
                         *it->second.as_table());
  return Sourced<Box>{read_box(box_reader), sim.sourced_line(node)};
}

std::optional<SettleSpec> read_settle(TableReader& sim) {
  std::optional<TableReader> settle = sim.sub_table("settle");
  if (!settle) return std::nullopt;
  SettleSpec out{settle->number("kinetic_energy_per_particle", positive()),
                 settle->number("after", non_negative(), 0.0)};
  settle->reject_unknown();
  return out;
}

}  // namespace

void read_simulation(TableReader& root, CaseSpec& spec) {
  TableReader sim = root.required_table("simulation");
  SimulationSpec& s = spec.simulation;
  s.line = sim.line();
  s.duration = sim.number("duration", positive());
  s.timestep = read_timestep(sim);
  // 20 % of the Rayleigh time, EDEM's Auto Time Step (physics.md §6).
  s.rayleigh_fraction = sim.number("rayleigh_fraction", open_closed(0.0, 1.0), 0.2);
  s.gravity = sim.vec3("gravity", Vec3(0.0, 0.0, -9.81));
  s.seed = sim.integer("seed", 0, INT64_MAX, 1);
  const Sourced<std::int64_t> threads = sim.integer("threads", 0, 4096, 0);
  s.threads = {static_cast<int>(threads.value), threads.line};
  if (sim.has("skin")) {
    s.skin = sim.number("skin", positive());
  } else {
    sim.take("skin");  // known; the default needs the particle sizes (cross_check)
  }
  s.domain = read_domain(sim);
  // "fail" ends the run (a leak is usually a bug in the case); "remove" drops and counts them
  // (EDEM's domain boundary, LIGGGHTS's `thermo_modify lost ignore`).
  s.lost_particles = sim.text("lost_particles", "fail", {"fail", "remove"});
  if (s.lost_particles.value == "remove" && !s.domain)
    sim.fail("lost_particles", "\"remove\" needs simulation.domain (the box a particle leaves)");
  s.settle = read_settle(sim);
  sim.reject_unknown();
}

Sourced<std::string> read_name(TableReader& entry, std::optional<std::string> fallback) {
  Sourced<std::string> name = entry.text("name", std::move(fallback));
  if (name.value.empty() || name.value.find_first_of(".=[] \t") != std::string::npos) {
    entry.fail("name", fmt::format("\"{}\" is not a usable name (no dots, '=', brackets or spaces;"
                                   " --set paths use it)",
                                   name.value));
  }
  return name;
}

int resolve_material(TableReader& entry, const CaseSpec& spec, std::string_view key,
                     const std::string& material) {
  const int index = spec.material_index(material);
  if (index >= 0) return index;
  std::vector<std::string> names;
  for (const auto& m : spec.materials) names.push_back(m.name.value);
  entry.fail(key,
             fmt::format("unknown material \"{}\" (materials: {})", material, join_names(names)));
}

std::uint64_t fnv1a64(std::string_view bytes) noexcept {
  std::uint64_t hash = 0xcbf29ce484222325ULL;  // FNV-1a 64-bit offset basis
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 0x100000001b3ULL;  // FNV 64-bit prime
  }
  return hash;
}

std::string hex16(std::uint64_t hash) {
  return fmt::format("{:016x}", hash);
}

std::string file_hash(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return hex16(fnv1a64(bytes));
}

}  // namespace wetmix::casefile
