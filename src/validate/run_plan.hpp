#pragma once
// The runs of a compare: every condition × seed, with its overrides, cache key and folder.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "validate/measurements.hpp"
#include "validate/study.hpp"

namespace wetmix::validate {

// How many runs at once and how many threads each (0 = the cores over the concurrent runs).
struct RunSlots {
  int jobs = 0;
  int threads = 0;
};

struct PlannedRun {
  std::size_t point = 0;  // index into the measured points
  int seed = 1;
  std::vector<std::string> overrides;  // fixed, then the conditions, then simulation.seed
  std::string key;                     // cache_key of the run
  std::filesystem::path dir;           // OUTPUT/runs/KEY
  bool cached = false;                 // DIR/summary.json of a finished run exists
};

// A run that did not finish (exit code 1 or a crash); what() names its folder and log.
class RunFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The runs for POINTS: seeds 1..replicates per point. Throws casefile::InputError when an
// override is invalid for the case.
std::vector<PlannedRun> plan_runs(const Study& study, const std::vector<MeasuredPoint>& points,
                                  const std::filesystem::path& output_dir,
                                  const std::string& executable_hash);

// Runs every run that is not cached, `slots.jobs` at a time, each as
// `wetmix run CASE --set ... --output DIR --threads T --quiet`, with `--resume` when the run's
// folder holds a checkpoint of an earlier, interrupted attempt (the folder is the cache key, so
// the checkpoint is of the same case, overrides and binary). Returns how many ran. Throws
// RunFailure after all have ended when any failed.
int execute_runs(const Study& study, std::vector<PlannedRun>& runs,
                 const std::filesystem::path& wetmix, RunSlots slots);

// "PATH=VALUE" with the shortest text that reads back as the same double.
std::string number_override(const std::string& path, double value);

}  // namespace wetmix::validate
