#pragma once
// Fitting one candidate's parameter to the measurements through the simulated response at its
// design points: the response of every measured point is interpolated between the design points
// (monotone cubic, pchip.hpp), the deviance with both uncertainties is minimised over the
// bounded range, and the Δχ² = 1 and 3.84 profile intervals give the fitted value's uncertainty.

#include <vector>

#include "validate/measurements.hpp"
#include "validate/statistics.hpp"

namespace wetmix::validate {

// The simulated spread at every measured point for one parameter value (u in [0, 1]).
struct DesignResult {
  double u = 0.0;
  std::vector<Spread> points;
};

struct Interval {
  double low = 0.0, high = 0.0;              // in u
  bool open_low = false, open_high = false;  // the interval reaches a search bound
};

// The model against the measurements at one parameter value.
struct PointFit {
  double predicted = 0.0;
  double variance = 0.0;  // measured + simulated variance of the difference
  double residual = 0.0;  // predicted − measured
  double relative_error = 0.0;
  bool pass = true;
};

struct FitResult {
  double u = 0.0;  // best value in [0, 1]
  Interval interval68, interval95;
  std::vector<PointFit> points;
  double chi2 = 0.0;      // Σ r²/v
  double deviance = 0.0;  // −2 ln L up to a constant: Σ r²/v + ln v (Gaussian)
};

// The variance of the difference at a point: s_m²/n_m + s_sim²/n_sim (statistics.hpp); when both
// are zero the tolerance sets the scale, (tol·|m|)² (tol² when m = 0).
double difference_variance(const Spread& measured, double simulated_variance, double tolerance);

// The model at the design points' values, without fitting (the baseline, or a design point).
std::vector<PointFit> evaluate_points(const std::vector<MeasuredPoint>& measured,
                                      const std::vector<Spread>& simulated, double tolerance);
double chi2_of(const std::vector<PointFit>& points);
double deviance_of(const std::vector<PointFit>& points);

// DESIGN sorted by u with at least two entries.
FitResult fit_one_parameter(const std::vector<DesignResult>& design,
                            const std::vector<MeasuredPoint>& measured, double tolerance);

}  // namespace wetmix::validate
