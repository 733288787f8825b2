// The verdict of a diagnosis and the description of the misfit that remains.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numeric>

#include "moisture/regime.hpp"
#include "validate/diagnose.hpp"

namespace wetmix::validate {
namespace {

// A dimensionless parameter's unit "1" is not written after its value.
std::string unit_text(const std::string& unit) {
  return unit == "1" ? "" : " " + unit;
}

// Candidates closer than this in AIC/BIC are not told apart: a difference below 2 is "substantial
// support" for both (Burnham & Anderson, Model Selection and Multimodel Inference, 2002, §2.6).
constexpr double kIndistinguishable = 2.0;

double pearson(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n;
  const double my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : 0.0;
}

std::string regime_note(const Diagnosis& d, const std::vector<std::size_t>& failing) {
  if (!d.study.regime_material || d.study.conditions.empty()) return {};
  std::string lower = *d.study.regime_material;
  for (auto& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  const bool pebble = lower.find("pebble") != std::string::npos;
  if (!pebble && lower.find("sand") == std::string::npos) return {};
  const auto table = pebble ? moisture::pebble_regime_table() : moisture::sand_regime_table();
  const std::string path = "materials." + *d.study.regime_material + ".moisture";
  std::string out;
  for (std::size_t c = 0; c < d.study.conditions.size(); ++c) {
    if (d.study.conditions[c].case_path != path) continue;
    for (std::size_t p : failing)
      out += fmt::format(
          "{}{}: {}", out.empty() ? "" : ", ", d.condition_labels[p],
          moisture::to_string(moisture::bridge_regime(d.measured[p].condition_values[c], table)));
  }
  return out.empty() ? out
                     : " Liquid-bridge regime of the failing points (paper §3.1.2): " + out + ".";
}

// "the 3 highest moisture values (>= 0.119)" when the failing points are an end of the range.
std::string range_end_note(const Diagnosis& d, const std::vector<std::size_t>& failing) {
  if (failing.empty() || d.study.conditions.empty() || failing.size() == d.measured.size())
    return {};
  std::vector<double> x;
  for (const auto& m : d.measured) x.push_back(m.condition_values[0]);
  std::vector<double> fx;
  for (std::size_t p : failing) fx.push_back(x[p]);
  const double lo = *std::min_element(fx.begin(), fx.end()),
               hi = *std::max_element(fx.begin(), fx.end());
  const auto passing_between =
      std::count_if(x.begin(), x.end(), [&](double v) { return v >= lo && v <= hi; }) -
      static_cast<long>(failing.size());
  if (passing_between > 0) return {};
  const std::string& col = d.study.conditions[0].column;
  if (hi >= *std::max_element(x.begin(), x.end()))
    return fmt::format(" They are the {} highest {} values (>= {}).", failing.size(), col, lo);
  if (lo <= *std::min_element(x.begin(), x.end()))
    return fmt::format(" They are the {} lowest {} values (<= {}).", failing.size(), col, hi);
  return fmt::format(" They lie together at {} in [{}, {}].", col, lo, hi);
}

std::string describe_residuals(const Diagnosis& d, const CandidateResult& r) {
  std::vector<std::size_t> failing;
  int below = 0, above = 0;
  std::vector<double> x, rel;
  std::string list;
  for (std::size_t p = 0; p < r.points.size(); ++p) {
    const auto& pt = r.points[p];
    (pt.residual < 0 ? below : above) += 1;
    const double m = d.measured[p].measured.mean;
    rel.push_back(m != 0 ? pt.residual / std::abs(m) : pt.residual);
    if (!d.study.conditions.empty()) x.push_back(d.measured[p].condition_values[0]);
    if (pt.pass) continue;
    failing.push_back(p);
    list += fmt::format("{}{} ({} by {:.1f} %)", list.empty() ? "" : ", ", d.condition_labels[p],
                        pt.residual < 0 ? "model low" : "model high", 100.0 * std::abs(rel.back()));
  }
  std::string out = fmt::format(
      "With {}: the model is below the measurements at {} of {} points and "
      "above at {}.",
      r.candidate.id, below, r.points.size(), above);
  out += failing.empty() ? " No point fails." : fmt::format(" {} fail: {}.", failing.size(), list);
  if (x.size() >= 3) {
    const double rho = pearson(x, rel);
    if (std::abs(rho) >= 0.5)
      out += fmt::format(" The relative residual {} with {} (Pearson r = {:.2f}).",
                         rho > 0 ? "grows" : "falls", d.study.conditions[0].column, rho);
    else
      out += fmt::format(" The residual shows no trend with {} (r = {:.2f}).",
                         d.study.conditions[0].column, rho);
  }
  return out + range_end_note(d, failing) + regime_note(d, failing);
}

std::string separating(const Diagnosis& d, const CandidateResult& a, const CandidateResult& b) {
  double best = -1.0;
  std::size_t at = 0;
  for (std::size_t p = 0; p < a.points.size(); ++p) {
    const double s =
        std::abs(a.points[p].predicted - b.points[p].predicted) / std::sqrt(a.points[p].variance);
    if (s > best) best = s, at = p;
  }
  const std::string where = fmt::format(
      "{} predicts {:.4g} and {} {:.4g} at {}, {:.1f} standard "
      "deviations of the difference apart",
      a.candidate.id, a.points[at].predicted, b.candidate.id, b.points[at].predicted,
      d.condition_labels[at], best);
  if (best >= 1.0)
    return where +
           "; more repeats of that measurement (the s.d. falls as 1/sqrt(n)) would "
           "separate them.";
  return where +
         ": no measured condition separates them; a condition outside the measured "
         "range or another observable is needed.";
}

std::string estimate_text(const CandidateResult& r) {
  std::string out;
  for (const auto& e : r.estimates)
    out += fmt::format("{} = {:.4g}{} (68 %: [{:.4g}, {:.4g}], 95 %: [{:.4g}, {:.4g}]{})",
                       e.parameter.key, e.value, unit_text(e.parameter.unit), e.low68, e.high68,
                       e.low95, e.high95,
                       e.open_low || e.open_high ? ", reaching the search bound" : "");
  return out;
}

}  // namespace

Verdict judge(const Diagnosis& d) {
  Verdict v;
  const CandidateResult& best = d.ranked.front();
  const CandidateResult& base = d.baseline;
  const bool helps = best.candidate.id != "baseline" &&
                     (best.failing < base.failing || best.chi2 <= 0.5 * base.chi2);
  if (!helps) {
    v.kind = base.failing == 0 && best.candidate.id == "baseline" ? "baseline" : "unexplained";
    v.text = v.kind == "baseline"
                 ? "The case as it is fits the measurements: no point fails and no candidate "
                   "lowers the criterion enough to earn its parameter."
                 : "No candidate explains the misfit: none of the registered effects or "
                   "re-calibrations fixes a failing point or halves chi^2. The model lacks an "
                   "effect the registry does not have; the residual pattern below says where.";
    v.residual_pattern = describe_residuals(d, base);
    return v;
  }
  v.winner = best.candidate.id;
  // χ² halved but not one failing point passes: the candidate is part of the misfit at most.
  if (best.failing > 0 && best.failing >= base.failing) {
    v.kind = "partial";
    v.text = fmt::format(
        "{}, {}, lowers chi^2 from {:.4g} to {:.4g} but fixes none of the {} failing points: it "
        "explains part of the misfit at most. The model lacks something more; the residual "
        "pattern with it below says where.",
        best.candidate.description(), estimate_text(best), base.chi2, best.chi2, base.failing);
    v.residual_pattern = describe_residuals(d, best);
    return v;
  }
  const CandidateResult* second = d.ranked.size() > 1 ? &d.ranked[1] : nullptr;
  if (second && second->candidate.id != "baseline" && second->delta < kIndistinguishable) {
    v.kind = "indistinguishable";
    v.runner_up = second->candidate.id;
    v.text = fmt::format(
        "{} and {} explain the misfit equally well (criterion {:.2f} apart, below "
        "{}): this data cannot tell them apart.",
        best.candidate.description(), second->candidate.description(), second->delta,
        kIndistinguishable);
    v.separating_measurement = separating(d, best, *second);
  } else {
    v.kind = "effect";
    v.text = fmt::format(
        "The misfit is best explained by: {}, {}. The criterion falls by {:.1f} "
        "from the unchanged case{}.",
        best.candidate.description(), estimate_text(best), base.score - best.score,
        second ? fmt::format(" and the next candidate ({}) is {:.1f} behind", second->candidate.id,
                             second->delta)
               : "");
  }
  v.residual_pattern = describe_residuals(d, best);
  return v;
}

}  // namespace wetmix::validate
