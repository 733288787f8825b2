// The verdict's kinds from ranked results (validate/diagnose.hpp judge): a candidate that fixes
// failing points is the `effect`; one that only halves χ² while every failing point still fails
// is `partial` (part of the misfit at most); one that does neither leaves it `unexplained`.
#include <gtest/gtest.h>

#include "validate/diagnose.hpp"

namespace wetmix::validate {
namespace {

CandidateResult result(const std::string& id, double chi2, int failing, int points) {
  CandidateResult r;
  r.candidate.id = id;
  r.candidate.effect = id == "baseline" ? "" : "linear_cohesion";
  r.chi2 = chi2;
  r.score = chi2;
  r.failing = failing;
  for (int p = 0; p < points; ++p) {
    PointFit f;
    f.residual = -1.0;
    f.pass = p >= failing;
    r.points.push_back(f);
  }
  return r;
}

Diagnosis ranked(const CandidateResult& best, const CandidateResult& base) {
  Diagnosis d;
  const int n = static_cast<int>(base.points.size());
  for (int p = 0; p < n; ++p) {
    MeasuredPoint m;
    m.measured.mean = 10.0;
    d.measured.push_back(m);
    d.condition_labels.push_back("point " + std::to_string(p));
  }
  d.baseline = base;
  d.ranked = {best, base};
  d.ranked[1].delta = base.score - best.score;
  return d;
}

}  // namespace

TEST(DiagnoseVerdict, HalvingChiSquaredWithoutFixingAPointIsPartial) {
  const Diagnosis d = ranked(result("linear_cohesion@particle", 1636.8, 13, 13),
                             result("baseline", 3404.8, 13, 13));
  const Verdict v = judge(d);
  EXPECT_EQ(v.kind, "partial") << v.text;
  EXPECT_EQ(v.winner, "linear_cohesion@particle");
  EXPECT_NE(v.text.find("fixes none of the 13 failing points"), std::string::npos) << v.text;
}

TEST(DiagnoseVerdict, FixingFailingPointsIsTheEffect) {
  const Diagnosis d =
      ranked(result("linear_cohesion@particle", 30.0, 2, 13), result("baseline", 3404.8, 13, 13));
  EXPECT_EQ(judge(d).kind, "effect");
}

TEST(DiagnoseVerdict, NeitherFixingNorHalvingIsUnexplained) {
  const Diagnosis d = ranked(result("linear_cohesion@particle", 2000.0, 13, 13),
                             result("baseline", 3404.8, 13, 13));
  EXPECT_EQ(judge(d).kind, "unexplained");
}

// The seed-to-seed scatter is known once a baseline point has two runs (replicates ≥ 2);
// with one run per point the report says its χ² and intervals leave it out.
TEST(DiagnoseUncertainty, SeedScatterIsKnownFromTwoBaselineRuns) {
  EXPECT_FALSE(seed_scatter_known({{10.0, 0.0, 1}, {11.0, 0.0, 1}}));
  EXPECT_TRUE(seed_scatter_known({{10.0, 0.3, 3}, {11.0, 0.2, 3}}));
  EXPECT_TRUE(seed_scatter_known({{10.0, 0.0, 2}}));  // deterministic: known to be zero
  EXPECT_FALSE(seed_scatter_known({}));
}

}  // namespace wetmix::validate
