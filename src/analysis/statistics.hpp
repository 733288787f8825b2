#pragma once
// Small statistics used by the analyses.

#include <optional>
#include <span>

namespace wetmix::analysis {

// Arithmetic mean, paper eq. 14. Requires at least one value.
double mean(std::span<const double> values);

// Sample standard deviation with n − 1 in the denominator, paper eq. 13 (S_mh).
// Empty when fewer than two values (the estimator is undefined).
std::optional<double> sample_standard_deviation(std::span<const double> values);

// Ordinary least squares y = intercept + slope·x (e.g. Montgomery & Runger, Applied Statistics,
// §11.2). r_squared = 1 − SS_res/SS_tot; it is 0 when SS_tot = 0 (the data are flat, nothing to
// explain). Requires at least two distinct x values; otherwise empty.
struct LineFit {
  double intercept = 0.0;
  double slope = 0.0;
  double r_squared = 0.0;
};
std::optional<LineFit> fit_line(std::span<const double> x, std::span<const double> y);

// Nearest-rank quantile (Hyndman & Fan 1996, definition 1): the smallest value v such that at
// least fraction q of the values are ≤ v. q in (0, 1]; values non-empty. Reorders `values`.
double nearest_rank_quantile(std::span<double> values, double q);

}  // namespace wetmix::analysis
