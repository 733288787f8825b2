// Runs the case's [[analysis]] entries on the simulation's state: those marked "every_frame"
// at each output frame (kept as time series), the rest at the end. A body_load is always a
// series (one step's load means little alone); at the end it adds its means over from–to.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "case/case_spec.hpp"
#include "core/simulation.hpp"

namespace wetmix::app {

nlohmann::json to_json(const casefile::Value& value);

class AnalysisRunner {
 public:
  // Parses every analysis's options now, so bad options fail before the run
  // (casefile::InputError with the entry's line).
  explicit AnalysisRunner(const casefile::CaseSpec& spec);
  void on_frame(double time, const core::Simulation& sim);
  // Results of every analysis under its name; series as {time: [...], value: [...]}.
  // `new_frame`: the final state is not yet in the series (no frame at this step).
  nlohmann::json finish(double time, const core::Simulation& sim, bool new_frame);
  nlohmann::json series() const { return series_; }
  void restore_series(nlohmann::json s) { series_ = std::move(s); }

 private:
  struct Entry {
    casefile::AnalysisType type;
    std::string name;
    bool every_frame;
    nlohmann::json options;
    int line;
  };
  const casefile::CaseSpec& spec_;
  std::vector<std::string> material_names_;
  std::vector<Entry> entries_;
  nlohmann::json series_ = nlohmann::json::object();

  nlohmann::json evaluate(const Entry& e, const core::Simulation& sim) const;
  nlohmann::json body_load(const Entry& e, const core::Simulation& sim) const;
  nlohmann::json body_load_means(const Entry& e) const;
};

}  // namespace wetmix::app
