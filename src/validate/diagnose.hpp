#pragma once
// `wetmix diagnose`: which physical effect the model lacks. Every candidate (candidates.hpp) is
// run at design points over its parameter's range, fitted to the measurements (candidate_fit.hpp)
// and ranked by an information criterion against the unchanged case; the verdict names the
// effect that best explains the misfit, says when candidates cannot be told apart (and which
// measurement would separate them), or that none explains it, with the residual pattern.

#include <filesystem>
#include <string>
#include <vector>

#include "validate/candidate_fit.hpp"
#include "validate/candidates.hpp"
#include "validate/study.hpp"

namespace wetmix::validate {

enum class Criterion { aic, bic };

struct DiagnoseOptions {
  int jobs = 0;                  // parallel runs, 0 = all cores
  int threads = 0;               // per run; 0 = the cores over the concurrent runs
  std::filesystem::path output;  // empty = STUDY_DIR/diagnose
  int budget = 2000;             // most runs to execute (cached runs are free)
  int design_points = 5;         // per fitted parameter, evenly over its range
  int replicates = 1;            // seeds per design point; the baseline uses the study's
  int refine_rounds = 2;         // rounds of design points added around the best fits
  int refine_top = 3;            // candidates refined per round
  Criterion criterion = Criterion::aic;
  bool use_probe = true;  // rank with the study's probe_case when it has one
  bool apply = false;     // write case.diagnosed.toml and study.diagnosed.toml
  // Only these candidates (ids such as "rolling_friction@wall", or effect or parameter names,
  // which select all their scopes); empty = all.
  std::vector<std::string> candidates;
};

struct ParameterEstimate {
  FitParameter parameter;
  double value = 0.0;
  double low68 = 0.0, high68 = 0.0, low95 = 0.0, high95 = 0.0;  // profile intervals
  bool open_low = false, open_high = false;  // the 95 % interval reaches a search bound
  double sd = 0.0;                           // half the 68 % interval
};

struct CandidateResult {
  Candidate candidate;  // id "baseline" with no parameters for the unchanged case
  std::vector<ParameterEstimate> estimates;
  std::vector<PointFit> points;                                          // at the fitted values
  double chi2 = 0.0, deviance = 0.0, aic = 0.0, bic = 0.0, score = 0.0;  // score: the criterion
  double delta = 0.0;                                                    // score − best score
  int failing = 0;
  std::vector<DesignResult> design;  // the simulated response at each design point, by u
  std::string left_out;  // why it could not be fitted (runs failed at all but one value), or ""
};

struct Verdict {
  // "effect", "indistinguishable", "partial", "unexplained", "baseline"
  std::string kind;
  std::string winner;                  // candidate id (kind effect / indistinguishable / partial)
  std::string runner_up;               // candidate id when indistinguishable
  std::string text;                    // the plain-language verdict
  std::string separating_measurement;  // which measurement would separate the top two
  std::string residual_pattern;        // where the remaining misfit is, its sign and trend
};

struct Diagnosis {
  Study study;
  std::filesystem::path case_used;  // the probe case or the study's case
  bool probe = false;
  Criterion criterion = Criterion::aic;
  std::vector<MeasuredPoint> measured;
  std::vector<std::string> condition_labels;  // per point, "moisture=0.01"
  CandidateResult baseline;
  std::vector<CandidateResult> ranked;    // best first, baseline included
  std::vector<CandidateResult> left_out;  // candidates with fewer than two runnable values
  Verdict verdict;
  // Whether the baseline ran with two or more seeds, so the runs' seed-to-seed scatter enters
  // the χ² and the intervals (design runs with one seed borrow it); false with replicates = 1.
  bool seed_scatter_known = false;
  int runs_total = 0, runs_executed = 0;
  double seconds = 0.0;
  std::filesystem::path output_dir;
};

// Runs the diagnosis and writes diagnosis.md, diagnosis.json and residuals.png to the output
// folder (and the diagnosed case and study with options.apply). Throws casefile::InputError for
// bad input or a budget too small, RunFailure when a run fails.
Diagnosis diagnose(const Study& study, const DiagnoseOptions& options);

// True when any point of the baseline has two or more runs (a spread of its own).
bool seed_scatter_known(const std::vector<Spread>& baseline);

// The verdict of ranked results (diagnosis_verdict.cpp).
Verdict judge(const Diagnosis& d);

// diagnosis.md, diagnosis.json, residuals.png (diagnosis_report.cpp).
void write_diagnosis(const Diagnosis& d);

// With the winner enabled at its fitted values: CASE_DIR/<case>.diagnosed.toml (the study's full
// case, not the probe; case.diagnosed.toml for case.toml) and STUDY_DIR/<study>.diagnosed.toml
// naming it; returns the study file.
std::filesystem::path apply_diagnosis(const Diagnosis& d, const CandidateResult& winner);

}  // namespace wetmix::validate
