// checkpoint.h5 for `wetmix run --resume`: the simulation state (io) plus the
// run-level state (next frame, fill progress, analysis series) as JSON text.
#pragma once

#include <filesystem>

#include "app/run_state.hpp"
#include "case/case_spec.hpp"
#include "core/simulation.hpp"

namespace wetmix::app {

void save_run_checkpoint(const std::filesystem::path& path, const casefile::CaseSpec& spec,
                         core::Simulation& sim, const RunState& state);
// Restores into a simulation built from the same case with no particles yet.
void load_run_checkpoint(const std::filesystem::path& path, const casefile::CaseSpec& spec,
                         core::Simulation& sim, RunState& state);

}  // namespace wetmix::app
