#include "moisture/paper_fits.hpp"

#include <array>
#include <cmath>
#include <string>

#include "moisture/input_error.hpp"

namespace wetmix::moisture {
namespace {

// Horner evaluation of c[0] x^(n-1) + ... + c[n-1].
template <std::size_t N>
double polynomial(const std::array<double, N>& coefficients, double x) {
  double value = 0.0;
  for (double c : coefficients) value = value * x + c;
  return value;
}

void require_in_measured_range(double moisture, double max_moisture) {
  require(std::isfinite(moisture) && moisture >= 0.0 && moisture <= max_moisture, "moisture",
          ("must be in [0, " + std::to_string(max_moisture) + "], the range the fit was made on")
              .c_str());
}

}  // namespace

double pebble_repose_angle_eq11(double moisture) {
  require_in_measured_range(moisture, 0.017);
  // Paper eq. 11: θ_p = (q1 ω⁵ + ... + q6) / (p1 ω⁴ + ... + p5), coefficients as printed.
  constexpr std::array<double, 6> q{-9.4400e8, 6.5181e7, 2.8968e5, -6178.4091, -10.8606, 0.1594};
  constexpr std::array<double, 5> p{2.3825e6, 3795.581, -84.3253, -1.7183, 0.01};
  return polynomial(q, moisture) / polynomial(p, moisture);
}

double sand_repose_angle_eq12(double moisture) {
  require_in_measured_range(moisture, 0.121);
  // Paper eq. 12: θ_s = (q1 ω⁵ + ... + q6) / (ω⁴ + p1 ω³ + ... + p4), coefficients as printed.
  constexpr std::array<double, 6> q{-20639.146, -1857.9775, 827.1269, -95.8706, 6.6125, 0.2319};
  constexpr std::array<double, 5> p{1.0, -11.6050, -0.0807, 0.1398, 0.01};
  return polynomial(q, moisture) / polynomial(p, moisture);
}

}  // namespace wetmix::moisture
