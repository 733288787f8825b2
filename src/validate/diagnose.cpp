#include "validate/diagnose.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "case/input_error.hpp"
#include "models/registry.hpp"
#include "validate/comparison.hpp"
#include "validate/diagnose_runs.hpp"
#include "validate/mpi_world.hpp"

namespace wetmix::validate {
namespace {

casefile::InputError budget_error(const Study& s, int needed, int budget) {
  return {s.file.string(), 0, "diagnose",
          "needs " + std::to_string(needed) + " runs, the budget is " + std::to_string(budget) +
              ": raise --budget, lower --design-points, or give the study a probe_case"};
}

// Design runs with one seed have no spread of their own: they take the per-point spread of the
// baseline's replicates (the seed-to-seed scatter of a packing hardly depends on one parameter).
void borrow_spread(std::vector<Spread>& design, const std::vector<Spread>& baseline) {
  for (std::size_t p = 0; p < design.size(); ++p)
    if (design[p].count < 2 && baseline[p].count >= 2) design[p].sd = baseline[p].sd;
}

}  // namespace

bool seed_scatter_known(const std::vector<Spread>& baseline) {
  return std::any_of(baseline.begin(), baseline.end(),
                     [](const Spread& s) { return s.count >= 2; });
}

namespace {

ParameterEstimate estimate_of(const FitParameter& par, const FitResult& f) {
  ParameterEstimate e{par, par.at(f.u)};
  e.low68 = par.at(f.interval68.low), e.high68 = par.at(f.interval68.high);
  e.low95 = par.at(f.interval95.low), e.high95 = par.at(f.interval95.high);
  e.open_low = f.interval95.open_low, e.open_high = f.interval95.open_high;
  e.sd = 0.5 * (e.high68 - e.low68);
  return e;
}

void score(CandidateResult& r, std::size_t n_points, Criterion criterion) {
  const double k = static_cast<double>(r.candidate.parameters.size());
  r.chi2 = chi2_of(r.points);
  r.deviance = deviance_of(r.points);
  r.aic = r.deviance + 2.0 * k;                                      // Akaike 1974
  r.bic = r.deviance + k * std::log(static_cast<double>(n_points));  // Schwarz 1978
  r.score = criterion == Criterion::aic ? r.aic : r.bic;
  r.failing = static_cast<int>(
      std::count_if(r.points.begin(), r.points.end(), [](const PointFit& p) { return !p.pass; }));
}

// Every candidate's design points (u in [0, 1], ascending) and their evaluations.
struct Plan {
  std::size_t baseline = 0;
  std::vector<std::vector<std::pair<double, std::size_t>>> design;
};

void add_point(Plan& p, DiagnosisRuns& runs, const std::vector<Candidate>& cands, std::size_t c,
               double u, int replicates) {
  const Candidate& cand = cands[c];
  const auto e =
      runs.add(cand.overrides({cand.parameters.front().at(u)}), replicates, cand.reads_moisture);
  auto& d = p.design[c];
  d.insert(std::upper_bound(d.begin(), d.end(), std::make_pair(u, std::size_t{0}),
                            [](const auto& a, const auto& b) { return a.first < b.first; }),
           {u, e});
}

Plan initial_plan(DiagnosisRuns& runs, const Study& study, const std::vector<Candidate>& cands,
                  bool baseline_moisture, const DiagnoseOptions& o) {
  Plan p;
  p.baseline = runs.add({}, study.replicates, baseline_moisture);
  p.design.resize(cands.size());
  for (std::size_t c = 0; c < cands.size(); ++c)
    for (int i = 0; i < o.design_points; ++i)
      add_point(p, runs, cands, c, i / double(o.design_points - 1), o.replicates);
  return p;
}

// Four points closer in around the fitted u, at a half and a quarter of the gap to its
// neighbours, so the interpolated response is exact where the fit needs it.
void refine_around(Plan& p, DiagnosisRuns& runs, const std::vector<Candidate>& cands, std::size_t c,
                   double u, int replicates) {
  const auto& d = p.design[c];
  double gap = 1.0;
  for (const auto& [x, e] : d)
    if (std::abs(x - u) > 1e-9) gap = std::min(gap, std::abs(x - u));
  for (double f : {-0.5, -0.25, 0.25, 0.5}) {
    const double x = std::clamp(u + f * gap, 0.0, 1.0);
    const bool known = std::any_of(p.design[c].begin(), p.design[c].end(),
                                   [&](const auto& de) { return std::abs(de.first - x) < 1e-4; });
    if (!known) add_point(p, runs, cands, c, x, replicates);
  }
}

bool all_finite(const std::vector<Spread>& s) {
  return std::all_of(s.begin(), s.end(), [](const Spread& x) { return std::isfinite(x.mean); });
}

CandidateResult fit_candidate(const Candidate& c, const DiagnosisRuns& runs,
                              const std::vector<std::pair<double, std::size_t>>& design,
                              const Plan& plan, const Diagnosis& d) {
  CandidateResult r{c};
  const auto base = runs.spreads(plan.baseline);
  for (const auto& [u, e] : design) {
    DesignResult dr{u, runs.spreads(e)};
    if (!all_finite(dr.points)) continue;  // a run failed at this value: inadmissible
    borrow_spread(dr.points, base);
    r.design.push_back(std::move(dr));
  }
  if (r.design.size() < 2) {
    // The model cannot run over this candidate's range (say a pebble thrown out of the domain
    // at every value): the candidate says nothing about the misfit, the others still do.
    r.left_out = fmt::format("runs failed at {} of its {} design values",
                             design.size() - r.design.size(), design.size());
    return r;
  }
  const FitResult f = fit_one_parameter(r.design, d.measured, d.study.tolerance);
  r.estimates.push_back(estimate_of(c.parameters.front(), f));
  r.points = f.points;
  return r;
}

// The fitted u of a result (its parameter's value mapped back to [0, 1]).
double u_of(const CandidateResult& r) {
  const auto& e = r.estimates.front();
  const auto& par = e.parameter;
  if (par.high <= par.low) return 0.0;
  if (par.log_scale) return std::log(e.value / par.low) / std::log(par.high / par.low);
  return (e.value - par.low) / (par.high - par.low);
}

std::vector<std::size_t> best_candidates(const std::vector<CandidateResult>& fits, std::size_t k) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < fits.size(); ++i)
    if (fits[i].left_out.empty()) order.push_back(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](auto a, auto b) { return fits[a].score < fits[b].score; });
  order.resize(std::min(k, order.size()));
  return order;
}

CandidateResult fit_and_score(const std::vector<Candidate>& cands, std::size_t c,
                              const DiagnosisRuns& runs, const Plan& p, const Diagnosis& d,
                              const DiagnoseOptions& o) {
  CandidateResult r = fit_candidate(cands[c], runs, p.design[c], p, d);
  if (!r.left_out.empty()) return r;
  score(r, d.measured.size(), o.criterion);
  return r;
}

void execute_within_budget(DiagnosisRuns& runs, const Study& study, const DiagnoseOptions& o,
                           RunSlots slots, Diagnosis& d) {
  const int pending = runs.uncached();
  if (d.runs_executed + pending > o.budget)
    throw budget_error(study, d.runs_executed + pending, o.budget);
  d.runs_total = runs.total();
  d.runs_executed += runs.execute(slots);
}

std::vector<std::string> labels_of(const Study& s, const std::vector<MeasuredPoint>& pts) {
  Comparison c;
  for (const auto& cond : s.conditions) c.condition_columns.push_back(cond.column);
  std::vector<std::string> out;
  for (const auto& p : pts) out.push_back(condition_label(c, PointComparison{p}));
  return out;
}

}  // namespace

Diagnosis diagnose(const Study& study, const DiagnoseOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  Diagnosis d;
  d.study = study;
  d.criterion = o.criterion;
  d.probe = o.use_probe && study.probe_case.has_value();
  d.case_used = d.probe ? *study.probe_case : study.case_file;
  d.output_dir = o.output.empty() ? study.dir / "diagnose" : o.output;
  std::vector<std::string> columns;
  for (const auto& cond : study.conditions) columns.push_back(cond.column);
  d.measured = read_measurements(study.measurements, columns, study.value_column);
  d.condition_labels = labels_of(study, d.measured);
  Study run_study = study;
  run_study.case_file = d.case_used;
  const auto spec = casefile::load_case(d.case_used, study.fixed);
  const auto effects = models::effect_infos();
  const auto candidates = select_candidates(enumerate_candidates(spec, effects), o.candidates);

  std::filesystem::create_directories(d.output_dir);
  DiagnosisRuns runs(run_study, d.measured, d.output_dir);
  Plan p = initial_plan(runs, study, candidates, case_reads_moisture(spec, effects), o);
  const RunSlots slots{o.jobs > 0 ? o.jobs : cores_for_this_rank(), o.threads};
  std::fprintf(stderr, "diagnose: %zu candidates, %d runs (%d cached) on %s\n", candidates.size(),
               runs.total(), runs.total() - runs.uncached(), d.case_used.c_str());
  execute_within_budget(runs, study, o, slots, d);
  std::vector<CandidateResult> fits(candidates.size());
  for (std::size_t c = 0; c < candidates.size(); ++c)
    fits[c] = fit_and_score(candidates, c, runs, p, d, o);
  for (int round = 0; round < o.refine_rounds; ++round) {
    const auto top = best_candidates(fits, static_cast<std::size_t>(o.refine_top));
    for (std::size_t c : top) refine_around(p, runs, candidates, c, u_of(fits[c]), o.replicates);
    execute_within_budget(runs, study, o, slots, d);
    for (std::size_t c : top) fits[c] = fit_and_score(candidates, c, runs, p, d, o);
  }
  d.baseline.candidate.id = "baseline";
  if (!all_finite(runs.spreads(p.baseline)))
    throw RunFailure("diagnose: the unchanged case failed to run (see the runs' run.log)");
  d.baseline.points = evaluate_points(d.measured, runs.spreads(p.baseline), study.tolerance);
  d.seed_scatter_known = seed_scatter_known(runs.spreads(p.baseline));
  score(d.baseline, d.measured.size(), o.criterion);
  for (auto& f : fits) (f.left_out.empty() ? d.ranked : d.left_out).push_back(std::move(f));
  d.ranked.push_back(d.baseline);
  std::stable_sort(d.ranked.begin(), d.ranked.end(),
                   [](const auto& a, const auto& b) { return a.score < b.score; });
  for (auto& r : d.ranked) r.delta = r.score - d.ranked.front().score;
  d.verdict = judge(d);
  d.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!writes_outputs()) return d;  // every rank fits the same runs; rank 0 writes
  write_diagnosis(d);
  if (o.apply && (d.verdict.kind == "effect" || d.verdict.kind == "indistinguishable" ||
                  d.verdict.kind == "partial"))
    apply_diagnosis(d, d.ranked.front());
  return d;
}

}  // namespace wetmix::validate
