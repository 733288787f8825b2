#pragma once
// checkpoint.h5: the whole state of a run, for `wetmix run --resume`. Loading it
// into a Simulation built from the same case continues the trajectory bit for
// bit (same thread count): every ParticleStore array in its current order, the
// pair list with its contact history, the wall slots, the reference positions
// of the Verlet list, the skin, time and step count.

#include <filesystem>
#include <map>
#include <string>
#include <variant>

#include "core/simulation.hpp"

namespace wetmix::io {

// Run-level state the step loop keeps outside the Simulation (next output
// time, frame index, fill progress, RNG state as text, …).
struct RunState {
  // The case fingerprint. Written with the checkpoint; before a load, set it to
  // the fingerprint of the case being resumed: a different one is refused.
  std::string fingerprint;
  std::map<std::string, std::variant<double, std::string>> values;

  double number(const std::string& key) const;            // IoError if absent or text
  const std::string& text(const std::string& key) const;  // IoError if absent or a number
};

// Writes `path`.tmp and renames it to `path`. Non-const: the Simulation hands
// out its pair list, wall slots and reference positions only by reference.
void write_checkpoint(const std::filesystem::path& path, core::Simulation& sim,
                      const RunState& run);

// Restores into `sim`, built from the same case with no particles yet, then
// calls sim.set_skin and sim.resume_at. Refuses (IoError naming both values) a
// checkpoint whose fingerprint differs from run.fingerprint, whose material
// count or names, wall count, time step, or contact-history layout differ.
// Fills run.values from the file.
void load_checkpoint(const std::filesystem::path& path, core::Simulation& sim, RunState& run);

}  // namespace wetmix::io
