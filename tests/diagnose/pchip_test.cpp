// The monotone cubic interpolant through the design points (validate/pchip.hpp): exact at the
// knots and for straight lines, and it never overshoots monotone or flat data (Fritsch &
// Carlson 1980, the property the diagnose surrogate relies on at plateaus and kinks).
#include "validate/pchip.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace wetmix::validate {
namespace {

TEST(Pchip, PassesThroughEveryKnot) {
  const std::vector<double> x{0.0, 0.1, 0.35, 0.6, 1.0}, y{3.0, -1.0, 2.5, 2.4, 7.0};
  const Pchip p(x, y);
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_DOUBLE_EQ(p(x[i]), y[i]);
}

TEST(Pchip, ReproducesAStraightLine) {
  const std::vector<double> x{0.0, 0.2, 0.3, 0.7, 1.0};
  std::vector<double> y;
  for (double v : x) y.push_back(2.0 - 3.0 * v);
  const Pchip p(x, y);
  for (double u = 0.0; u <= 1.0; u += 0.013) EXPECT_NEAR(p(u), 2.0 - 3.0 * u, 1e-12);
}

TEST(Pchip, MonotoneDataGiveAMonotoneCurveWithinTheKnotValues) {
  // A response that falls and then stops, like a sphere's energy once it stops rolling.
  const std::vector<double> x{0.0, 0.25, 0.5, 0.75, 1.0}, y{1.0, 0.3, 0.0, 0.0, 0.0};
  const Pchip p(x, y);
  double last = p(0.0);
  for (double u = 0.0; u <= 1.0; u += 0.001) {
    const double v = p(u);
    EXPECT_LE(v, last + 1e-15);
    EXPECT_GE(v, 0.0);  // no ringing below the plateau
    last = v;
  }
  EXPECT_EQ(p(0.6), 0.0);  // the plateau stays flat
}

TEST(Pchip, ClampsOutsideTheKnotsAndRejectsBadInput) {
  const Pchip p({0.0, 1.0}, {2.0, 4.0});
  EXPECT_EQ(p(-1.0), 2.0);
  EXPECT_EQ(p(2.0), 4.0);
  EXPECT_DOUBLE_EQ(p(0.25), 2.5);
  EXPECT_THROW(Pchip({0.0, 0.0}, {1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(Pchip({0.0}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace wetmix::validate
