#pragma once
// Measured points against simulated replicates: per-point errors and the study's totals.

#include <optional>
#include <string>
#include <vector>

#include "validate/measurements.hpp"
#include "validate/statistics.hpp"

namespace wetmix::validate {

struct PointComparison {
  MeasuredPoint point;
  std::vector<double> replicates;  // the observable of each seed
  Spread simulated;
  double relative_error = 0.0;
  bool pass = true;  // relative_error <= tolerance
  std::optional<double> chi2;
  std::optional<std::string> regime;  // liquid-bridge regime, reported for failing points
  std::optional<double> peer;         // the peer code's value at this point
};

struct Comparison {
  std::vector<std::string> condition_paths;    // case paths, in condition order
  std::vector<std::string> condition_columns;  // their CSV columns
  std::vector<PointComparison> points;
  double tolerance = 0.0;
  double rmse = 0.0;
  double max_relative_error = 0.0;
  std::optional<double> chi2_per_point;  // mean over points with a variance
  int failing_count() const;
};

// Fills simulated, relative_error, pass and chi2 of each point and the totals.
void evaluate(Comparison& comparison);

// "restitution=0.5" (or several joined by ", ") for a point, from the CSV column names.
std::string condition_label(const Comparison& comparison, const PointComparison& point);

}  // namespace wetmix::validate
