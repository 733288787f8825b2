#include "validate/statistics.hpp"

#include <cmath>
#include <stdexcept>

#include "analysis/statistics.hpp"

namespace wetmix::validate {

Spread spread_of(std::span<const double> values) {
  if (values.empty()) throw std::invalid_argument("spread_of: no values");
  Spread s;
  s.mean = analysis::mean(values);
  s.sd = analysis::sample_standard_deviation(values).value_or(0.0);
  s.count = static_cast<int>(values.size());
  return s;
}

double relative_error(double simulated, double measured) {
  const double diff = std::abs(simulated - measured);
  return measured == 0.0 ? diff : diff / std::abs(measured);
}

double rmse(std::span<const double> simulated, std::span<const double> measured) {
  if (simulated.size() != measured.size() || simulated.empty())
    throw std::invalid_argument("rmse: need two equally long, non-empty lists");
  double sum = 0.0;
  for (std::size_t i = 0; i < simulated.size(); ++i)
    sum += (simulated[i] - measured[i]) * (simulated[i] - measured[i]);
  return std::sqrt(sum / static_cast<double>(simulated.size()));
}

std::optional<double> chi2_point(const Spread& simulated, const Spread& measured) {
  // Variance of a mean is s²/n (Taylor §5.7); a point with one value contributes none.
  const auto var_of_mean = [](const Spread& s) {
    return s.count > 0 ? s.sd * s.sd / s.count : 0.0;
  };
  const double variance = var_of_mean(simulated) + var_of_mean(measured);
  if (variance <= 0.0) return std::nullopt;
  const double diff = simulated.mean - measured.mean;
  return diff * diff / variance;
}

}  // namespace wetmix::validate
