#pragma once
// The runs of a diagnosis (internal to diagnose.cpp): one model evaluation = the case with some
// overrides at every measured condition × seed, with conditions that cannot change the result
// (the moisture, when nothing in the model reads it) collapsed to one run set; every run of
// every evaluation deduplicated by its cache key and executed in one batch.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "validate/measurements.hpp"
#include "validate/run_plan.hpp"
#include "validate/statistics.hpp"
#include "validate/study.hpp"

namespace wetmix::validate {

struct ModelEvaluation {
  std::vector<std::string> overrides;  // applied after the study's fixed overrides
  int replicates = 1;
  bool reads_moisture = true;
  std::vector<std::size_t> group_of_point;     // measured point -> run group
  std::vector<std::vector<std::size_t>> runs;  // group -> indices into DiagnosisRuns::runs
};

class DiagnosisRuns {
 public:
  DiagnosisRuns(const Study& study, std::vector<MeasuredPoint> measured,
                std::filesystem::path output_dir);
  // Plans one evaluation; returns its index.
  std::size_t add(std::vector<std::string> overrides, int replicates, bool reads_moisture);
  int uncached() const;
  int total() const { return static_cast<int>(runs_.size()); }
  // Runs what is not cached, `slots.jobs` at a time; returns how many ran.
  int execute(RunSlots slots);
  // The simulated spread at every measured point of evaluation E (after execute).
  std::vector<Spread> spreads(std::size_t e) const;
  // The observable of every seed at every measured point of evaluation E (after execute).
  std::vector<std::vector<double>> values(std::size_t e) const;
  const ModelEvaluation& evaluation(std::size_t e) const { return evaluations_[e]; }

 private:
  Study study_;
  std::vector<MeasuredPoint> measured_;
  std::filesystem::path output_dir_, wetmix_;
  std::string executable_hash_;
  std::vector<ModelEvaluation> evaluations_;
  std::vector<PlannedRun> runs_;
  std::map<std::string, std::size_t> index_of_key_;  // the same run asked for twice runs once
  std::vector<double> observables_;
};

}  // namespace wetmix::validate
