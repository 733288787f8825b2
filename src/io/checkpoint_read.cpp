// load_checkpoint: refuse what does not fit the Simulation, then restore.
#include <fmt/format.h>

#include "io/checkpoint.hpp"
#include "io/checkpoint_layout.hpp"
#include "io/frame_layout.hpp"
#include "io/hdf5_file.hpp"
#include "io/io_error.hpp"
#include "io/state_bytes.hpp"

namespace wetmix::io {

namespace fs = std::filesystem;
namespace cl = checkpoint_layout;
using core::Vec3;

namespace {

// A checkpoint that does not belong to this Simulation: names both values.
[[noreturn]] void refuse(const fs::path& path, const std::string& key, const std::string& what,
                         const std::string& stored, const std::string& current) {
  throw IoError(
      path.string(), key,
      fmt::format("{}: '{}' in the checkpoint, '{}' for this run", what, stored, current));
}

std::string joined(const std::vector<std::string>& names) {
  return fmt::format("{}", fmt::join(names, ", "));
}

void check_fits(const fs::path& path, hid_t root, const core::Simulation& sim,
                const RunState& run) {
  const auto fingerprint = h5::read_string_attribute(root, layout::kFingerprint);
  if (fingerprint != run.fingerprint)
    refuse(path, layout::kFingerprint, "checkpoint of a different case", fingerprint,
           run.fingerprint);
  std::vector<std::string> names;
  for (const auto& m : sim.materials()) names.push_back(m.name);
  const auto stored_names = h5::read_strings(root, layout::kMaterials);
  if (stored_names.size() != names.size())
    refuse(path, layout::kMaterials, "material count differs", std::to_string(stored_names.size()),
           std::to_string(names.size()));
  if (stored_names != names)
    refuse(path, layout::kMaterials, "materials differ", joined(stored_names), joined(names));
  const auto walls = h5::read_attribute<std::uint32_t>(root, "wall_count");
  if (walls != sim.walls().size())
    refuse(path, "wall_count", "wall count differs", std::to_string(walls),
           std::to_string(sim.walls().size()));
  const double dt = h5::read_attribute<double>(root, "dt");
  if (dt != sim.dt())
    refuse(path, "dt", "time step differs", fmt::format("{:.17g}", dt),
           fmt::format("{:.17g}", sim.dt()));
  const auto signature = h5::read_string_attribute(root, "history_signature");
  const auto size = h5::read_attribute<std::uint64_t>(root, "history_sizeof");
  if (signature != cl::history_signature() || size != cl::history_sizeof())
    refuse(path, "history_signature", "contact-history layout differs (another wetmix build)",
           fmt::format("{} [{} B]", signature, size),
           fmt::format("{} [{} B]", cl::history_signature(), cl::history_sizeof()));
  const auto slots = h5::read_attribute<std::uint32_t>(root, "wall_slots_per_particle");
  if (slots != core::Simulation::kWallSlots)
    refuse(path, "wall_slots_per_particle", "wall slots per particle differ", std::to_string(slots),
           std::to_string(core::Simulation::kWallSlots));
  if (sim.particles().size() != 0)
    throw IoError(path.string(), cl::kParticles,
                  "the simulation to resume into already has particles");
}

void read_vec3(hid_t g, const char* name, std::size_t n, std::vector<Vec3>& out) {
  out.resize(n);
  h5::read_array(g, name, h5::rows_data(out), {n, 3});
}

template <class T>
void read_1d(hid_t g, const char* name, std::size_t n, std::vector<T>& out) {
  out.resize(n);
  h5::read_array(g, name, out.data(), {n});
}

void read_particles(hid_t root, core::ParticleStore& p) {
  h5::Handle g = h5::open_group(root, cl::kParticles);
  p.id = h5::read_vector<std::uint32_t>(g.get(), "id");
  const std::size_t n = p.id.size();
  read_vec3(g.get(), "position", n, p.position);
  read_vec3(g.get(), "velocity", n, p.velocity);
  read_vec3(g.get(), "omega", n, p.omega);
  p.velocity_predicted = p.velocity;  // dead until the next drift sets them (checkpoint_write)
  p.omega_predicted = p.omega;
  read_vec3(g.get(), "force", n, p.force);
  read_vec3(g.get(), "torque", n, p.torque);
  read_vec3(g.get(), "rolling_torque", n, p.rolling_torque);
  for (const auto& [name, values] : {std::pair{"rolling_resistance", &p.rolling_resistance},
                                     {"radius", &p.radius},
                                     {"mass", &p.mass},
                                     {"inertia", &p.inertia},
                                     {"inv_mass", &p.inv_mass},
                                     {"inv_inertia", &p.inv_inertia}})
    read_1d(g.get(), name, n, *values);
  read_1d(g.get(), "material", n, p.material);
  p.next_id = h5::read_attribute<std::uint32_t>(g.get(), "next_id");
}

template <class Set>
void unpack_states(hid_t g, const char* name, std::size_t n, Set set_state) {
  const std::size_t size = cl::history_packed_size();
  std::vector<std::uint8_t> bytes(n * size);
  h5::read_array(g, name, bytes.data(), {n, size});
  for (std::size_t k = 0; k < n; ++k) {
    models::Effects::States s{};
    unpack(bytes.data() + k * size, s);
    set_state(k, s);
  }
}

void read_pairs(const fs::path& path, hid_t root, std::size_t particles, core::PairList& list) {
  h5::Handle g = h5::open_group(root, cl::kPairs);
  const std::size_t n = h5::read_vector<std::uint8_t>(g.get(), "holds_state").size();
  list.resize(n);
  h5::read_array(g.get(), "holds_state", list.holds_state.data(), {n});
  h5::read_array(g.get(), "pairs", h5::rows_data(list.pairs), {n, 2});
  for (const auto& pair : list.pairs)
    if (pair[0] >= particles || pair[1] >= particles)
      throw IoError(path.string(), "pairs/pairs", "pair index beyond the particle count");
  unpack_states(g.get(), "history", n, [&](std::size_t k, const auto& s) { list.history.set(k, s); });
}

void read_walls(hid_t root, std::size_t particles, std::vector<core::WallSlot>& slots) {
  h5::Handle g = h5::open_group(root, cl::kWalls);
  const std::size_t n = particles * core::Simulation::kWallSlots;
  std::vector<std::int32_t> wall;
  std::vector<Vec3> normal;
  read_1d(g.get(), "slot_wall", n, wall);
  read_vec3(g.get(), "slot_normal", n, normal);
  slots.assign(n, core::WallSlot{});
  for (std::size_t k = 0; k < n; ++k) slots[k].wall = wall[k], slots[k].normal = normal[k];
  unpack_states(g.get(), "slot_state", n,
                [&](std::size_t k, const auto& s) { slots[k].state = s; });
}

void read_run(const fs::path& path, hid_t root, RunState& run) {
  h5::Handle g = h5::open_group(root, cl::kRun);
  const auto number_keys = h5::read_strings(g.get(), "number_keys");
  const auto numbers = h5::read_vector<double>(g.get(), "number_values");
  const auto text_keys = h5::read_strings(g.get(), "text_keys");
  const auto texts = h5::read_strings(g.get(), "text_values");
  if (numbers.size() != number_keys.size() || texts.size() != text_keys.size())
    throw IoError(path.string(), cl::kRun, "keys and values differ in count");
  run.values.clear();
  for (std::size_t k = 0; k < numbers.size(); ++k) run.values[number_keys[k]] = numbers[k];
  for (std::size_t k = 0; k < texts.size(); ++k) run.values[text_keys[k]] = texts[k];
}

}  // namespace

void load_checkpoint(const fs::path& path, core::Simulation& sim, RunState& run) {
  h5::Handle file = h5::open_file(path.string(), false);
  const hid_t root = file.get();
  check_fits(path, root, sim, run);
  // Everything is read before anything is restored: a bad file leaves sim untouched.
  core::ParticleStore particles;
  read_particles(root, particles);
  core::PairList pairs;
  read_pairs(path, root, particles.size(), pairs);
  std::vector<core::WallSlot> slots;
  read_walls(root, particles.size(), slots);
  std::vector<Vec3> reference;
  read_vec3(root, "reference_positions", h5::shape(root, "reference_positions").at(0), reference);
  RunState loaded{run.fingerprint, {}};
  read_run(path, root, loaded);
  const double skin = h5::read_attribute<double>(root, "skin");
  const double time = h5::read_attribute<double>(root, "time");
  const auto steps = h5::read_attribute<std::uint64_t>(root, "step_count");

  sim.particles() = std::move(particles);
  sim.pair_list() = std::move(pairs);
  sim.wall_slots() = std::move(slots);
  sim.reference_positions() = std::move(reference);
  run = std::move(loaded);
  sim.set_skin(skin);
  sim.resume_at(time, steps);
}

}  // namespace wetmix::io
