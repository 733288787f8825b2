#include "analysis/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wetmix::analysis {

double mean(std::span<const double> values) {
  if (values.empty()) throw std::logic_error("mean of no values");
  double sum = 0.0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

std::optional<double> sample_standard_deviation(std::span<const double> values) {
  if (values.size() < 2) return std::nullopt;
  const double average = mean(values);  // paper eq. 14
  double sum_squares = 0.0;
  for (double v : values) sum_squares += (v - average) * (v - average);
  return std::sqrt(sum_squares / static_cast<double>(values.size() - 1));  // paper eq. 13
}

std::optional<LineFit> fit_line(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size()) throw std::logic_error("fit_line: x and y differ in length");
  if (x.size() < 2) return std::nullopt;
  const double x_mean = mean(x);
  const double y_mean = mean(y);
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - x_mean) * (x[i] - x_mean);
    sxy += (x[i] - x_mean) * (y[i] - y_mean);
    syy += (y[i] - y_mean) * (y[i] - y_mean);
  }
  if (!(sxx > 0.0)) return std::nullopt;
  LineFit fit;
  fit.slope = sxy / sxx;
  fit.intercept = y_mean - fit.slope * x_mean;
  double ss_res = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double residual = y[i] - (fit.intercept + fit.slope * x[i]);
    ss_res += residual * residual;
  }
  fit.r_squared = syy > 0.0 ? 1.0 - ss_res / syy : 0.0;
  return fit;
}

double nearest_rank_quantile(std::span<double> values, double q) {
  if (values.empty()) throw std::logic_error("quantile of no values");
  if (!(q > 0.0 && q <= 1.0)) throw std::logic_error("quantile outside (0, 1]");
  // The tolerance keeps q·n = 3.0000000000000004 (from 0.3·10) at rank 3.
  const double rank = std::ceil(q * static_cast<double>(values.size()) - 1e-9);
  const auto index = static_cast<std::size_t>(std::max(rank, 1.0)) - 1;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(index),
                   values.end());
  return values[index];
}

}  // namespace wetmix::analysis
