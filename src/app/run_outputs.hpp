// Everything a run writes: particles.h5 + particles.xdmf frames, rendered PNG
// frames, checkpoint.h5, summary.json — each through a temporary name.
#pragma once

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/build_run.hpp"
#include "app/run_state.hpp"
#include "case/case_spec.hpp"

namespace wetmix::app {

class RunOutputs {
 public:
  RunOutputs(const casefile::CaseSpec& spec, std::filesystem::path dir, const RunSetup& setup);
  ~RunOutputs();
  // Continues the files of an interrupted run; returns false when there is no checkpoint.
  bool resume(core::Simulation& sim, RunState& state);
  void frame(const core::Simulation& sim, std::int64_t index);
  void checkpoint(core::Simulation& sim, const RunState& state);
  void summary(const nlohmann::json& summary);
  void close();
  const std::filesystem::path& directory() const { return dir_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::filesystem::path dir_;
};

}  // namespace wetmix::app
