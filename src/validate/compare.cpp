#include "validate/compare.hpp"

#include <cctype>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "case/case_spec.hpp"
#include "models/registry.hpp"
#include "moisture/regime.hpp"
#include "validate/candidates.hpp"
#include "validate/diagnose_runs.hpp"
#include "validate/ledger.hpp"
#include "validate/mpi_world.hpp"
#include "validate/observable.hpp"
#include "validate/peer.hpp"
#include "validate/plots.hpp"
#include "validate/report.hpp"
#include "validate/run_cache.hpp"
#include "validate/run_plan.hpp"

namespace wetmix::validate {
namespace {

casefile::InputError study_error(const Study& s, const std::string& key, const std::string& msg) {
  const auto line = s.key_lines.find(key);
  return {s.file.string(), line == s.key_lines.end() ? 0 : line->second, key, msg};
}

// Paper §3.1.2 gives regime thresholds for its pebbles and its sand; the name picks the table.
moisture::RegimeTable regime_table(const Study& study, const std::string& material) {
  std::string lower = material;
  for (auto& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (lower.find("pebble") != std::string::npos) return moisture::pebble_regime_table();
  if (lower.find("sand") != std::string::npos) return moisture::sand_regime_table();
  throw study_error(
      study, "study.regime_material",
      "no regime table for '" + material + "' (the name must contain pebble or sand)");
}

// The regime table of study.regime_material, checked against the case before any run.
std::optional<moisture::RegimeTable> regime_table_of(const Study& study,
                                                     const casefile::CaseSpec& spec) {
  if (!study.regime_material) return std::nullopt;
  const std::string& name = *study.regime_material;
  if (spec.material_index(name) < 0)
    throw study_error(study, "study.regime_material", "no material '" + name + "' in the case");
  return regime_table(study, name);
}

void attach_regimes(Comparison& c, const Study& study, const casefile::CaseSpec& spec,
                    const moisture::RegimeTable& table) {
  const std::string& name = *study.regime_material;
  const std::string moisture_path = "materials." + name + ".moisture";
  for (auto& p : c.points) {
    if (p.pass) continue;
    double moisture =
        spec.materials[static_cast<std::size_t>(spec.material_index(name))].moisture.value;
    for (std::size_t k = 0; k < study.conditions.size(); ++k)
      if (study.conditions[k].case_path == moisture_path) moisture = p.point.condition_values[k];
    p.regime = std::string(moisture::to_string(moisture::bridge_regime(moisture, table)));
  }
}

Comparison collect(const Study& study, const std::vector<MeasuredPoint>& points,
                   const std::vector<std::vector<double>>& values) {
  Comparison c;
  c.tolerance = study.tolerance;
  for (const auto& cond : study.conditions) {
    c.condition_paths.push_back(cond.case_path);
    c.condition_columns.push_back(cond.column);
  }
  for (const auto& p : points) c.points.push_back({p});
  for (std::size_t p = 0; p < points.size(); ++p) c.points[p].replicates = values[p];
  evaluate(c);
  return c;
}

void write_outputs(const Study& study, const CompareResult& r) {
  const ReportContext ctx{study.file.filename().string(),
                          study.observable,
                          r.model.effects + " (model fingerprint " + r.model.fingerprint + ")",
                          study.peer.has_value(),
                          r.runs_total,
                          r.runs_executed};
  write_reports(r.output_dir, r.comparison, ctx);
  plot_comparison(r.output_dir, r.comparison, study.observable, study.reference_curve);
  const auto& c = r.comparison;
  const LedgerRow row{iso_time_now(),
                      r.model,
                      c.rmse,
                      c.chi2_per_point.value_or(std::nan("")),
                      c.max_relative_error,
                      c.failing_count(),
                      static_cast<int>(c.points.size())};
  const auto ledger = study.dir / "ledger.csv";
  append_ledger_row(ledger, row);
  plot_error_history(study.dir / "error_history.png", read_ledger(ledger));
}

}  // namespace

CompareResult compare(const Study& study, RunSlots slots, const std::filesystem::path& output_dir) {
  if (slots.jobs <= 0) slots.jobs = cores_for_this_rank();
  CompareResult r;
  r.output_dir = output_dir.empty() ? study.dir / "compare" : output_dir;
  std::filesystem::create_directories(r.output_dir);
  std::vector<std::string> columns;
  for (const auto& cond : study.conditions) columns.push_back(cond.column);
  const auto points = read_measurements(study.measurements, columns, study.value_column);
  const casefile::CaseSpec spec = casefile::load_case(study.case_file, study.fixed);
  r.model = describe_model(spec);
  const auto regimes = regime_table_of(study, spec);
  // Conditions the model cannot read (the moisture of a dry model) share one run set.
  DiagnosisRuns runs(study, points, r.output_dir);
  const auto model =
      runs.add({}, study.replicates, case_reads_moisture(spec, models::effect_infos()));
  r.runs_total = runs.total();
  r.runs_executed = runs.execute(slots);
  r.comparison = collect(study, points, runs.values(model));
  if (regimes) attach_regimes(r.comparison, study, spec, *regimes);
  if (study.peer) attach_peer_values(r.comparison, *study.peer, study.peer_column);
  if (writes_outputs()) write_outputs(study, r);
  return r;
}

}  // namespace wetmix::validate
