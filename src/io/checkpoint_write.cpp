// write_checkpoint and RunState's accessors.
#include <fmt/format.h>

#include "io/atomic_write.hpp"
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
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 arrays are written in place");

double RunState::number(const std::string& key) const {
  auto it = values.find(key);
  if (it == values.end() || !std::holds_alternative<double>(it->second))
    throw IoError("run state", key, "no number under this key");
  return std::get<double>(it->second);
}

const std::string& RunState::text(const std::string& key) const {
  auto it = values.find(key);
  if (it == values.end() || !std::holds_alternative<std::string>(it->second))
    throw IoError("run state", key, "no text under this key");
  return std::get<std::string>(it->second);
}

namespace {

void write_vec3(hid_t g, const char* name, const std::vector<Vec3>& v) {
  h5::write_array(g, name, h5::rows_data(v), {v.size(), 3}, false);
}

template <class T>
void write_1d(hid_t g, const char* name, const std::vector<T>& v) {
  h5::write_array(g, name, v.data(), {v.size()}, false);
}

void write_header(hid_t root, const core::Simulation& sim, const RunState& run) {
  h5::write_string_attribute(root, layout::kVersion, WETMIX_VERSION);
  h5::write_string_attribute(root, layout::kFingerprint, run.fingerprint);
  h5::write_attribute(root, "time", sim.time());
  h5::write_attribute(root, "step_count", sim.step_count());
  h5::write_attribute(root, "skin", sim.config().skin);
  h5::write_attribute(root, "dt", sim.dt());
  h5::write_attribute(root, "wall_count", static_cast<std::uint32_t>(sim.walls().size()));
  h5::write_attribute(root, "wall_slots_per_particle",
                      static_cast<std::uint32_t>(core::Simulation::kWallSlots));
  h5::write_string_attribute(root, "history_signature", cl::history_signature());
  h5::write_attribute(root, "history_sizeof", std::uint64_t{cl::history_sizeof()});
  h5::write_attribute(root, "history_packed_size", std::uint64_t{cl::history_packed_size()});
  std::vector<std::string> names;
  for (const auto& m : sim.materials()) names.push_back(m.name);
  h5::write_strings(root, layout::kMaterials, names);
}

void write_particles(hid_t root, const core::ParticleStore& p) {
  h5::Handle g = h5::create_group(root, cl::kParticles);
  write_vec3(g.get(), "position", p.position);
  write_vec3(g.get(), "velocity", p.velocity);
  write_vec3(g.get(), "omega", p.omega);
  // Not velocity_predicted / omega_predicted: each step's drift sets them before
  // any force reads them (Simulation::kick_and_drift), so at a step's end they
  // are dead; a resume sets them to the velocities (load_checkpoint).
  write_vec3(g.get(), "force", p.force);
  write_vec3(g.get(), "torque", p.torque);
  write_vec3(g.get(), "rolling_torque", p.rolling_torque);
  for (const auto& [name, values] : {std::pair{"rolling_resistance", &p.rolling_resistance},
                                     {"radius", &p.radius},
                                     {"mass", &p.mass},
                                     {"inertia", &p.inertia},
                                     {"inv_mass", &p.inv_mass},
                                     {"inv_inertia", &p.inv_inertia}})
    write_1d(g.get(), name, *values);
  write_1d(g.get(), "material", p.material);
  write_1d(g.get(), "id", p.id);
  h5::write_attribute(g.get(), "next_id", p.next_id);
}

template <class Get>
std::vector<std::uint8_t> pack_states(std::size_t n, Get state_of) {
  const std::size_t size = cl::history_packed_size();
  std::vector<std::uint8_t> bytes(n * size);
  for (std::size_t k = 0; k < n; ++k) pack(state_of(k), bytes.data() + k * size);
  return bytes;
}

void write_pairs(hid_t root, const core::PairList& list) {
  h5::Handle g = h5::create_group(root, cl::kPairs);
  h5::write_array(g.get(), "pairs", h5::rows_data(list.pairs), {list.size(), 2}, false);
  const auto bytes = pack_states(list.size(), [&](std::size_t k) { return list.history.get(k); });
  h5::write_array(g.get(), "history", bytes.data(), {list.size(), cl::history_packed_size()},
                  false);
  write_1d(g.get(), "holds_state", list.holds_state);
}

void write_walls(hid_t root, const std::vector<core::WallSlot>& slots) {
  h5::Handle g = h5::create_group(root, cl::kWalls);
  std::vector<std::int32_t> wall(slots.size());
  std::vector<Vec3> normal(slots.size());
  for (std::size_t k = 0; k < slots.size(); ++k)
    wall[k] = slots[k].wall, normal[k] = slots[k].normal;
  write_1d(g.get(), "slot_wall", wall);
  write_vec3(g.get(), "slot_normal", normal);
  const auto bytes = pack_states(slots.size(), [&](std::size_t k) { return slots[k].state; });
  h5::write_array(g.get(), "slot_state", bytes.data(), {slots.size(), cl::history_packed_size()},
                  false);
}

void write_run(hid_t root, const RunState& run) {
  h5::Handle g = h5::create_group(root, cl::kRun);
  std::vector<std::string> number_keys, text_keys, texts;
  std::vector<double> numbers;
  for (const auto& [key, value] : run.values) {
    if (const double* x = std::get_if<double>(&value)) {
      number_keys.push_back(key);
      numbers.push_back(*x);
    } else {
      text_keys.push_back(key);
      texts.push_back(std::get<std::string>(value));
    }
  }
  h5::write_strings(g.get(), "number_keys", number_keys);
  write_1d(g.get(), "number_values", numbers);
  h5::write_strings(g.get(), "text_keys", text_keys);
  h5::write_strings(g.get(), "text_values", texts);
}

}  // namespace

void write_checkpoint(const fs::path& path, core::Simulation& sim, const RunState& run) {
  const fs::path tmp = tmp_path(path);
  try {
    h5::Handle file = h5::create_file(tmp.string());
    write_header(file.get(), sim, run);
    write_particles(file.get(), sim.particles());
    write_pairs(file.get(), sim.pair_list());
    write_walls(file.get(), sim.wall_slots());
    write_vec3(file.get(), "reference_positions", sim.reference_positions());
    write_run(file.get(), run);
    h5::close_file(file);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
  commit_file(tmp, path);
}

}  // namespace wetmix::io
