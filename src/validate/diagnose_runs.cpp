#include "validate/diagnose_runs.hpp"

#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>

#include "case/input_error.hpp"
#include "validate/observable.hpp"
#include "validate/run_cache.hpp"

namespace wetmix::validate {
namespace {

bool is_moisture_path(const std::string& path) {
  return path.rfind("materials.", 0) == 0 && path.size() > 19 &&
         path.compare(path.size() - 9, 9, ".moisture") == 0;
}

// Points that differ only in conditions the model does not read share one group.
std::vector<std::size_t> group_points(const Study& study, const std::vector<MeasuredPoint>& pts,
                                      bool reads_moisture,
                                      std::vector<std::size_t>& representative) {
  std::map<std::vector<double>, std::size_t> seen;
  std::vector<std::size_t> group;
  for (std::size_t p = 0; p < pts.size(); ++p) {
    std::vector<double> key;
    for (std::size_t c = 0; c < study.conditions.size(); ++c)
      if (reads_moisture || !is_moisture_path(study.conditions[c].case_path))
        key.push_back(pts[p].condition_values[c]);
    const auto [it, fresh] = seen.emplace(key, representative.size());
    if (fresh) representative.push_back(p);
    group.push_back(it->second);
  }
  return group;
}

}  // namespace

DiagnosisRuns::DiagnosisRuns(const Study& study, std::vector<MeasuredPoint> measured,
                             std::filesystem::path output_dir)
    : study_(study), measured_(std::move(measured)), output_dir_(std::move(output_dir)) {
  wetmix_ = find_wetmix();
  executable_hash_ = hex16(file_hash(wetmix_));
}

std::size_t DiagnosisRuns::add(std::vector<std::string> overrides, int replicates,
                               bool reads_moisture) {
  ModelEvaluation e{std::move(overrides), replicates, reads_moisture, {}, {}};
  std::vector<std::size_t> representative;
  e.group_of_point = group_points(study_, measured_, reads_moisture, representative);
  std::vector<MeasuredPoint> rep_points;
  for (std::size_t p : representative) rep_points.push_back(measured_[p]);
  Study s = study_;
  s.fixed.insert(s.fixed.end(), e.overrides.begin(), e.overrides.end());
  s.replicates = replicates;
  e.runs.resize(rep_points.size());
  for (PlannedRun& run : plan_runs(s, rep_points, output_dir_, executable_hash_)) {
    const auto [it, fresh] = index_of_key_.emplace(run.key, runs_.size());
    if (fresh) runs_.push_back(run);
    e.runs[run.point].push_back(it->second);
  }
  evaluations_.push_back(std::move(e));
  return evaluations_.size() - 1;
}

int DiagnosisRuns::uncached() const {
  int n = 0;
  for (const auto& r : runs_) n += r.cached ? 0 : 1;
  return n;
}

int DiagnosisRuns::execute(RunSlots slots) {
  int ran = uncached();  // also when some fail: every uncached run was started
  try {
    ran = execute_runs(study_, runs_, wetmix_, slots);
  } catch (const RunFailure& e) {
    // A parameter value the model cannot run (a grain thrown out of the domain on a frictionless
    // floor) makes that design point inadmissible, not the diagnosis impossible.
    std::fprintf(stderr, "diagnose: %s; those design points are left out\n", e.what());
  }
  for (auto& run : runs_) run.cached = true;  // a later round reuses them
  observables_.clear();
  for (const auto& run : runs_) {
    std::ifstream in(run.dir / "summary.json");
    const auto summary = nlohmann::json::parse(in, nullptr, false);
    if (summary.is_discarded() || summary.value("status", "") == "failed") {
      observables_.push_back(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    const auto value = number_at(summary, study_.observable);
    if (!value) {
      const auto line = study_.key_lines.find("study.observable");
      throw casefile::InputError(
          study_.file.string(), line == study_.key_lines.end() ? 0 : line->second,
          "study.observable",
          "no number at '" + study_.observable + "' in " + (run.dir / "summary.json").string());
    }
    observables_.push_back(*value);
  }
  return ran;
}

std::vector<std::vector<double>> DiagnosisRuns::values(std::size_t e) const {
  const ModelEvaluation& ev = evaluations_[e];
  std::vector<std::vector<double>> out;
  for (std::size_t g : ev.group_of_point) {
    out.emplace_back();
    for (std::size_t id : ev.runs[g]) out.back().push_back(observables_.at(id));
  }
  return out;
}

std::vector<Spread> DiagnosisRuns::spreads(std::size_t e) const {
  std::vector<Spread> out;
  for (const auto& v : values(e)) out.push_back(spread_of(v));
  return out;
}

}  // namespace wetmix::validate
