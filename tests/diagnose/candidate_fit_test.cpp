// The fit of one parameter (validate/candidate_fit.hpp) against a linear model with known
// variances, where least squares has a closed form: y_c(u) = a_c + b_c u measured without noise
// at u0 recovers u0, and the Δχ² = 1 interval is u0 ± 1/sqrt(Σ b_c²/σ_c²) (Press et al.,
// Numerical Recipes §15.6); Δχ² = 3.84 gives 1.96 times that.
#include "validate/candidate_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace wetmix::validate {
namespace {

struct LinearModel {
  std::vector<double> a{1.0, 2.0, -0.5}, b{0.8, -1.5, 2.0}, sd{0.05, 0.1, 0.08};
  double at(std::size_t c, double u) const { return a[c] + b[c] * u; }
  std::vector<MeasuredPoint> measured(double u0) const {
    std::vector<MeasuredPoint> out;
    for (std::size_t c = 0; c < a.size(); ++c) out.push_back({0, {}, {at(c, u0), sd[c], 1}, {}});
    return out;
  }
  std::vector<DesignResult> design(int n) const {
    std::vector<DesignResult> out;
    for (int i = 0; i < n; ++i) {
      const double u = i / double(n - 1);
      DesignResult d{u, {}};
      for (std::size_t c = 0; c < a.size(); ++c) d.points.push_back({at(c, u), 0.0, 1});
      out.push_back(d);
    }
    return out;
  }
  double sigma_u() const {
    double s = 0.0;
    for (std::size_t c = 0; c < a.size(); ++c) s += b[c] * b[c] / (sd[c] * sd[c]);
    return 1.0 / std::sqrt(s);
  }
};

TEST(CandidateFit, RecoversTheParameterAndItsAnalyticUncertainty) {
  const LinearModel m;
  const double u0 = 0.37;
  const FitResult f = fit_one_parameter(m.design(5), m.measured(u0), 0.05);
  EXPECT_NEAR(f.u, u0, 1e-6);
  EXPECT_NEAR(f.chi2, 0.0, 1e-9);
  EXPECT_NEAR(f.interval68.low, u0 - m.sigma_u(), 1e-4);
  EXPECT_NEAR(f.interval68.high, u0 + m.sigma_u(), 1e-4);
  EXPECT_NEAR(f.interval95.high - u0, 1.96 * m.sigma_u(), 1e-3);
  EXPECT_FALSE(f.interval95.open_low || f.interval95.open_high);
}

TEST(CandidateFit, AnOptimumBeyondTheRangeStopsAtTheBoundAndSaysSo) {
  const LinearModel m;
  const FitResult f = fit_one_parameter(m.design(4), m.measured(1.4), 0.05);
  EXPECT_NEAR(f.u, 1.0, 1e-6);
  EXPECT_TRUE(f.interval68.open_high);
  EXPECT_GT(f.chi2, 0.0);
}

TEST(CandidateFit, SimulatedSpreadWidensTheInterval) {
  const LinearModel m;
  auto design = m.design(5);
  for (auto& d : design)
    for (std::size_t c = 0; c < d.points.size(); ++c) d.points[c] = {d.points[c].mean, m.sd[c], 1};
  const FitResult f = fit_one_parameter(design, m.measured(0.5), 0.05);
  // Equal measured and simulated variances double the variance of each difference.
  EXPECT_NEAR(f.interval68.high - 0.5, std::sqrt(2.0) * m.sigma_u(), 1e-3);
}

TEST(CandidateFit, DifferenceVarianceFallsBackToTheTolerance) {
  EXPECT_DOUBLE_EQ(difference_variance({2.0, 0.0, 1}, 0.0, 0.1), 0.04);
  EXPECT_DOUBLE_EQ(difference_variance({2.0, 0.3, 3}, 0.01, 0.1), 0.03 + 0.01);
}

}  // namespace
}  // namespace wetmix::validate
