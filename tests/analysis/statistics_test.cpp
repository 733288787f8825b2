// Statistics helpers against hand-computed values.

#include "analysis/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace wetmix::analysis {
namespace {

TEST(Statistics, SampleStandardDeviationUsesNMinusOne) {
  // Mean 5; squared deviations 9+1+1+1+0+0+4+16 = 32; S = sqrt(32 / 7) (paper eq. 13).
  const std::vector<double> values{2, 4, 4, 4, 5, 5, 7, 9};
  EXPECT_DOUBLE_EQ(mean(values), 5.0);
  EXPECT_DOUBLE_EQ(*sample_standard_deviation(values), std::sqrt(32.0 / 7.0));
}

TEST(Statistics, StandardDeviationOfOneValueIsUndefined) {
  const std::vector<double> one{0.3};
  EXPECT_FALSE(sample_standard_deviation(one).has_value());
}

TEST(Statistics, LineFitIsExactOnALine) {
  const std::vector<double> x{0.0, 1.0, 2.5, 4.0}, y{3.0, 1.0, -2.0, -5.0};  // y = 3 − 2x
  const auto fit = fit_line(x, y);
  ASSERT_TRUE(fit.has_value());
  EXPECT_NEAR(fit->slope, -2.0, 1e-14);
  EXPECT_NEAR(fit->intercept, 3.0, 1e-14);
  EXPECT_NEAR(fit->r_squared, 1.0, 1e-14);
}

TEST(Statistics, LineFitHandComputed) {
  // x̄ = 1, ȳ = 1; Sxx = 2, Sxy = 1 → slope ½, intercept ½. Residuals of y = ½ + ½x at
  // (0,0), (1,2), (2,1): −½, 1, −½ → SS_res = 1.5; SS_tot = 1 + 1 + 0 = 2; R² = 0.25.
  const std::vector<double> x{0, 1, 2}, y{0, 2, 1};
  const auto fit = fit_line(x, y);
  ASSERT_TRUE(fit.has_value());
  EXPECT_DOUBLE_EQ(fit->slope, 0.5);
  EXPECT_DOUBLE_EQ(fit->intercept, 0.5);
  EXPECT_DOUBLE_EQ(fit->r_squared, 1.0 - 1.5 / 2.0);
}

TEST(Statistics, FlatDataHaveZeroSlopeAndZeroRSquared) {
  const std::vector<double> x{0, 1, 2}, y{4, 4, 4};
  const auto fit = fit_line(x, y);
  ASSERT_TRUE(fit.has_value());
  EXPECT_EQ(fit->slope, 0.0);
  EXPECT_EQ(fit->r_squared, 0.0);
}

TEST(Statistics, LineFitNeedsTwoDistinctAbscissae) {
  const std::vector<double> x{1, 1, 1}, y{0, 1, 2};
  EXPECT_FALSE(fit_line(x, y).has_value());
}

TEST(Statistics, NearestRankQuantile) {
  std::vector<double> values{10, 9, 8, 7, 6, 5, 4, 3, 2, 1};
  EXPECT_EQ(nearest_rank_quantile(values, 0.3), 3.0);  // ceil(0.3·10) = 3rd smallest
  EXPECT_EQ(nearest_rank_quantile(values, 0.05), 1.0);
  EXPECT_EQ(nearest_rank_quantile(values, 0.99), 10.0);
  EXPECT_EQ(nearest_rank_quantile(values, 1.0), 10.0);
}

}  // namespace
}  // namespace wetmix::analysis
