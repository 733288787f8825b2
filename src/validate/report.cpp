#include "validate/report.hpp"

#include <fmt/format.h>

#include <map>
#include <nlohmann/json.hpp>

#include "validate/atomic_file.hpp"

namespace wetmix::validate {
namespace {

std::string plus_minus(const Spread& s) {
  return fmt::format("{:.6g} ± {:.3g}", s.mean, s.sd);
}

std::string table_header(const Comparison& c, bool peer) {
  std::string head = "|", rule = "|";
  for (const auto& column : c.condition_columns) head += " " + column + " |", rule += "---|";
  head += " measured | simulated | rel. error | χ² | result |";
  rule += "---|---|---|---|---|";
  if (peer) head += " peer (EDEM) |", rule += "---|";
  return head + "\n" + rule + "\n";
}

std::string table_row(const PointComparison& p, bool peer) {
  std::string row = "|";
  for (double v : p.point.condition_values) row += fmt::format(" {} |", v);
  row += fmt::format(" {} | {} | {:.4f} | {} | {} |", plus_minus(p.point.measured),
                     plus_minus(p.simulated), p.relative_error,
                     p.chi2 ? fmt::format("{:.3g}", *p.chi2) : "–", p.pass ? "pass" : "**FAIL**");
  if (peer) row += p.peer ? fmt::format(" {:.6g} |", *p.peer) : " – |";
  return row + "\n";
}

// Failing points counted by liquid-bridge regime (keyed by name; the report lists them in the
// regimes' order of moisture).
std::map<std::string, int> failing_by_regime(const Comparison& c) {
  std::map<std::string, int> count;
  for (const auto& p : c.points)
    if (!p.pass && p.regime) ++count[*p.regime];
  return count;
}

// Where the failing points lie in the paper's regimes (§3.1.2). The linear cohesion model is
// the paper's for the pendular to capillary states ("suitable from 0 % to" the capillary bound,
// §3.1.2 and conclusions); failing points beyond it are named as outside the model's range.
std::string regime_summary(const Comparison& c) {
  const auto count = failing_by_regime(c);
  if (count.empty()) return "";
  std::string out = "\nFailing points by liquid-bridge regime:";
  for (const char* regime : {"pendular", "funicular", "capillary", "slurry"})
    if (auto it = count.find(regime); it != count.end())
      out += fmt::format(" {} {},", regime, it->second);
  out.back() = '.';
  out += "\n";
  if (auto it = count.find("slurry"); it != count.end())
    out += fmt::format(
        "\n{} failing point{} in the slurry regime, beyond the capillary state: outside the "
        "range the paper gives the linear cohesion model (§3.1.2). A slurry needs an effect of "
        "its own (docs/adding-an-effect.md).\n",
        it->second, it->second == 1 ? " lies" : "s lie");
  return out;
}

std::string failing_section(const Comparison& c) {
  std::string out = "\n## Failing points\n\n";
  if (c.failing_count() == 0) return out + "None.\n";
  for (const auto& p : c.points) {
    if (p.pass) continue;
    out += fmt::format("- {} (CSV line {}): relative error {:.4f} > tolerance {}",
                       condition_label(c, p), p.point.line, p.relative_error, c.tolerance);
    out += p.regime ? fmt::format("; liquid-bridge regime: {}\n", *p.regime) : "\n";
  }
  return out + regime_summary(c);
}

}  // namespace

std::string comparison_csv(const Comparison& c) {
  std::string out;
  for (const auto& column : c.condition_columns) out += column + ",";
  out += "measured_mean,measured_sd,simulated_mean,simulated_sd,rel_error,pass\n";
  for (const auto& p : c.points) {
    for (double v : p.point.condition_values) out += fmt::format("{},", v);
    out += fmt::format("{},{},{},{},{},{}\n", p.point.measured.mean, p.point.measured.sd,
                       p.simulated.mean, p.simulated.sd, p.relative_error, p.pass ? 1 : 0);
  }
  return out;
}

std::string report_markdown(const Comparison& c, const ReportContext& ctx) {
  std::string out = fmt::format(
      "# Comparison: {}\n\nObservable `{}`; model {}; tolerance {} "
      "(relative); {} runs, {} executed, {} from the cache.\n\n",
      ctx.study_name, ctx.observable, ctx.model_line, c.tolerance, ctx.runs_total,
      ctx.runs_executed, ctx.runs_total - ctx.runs_executed);
  out += table_header(c, ctx.has_peer);
  for (const auto& p : c.points) out += table_row(p, ctx.has_peer);
  out +=
      fmt::format("\n- RMSE: {:.6g}\n- max relative error: {:.4f}\n", c.rmse, c.max_relative_error);
  out += c.chi2_per_point ? fmt::format("- χ² per point: {:.4g}\n", *c.chi2_per_point)
                          : std::string("- χ² per point: undefined (no spread in either)\n");
  out += fmt::format("- failing points: {} of {}\n", c.failing_count(), c.points.size());
  out += "\nχ² of a point = (simulated − measured)² / (s_sim²/n_sim + s_meas²/n_meas).\n";
  return out + failing_section(c);
}

nlohmann::json summary_json(const Comparison& c, const ReportContext& ctx) {
  nlohmann::json j;
  j["observable"] = ctx.observable;
  j["tolerance"] = c.tolerance;
  j["rmse"] = c.rmse;
  j["max_rel_error"] = c.max_relative_error;
  j["chi2_per_point"] = c.chi2_per_point ? nlohmann::json(*c.chi2_per_point) : nlohmann::json();
  j["points"] = c.points.size();
  j["failing_count"] = c.failing_count();
  j["failing_points"] = nlohmann::json::array();
  for (const auto& p : c.points) {
    if (p.pass) continue;
    nlohmann::json f;
    for (std::size_t i = 0; i < c.condition_columns.size(); ++i)
      f["conditions"][c.condition_columns[i]] = p.point.condition_values[i];
    f["measured_mean"] = p.point.measured.mean;
    f["simulated_mean"] = p.simulated.mean;
    f["rel_error"] = p.relative_error;
    if (p.regime) f["regime"] = *p.regime;
    j["failing_points"].push_back(f);
  }
  j["failing_by_regime"] = nlohmann::json::object();
  for (const auto& [regime, n] : failing_by_regime(c)) j["failing_by_regime"][regime] = n;
  j["runs"] = {{"total", ctx.runs_total}, {"executed", ctx.runs_executed}};
  return j;
}

void write_reports(const std::filesystem::path& dir, const Comparison& c,
                   const ReportContext& ctx) {
  write_file_atomic(dir / "comparison.csv", comparison_csv(c));
  write_file_atomic(dir / "report.md", report_markdown(c, ctx));
  write_file_atomic(dir / "summary.json", summary_json(c, ctx).dump(2) + "\n");
}

}  // namespace wetmix::validate
