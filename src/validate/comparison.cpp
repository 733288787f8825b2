#include "validate/comparison.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace wetmix::validate {

int Comparison::failing_count() const {
  return static_cast<int>(
      std::count_if(points.begin(), points.end(), [](const auto& p) { return !p.pass; }));
}

void evaluate(Comparison& c) {
  std::vector<double> simulated, measured;
  double chi2_sum = 0.0;
  int chi2_count = 0;
  c.max_relative_error = 0.0;
  for (auto& p : c.points) {
    p.simulated = spread_of(p.replicates);
    p.relative_error = relative_error(p.simulated.mean, p.point.measured.mean);
    p.pass = p.relative_error <= c.tolerance;
    p.chi2 = chi2_point(p.simulated, p.point.measured);
    if (p.chi2) {
      chi2_sum += *p.chi2;
      ++chi2_count;
    }
    c.max_relative_error = std::max(c.max_relative_error, p.relative_error);
    simulated.push_back(p.simulated.mean);
    measured.push_back(p.point.measured.mean);
  }
  c.rmse = rmse(simulated, measured);
  c.chi2_per_point = chi2_count > 0 ? std::optional<double>(chi2_sum / chi2_count) : std::nullopt;
}

std::string condition_label(const Comparison& c, const PointComparison& p) {
  std::string label;
  for (std::size_t i = 0; i < c.condition_columns.size(); ++i) {
    if (i > 0) label += ", ";
    label += fmt::format("{}={}", c.condition_columns[i], p.point.condition_values[i]);
  }
  return label;
}

}  // namespace wetmix::validate
