// The comparison statistics against values worked out by hand from their definitions.
#include "validate/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "validate/comparison.hpp"

using namespace wetmix::validate;

TEST(ValidateStatistics, SpreadIsMeanAndSampleDeviation) {
  const std::vector<double> v{2.0, 4.0, 9.0};  // mean 5, Σ(x−5)² = 9 + 1 + 16 = 26, n − 1 = 2
  const Spread s = spread_of(v);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_DOUBLE_EQ(s.sd, std::sqrt(13.0));
  EXPECT_EQ(s.count, 3);
  EXPECT_DOUBLE_EQ(spread_of(std::vector<double>{7.0}).sd, 0.0);
}

TEST(ValidateStatistics, RelativeErrorAndRmse) {
  EXPECT_DOUBLE_EQ(relative_error(11.0, 10.0), 0.1);
  EXPECT_DOUBLE_EQ(relative_error(9.0, -10.0), 1.9);
  EXPECT_DOUBLE_EQ(relative_error(0.5, 0.0), 0.5);  // no scale: the absolute error
  const std::vector<double> sim{1.0, 2.0, 3.0}, meas{2.0, 2.0, 5.0};  // diffs −1, 0, −2
  EXPECT_DOUBLE_EQ(rmse(sim, meas), std::sqrt(5.0 / 3.0));
}

TEST(ValidateStatistics, ChiSquareUsesBothVariancesOfTheMeans) {
  const Spread sim{10.0, 2.0, 4};   // variance of the mean 4/4 = 1
  const Spread meas{13.0, 3.0, 9};  // 9/9 = 1
  EXPECT_DOUBLE_EQ(*chi2_point(sim, meas), 9.0 / 2.0);
  EXPECT_FALSE(chi2_point({1.0, 0.0, 3}, {2.0, 0.0, 3}).has_value());
}

TEST(ValidateStatistics, EvaluateMarksPointsBeyondTheTolerance) {
  Comparison c;
  c.tolerance = 0.05;
  c.condition_columns = {"x"};
  for (double ratio : {1.0, 1.04, 0.94, 1.2}) {  // relative errors 0, 0.04, 0.06, 0.2
    PointComparison p;
    p.point.condition_values = {ratio};
    p.point.measured = {100.0, 1.0, 3};
    p.replicates = {100.0 * ratio, 100.0 * ratio};
    c.points.push_back(p);
  }
  evaluate(c);
  EXPECT_EQ(c.failing_count(), 2);
  EXPECT_TRUE(c.points[0].pass && c.points[1].pass);
  EXPECT_FALSE(c.points[2].pass || c.points[3].pass);
  EXPECT_NEAR(c.max_relative_error, 0.2, 1e-12);
  EXPECT_NEAR(c.rmse, std::sqrt((0.0 + 16.0 + 36.0 + 400.0) / 4.0), 1e-9);
  // Simulated replicates agree exactly (variance 0): χ² = diff² / (1/3).
  EXPECT_NEAR(*c.points[3].chi2, 400.0 * 3.0, 1e-6);
  EXPECT_EQ(condition_label(c, c.points[1]), "x=1.04");
}
