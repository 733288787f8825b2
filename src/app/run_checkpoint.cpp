#include "app/run_checkpoint.hpp"

#include "io/checkpoint.hpp"

namespace wetmix::app {

void save_run_checkpoint(const std::filesystem::path& path, const casefile::CaseSpec& spec,
                         core::Simulation& sim, const RunState& state) {
  io::RunState run;
  run.fingerprint = spec.fingerprint();
  run.values["run_state"] = state.to_json().dump();
  io::write_checkpoint(path, sim, run);
}

void load_run_checkpoint(const std::filesystem::path& path, const casefile::CaseSpec& spec,
                         core::Simulation& sim, RunState& state) {
  io::RunState run;
  run.fingerprint = spec.fingerprint();
  io::load_checkpoint(path, sim, run);
  state = RunState::from_json(nlohmann::json::parse(run.text("run_state")));
}

}  // namespace wetmix::app
