#pragma once
// Monotone piecewise-cubic Hermite interpolation (Fritsch & Carlson 1980, SIAM J. Numer. Anal.
// 17:238; the derivative rule of Fritsch & Butland 1984 as in Moler, Numerical Computing with
// MATLAB §3.4): through every point, no overshoot between them, so a plateau or a kink in a
// simulated response (a sphere that stops rolling, a grain that is captured) does not ring.

#include <vector>

namespace wetmix::validate {

class Pchip {
 public:
  // X strictly ascending, at least one point (one point: a constant).
  Pchip(std::vector<double> x, std::vector<double> y);
  double operator()(double x) const;  // clamped to the end values outside [x0, xn]

 private:
  std::vector<double> x_, y_, slope_;
};

}  // namespace wetmix::validate
