// diagnosis.json, diagnosis.md and residuals.png of a diagnosis.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "validate/atomic_file.hpp"
#include "validate/diagnose.hpp"
#include "validate/plots.hpp"

namespace wetmix::validate {
namespace {

// A dimensionless parameter's unit "1" is not written after its value.
std::string unit_text(const std::string& unit) {
  return unit == "1" ? "" : " " + unit;
}

using nlohmann::json;

std::string criterion_name(Criterion c) {
  return c == Criterion::aic ? "AIC" : "BIC";
}

json estimates_json(const CandidateResult& r) {
  json out = json::array();
  for (const auto& e : r.estimates)
    out.push_back({{"key", e.parameter.key},
                   {"unit", e.parameter.unit},
                   {"value", e.value},
                   {"sd", e.sd},
                   {"interval68", {e.low68, e.high68}},
                   {"interval95", {e.low95, e.high95}},
                   {"reaches_bound", e.open_low || e.open_high},
                   {"search_range", {e.parameter.low, e.parameter.high}},
                   {"search_centre", e.parameter.prior_mean},
                   {"search_centre_from_case", e.parameter.prior_from_case},
                   {"log_scale", e.parameter.log_scale},
                   {"case_value", std::isfinite(e.parameter.baseline) ? json(e.parameter.baseline)
                                                                      : json(nullptr)}});
  return out;
}

json candidate_json(const Diagnosis& d, const CandidateResult& r) {
  json points = json::array();
  for (std::size_t p = 0; p < r.points.size(); ++p) {
    const auto& f = r.points[p];
    points.push_back({{"condition", d.condition_labels[p]},
                      {"measured", d.measured[p].measured.mean},
                      {"predicted", f.predicted},
                      {"residual", f.residual},
                      {"sd", std::sqrt(f.variance)},
                      {"relative_error", f.relative_error},
                      {"pass", f.pass}});
  }
  json design = json::array();
  for (const auto& dr : r.design) {
    json values = json::array();
    for (const auto& s : dr.points) values.push_back(s.mean);
    design.push_back({{"value", r.candidate.parameters.front().at(dr.u)}, {"simulated", values}});
  }
  return {{"id", r.candidate.id},
          {"description",
           r.candidate.id == "baseline" ? "the case unchanged" : r.candidate.description()},
          {"effect", r.candidate.effect},
          {"form", r.candidate.form},
          {"scope", r.candidate.id == "baseline" ? "" : to_string(r.candidate.scope)},
          {"control", r.candidate.control},
          {"parameters", estimates_json(r)},
          {"k", r.candidate.parameters.size()},
          {"chi2", r.chi2},
          {"deviance", r.deviance},
          {"aic", r.aic},
          {"bic", r.bic},
          {"delta", r.delta},
          {"failing", r.failing},
          {"points", points},
          {"design", design},
          {"overrides",
           r.candidate.id == "baseline" ? std::vector<std::string>{} : r.candidate.overrides([&] {
             std::vector<double> v;
             for (const auto& e : r.estimates) v.push_back(e.value);
             return v;
           }())}};
}

json left_out_json(const Diagnosis& d) {
  json out = json::array();
  for (const auto& r : d.left_out) out.push_back({{"id", r.candidate.id}, {"why", r.left_out}});
  return out;
}

json diagnosis_json(const Diagnosis& d) {
  json ranked = json::array();
  for (const auto& r : d.ranked) ranked.push_back(candidate_json(d, r));
  const auto& v = d.verdict;
  return {{"study", d.study.file.string()},
          {"case_used", d.case_used.string()},
          {"probe", d.probe},
          {"criterion", criterion_name(d.criterion)},
          {"observable", d.study.observable},
          {"tolerance", d.study.tolerance},
          {"runs", {{"total", d.runs_total}, {"executed", d.runs_executed}}},
          {"seed_scatter_known", d.seed_scatter_known},
          {"seconds", d.seconds},
          {"ranking", ranked},
          {"left_out", left_out_json(d)},
          {"verdict",
           {{"kind", v.kind},
            {"winner", v.winner},
            {"runner_up", v.runner_up},
            {"text", v.text},
            {"separating_measurement", v.separating_measurement},
            {"residual_pattern", v.residual_pattern}}}};
}

std::string parameters_md(const CandidateResult& r) {
  if (r.estimates.empty()) return "—";
  std::string out;
  for (const auto& e : r.estimates)
    out += fmt::format("{} = {:.4g} ± {:.2g}{} (95 %: {:.4g}–{:.4g}{})", e.parameter.key, e.value,
                       e.sd, unit_text(e.parameter.unit), e.low95, e.high95,
                       e.open_low || e.open_high ? ", at bound" : "");
  return out;
}

std::string diagnosis_md(const Diagnosis& d) {
  std::string md = fmt::format("# Diagnosis of {}\n\n", d.study.file.filename().string());
  md += fmt::format(
      "Observable `{}`, {} measured points, tolerance {} (relative). Ranked with "
      "{} on `{}`{}. {} runs ({} executed, the rest from the run cache), {:.0f} s.\n\n",
      d.study.observable, d.measured.size(), d.study.tolerance, criterion_name(d.criterion),
      d.case_used.string(),
      d.probe ? " (the study's probe case; confirm with `wetmix compare` on the full "
                "case)"
              : "",
      d.runs_total, d.runs_executed, d.seconds);
  md += "## Verdict\n\n" + d.verdict.text + "\n\n";
  if (!d.seed_scatter_known)
    md +=
        "**Uncertainty:** the study runs one seed per value (`replicates = 1`), so χ² and the "
        "intervals below hold the measurements' scatter only, not the runs' seed-to-seed "
        "scatter; set `replicates` ≥ 2 in the study to include it.\n\n";
  if (!d.verdict.separating_measurement.empty())
    md += "**What would separate them:** " + d.verdict.separating_measurement + "\n\n";
  md += "**Residual pattern:** " + d.verdict.residual_pattern + "\n\n";
  md += fmt::format(
      "## Ranking\n\n| rank | candidate | fitted | chi² | {} | Δ | failing |\n"
      "|---|---|---|---|---|---|---|\n",
      criterion_name(d.criterion));
  for (std::size_t i = 0; i < d.ranked.size(); ++i) {
    const auto& r = d.ranked[i];
    md += fmt::format(
        "| {} | {} | {} | {:.2f} | {:.2f} | {:.2f} | {}/{} |\n", i + 1,
        r.candidate.id == "baseline" ? "baseline (case unchanged)" : r.candidate.description(),
        parameters_md(r), r.chi2, r.score, r.delta, r.failing, r.points.size());
  }
  if (!d.left_out.empty()) md += "\n**Left out** (the model could not run over their range):\n";
  for (const auto& r : d.left_out)
    md += fmt::format("- {}: {}\n", r.candidate.description(), r.left_out);
  md += "\n## Residuals of the three best and the baseline\n\n| condition | measured |";
  std::vector<const CandidateResult*> shown;
  for (const auto& r : d.ranked)
    if (shown.size() < 3 || r.candidate.id == "baseline") shown.push_back(&r);
  for (const auto* r : shown) md += " " + r->candidate.id + " |";
  md += "\n|---|---|" + std::string(shown.size() * 4, '-') + "\n";
  for (std::size_t p = 0; p < d.measured.size(); ++p) {
    md += fmt::format("| {} | {:.4g} ± {:.2g} |", d.condition_labels[p],
                      d.measured[p].measured.mean, d.measured[p].measured.sd);
    for (const auto* r : shown)
      md += fmt::format(" {:.4g}{} |", r->points[p].predicted, r->points[p].pass ? "" : " ✗");
    md += "\n";
  }
  md +=
      "\nAIC = deviance + 2k, BIC = deviance + k ln n, deviance = Σ r²/v + ln v with v the "
      "measured plus simulated variance of each difference; candidates within 2 of each other "
      "are not told apart. See docs/validation.md.\n";
  return md;
}

void plot_residuals(const Diagnosis& d) {
  std::string data;
  std::vector<const CandidateResult*> shown;
  for (const auto& r : d.ranked)
    if (shown.size() < 4 || r.candidate.id == "baseline") shown.push_back(&r);
  const bool one_condition = d.study.conditions.size() == 1;
  for (const auto* r : shown) {
    for (std::size_t p = 0; p < d.measured.size(); ++p) {
      const double x = one_condition ? d.measured[p].condition_values[0] : double(p + 1);
      data += fmt::format("{} {} {}\n", x, r->points[p].residual / std::sqrt(r->points[p].variance),
                          r->points[p].pass ? 0 : 1);
    }
    data += "\n\n";
  }
  std::string plot = "plot 0 with lines lc rgb '#888888' notitle";
  for (std::size_t i = 0; i < shown.size(); ++i)
    plot += fmt::format(", $d index {} using 1:2 with linespoints pt 7 title '{}'", i,
                        shown[i]->candidate.id);
  const std::string script = fmt::format(
      "$d << EOD\n{}EOD\nset title 'Residuals (model - measurement) / s.d.'\n"
      "set xlabel '{}'\nset ylabel 'standardised residual'\nset key outside right\n{}\n",
      data, one_condition ? d.study.conditions[0].column : "point", plot);
  run_gnuplot(d.output_dir / "residuals.gp", script, d.output_dir / "residuals.png");
}

}  // namespace

void write_diagnosis(const Diagnosis& d) {
  write_file_atomic(d.output_dir / "diagnosis.json", diagnosis_json(d).dump(2) + "\n");
  write_file_atomic(d.output_dir / "diagnosis.md", diagnosis_md(d));
  plot_residuals(d);
}

}  // namespace wetmix::validate
