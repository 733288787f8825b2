#include "app/run_checkpoint.hpp"

#include "io/checkpoint.hpp"

namespace wetmix::app {

void save_run_checkpoint(const std::filesystem::path& path, const casefile::CaseSpec& spec,
                         core::Simulation& sim, const RunState& state) {
  io::RunState run;
  run.fingerprint = spec.fingerprint();
  nlohmann::json j = state.to_json();
  j["particles_removed_by_material"] = sim.removed_by_material();
  run.values["run_state"] = j.dump();
  io::write_checkpoint(path, sim, run);
}

void load_run_checkpoint(const std::filesystem::path& path, const casefile::CaseSpec& spec,
                         core::Simulation& sim, RunState& state) {
  io::RunState run;
  run.fingerprint = spec.fingerprint();
  io::load_checkpoint(path, sim, run);
  const nlohmann::json j = nlohmann::json::parse(run.text("run_state"));
  state = RunState::from_json(j);
  sim.set_removed(j.value("particles_removed_by_material", std::vector<std::uint64_t>{}));
}

}  // namespace wetmix::app
