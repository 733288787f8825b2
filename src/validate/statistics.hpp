#pragma once
// The error measures of a model-versus-measurement comparison.

#include <optional>
#include <span>

namespace wetmix::validate {

// Mean and sample standard deviation (n − 1, e.g. Montgomery & Runger, Applied Statistics
// §6.1) of repeated values; sd is 0 for a single value (no spread can be estimated).
struct Spread {
  double mean = 0.0;
  double sd = 0.0;
  int count = 0;
};
Spread spread_of(std::span<const double> values);

// |simulated − measured| / |measured|; the absolute error when measured is 0 (no scale).
double relative_error(double simulated, double measured);

// Root mean square of the differences simulated − measured, in the observable's unit.
double rmse(std::span<const double> simulated, std::span<const double> measured);

// χ² of one point with both variances: (sim − meas)² / (s_sim²/n_sim + s_meas²/n_meas), the
// squared difference of two means over the variance of that difference (Taylor, An
// Introduction to Error Analysis, §12.1 and §3.6). Empty when both variances are zero.
std::optional<double> chi2_point(const Spread& simulated, const Spread& measured);

}  // namespace wetmix::validate
