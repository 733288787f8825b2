// Turns a validated CaseSpec into a ready simulation: materials and the pair
// table, walls and mesh bodies with their motions, explicit particles, the fill
// plan, and the time step (auto = fraction × Rayleigh time, physics.md §6).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app/fill.hpp"
#include "case/case_spec.hpp"
#include "core/simulation.hpp"

namespace wetmix::app {

struct RunSetup {
  std::unique_ptr<core::Simulation> sim;
  std::unique_ptr<FillPlan> fills;
  std::vector<std::string> warnings;  // printed before the run
  std::vector<std::string> notes;     // derived constants worth a line (k from moisture)
  std::vector<int> body_walls;        // wall index of each [[bodies]] entry
  double rayleigh_time = 0.0;         // of the smallest particle
  double contact_time = 0.0;          // Hertz contact time at the characteristic speed
};

// `threads` > 0 overrides [simulation] threads. Explicit [[particles]] are added
// unless the run resumes (the checkpoint holds them). Throws casefile::InputError.
RunSetup build_run(const casefile::CaseSpec& spec, int threads, bool add_particles = true);

}  // namespace wetmix::app
