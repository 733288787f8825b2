#pragma once
// `wetmix compare`: the study's case run at every measured condition and compared.

#include <filesystem>

#include "validate/comparison.hpp"
#include "validate/model_description.hpp"
#include "validate/run_plan.hpp"
#include "validate/study.hpp"

namespace wetmix::validate {

struct CompareResult {
  Comparison comparison;
  ModelDescription model;
  std::filesystem::path output_dir;
  int runs_total = 0;
  int runs_executed = 0;  // the rest came from the run cache
};

// Runs every condition × seed (at most `slots.jobs` at once; 0 = all cores) with the run cache in
// OUTPUT_DIR/runs, then writes comparison.csv, report.md, comparison.png and summary.json to
// OUTPUT_DIR (empty = STUDY_DIR/compare), appends a row to STUDY_DIR/ledger.csv and redraws
// STUDY_DIR/error_history.png. Throws casefile::InputError for bad input, RunFailure when a
// run fails and std::runtime_error when a plot cannot be drawn.
CompareResult compare(const Study& study, RunSlots slots = {},
                      const std::filesystem::path& output_dir = {});

}  // namespace wetmix::validate
