#pragma once
// The written results of a compare: comparison.csv, report.md and summary.json.

#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "validate/comparison.hpp"

namespace wetmix::validate {

struct ReportContext {
  std::string study_name;  // the study file's name
  std::string observable;  // the summary.json path compared
  std::string model_line;  // effects and fingerprint, for the report's header
  bool has_peer = false;
  int runs_total = 0, runs_executed = 0;
};

// condition columns, measured_mean, measured_sd, simulated_mean, simulated_sd, rel_error, pass.
std::string comparison_csv(const Comparison& comparison);
// A Markdown report: the table, the failing points with their regimes, RMSE, max relative
// error, χ² per point and the peer's values when given.
std::string report_markdown(const Comparison& comparison, const ReportContext& context);
// rmse, max_rel_error, chi2_per_point (null when undefined), failing points, counts.
nlohmann::json summary_json(const Comparison& comparison, const ReportContext& context);

// Writes the three files into DIR (through temporary names).
void write_reports(const std::filesystem::path& dir, const Comparison& comparison,
                   const ReportContext& context);

}  // namespace wetmix::validate
