#pragma once
// Measured points of a study: the condition values of each row and the measured spread.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "validate/statistics.hpp"

namespace wetmix::validate {

struct MeasuredPoint {
  int line = 0;                          // the CSV line of the row
  std::vector<double> condition_values;  // in the order of the requested condition columns
  Spread measured;
  std::map<std::string, double> cells;  // every column of the row, for matching peer tables
};

// Reads a measurement CSV. The measured value is the mean of the `repeat_*` columns with their
// sample s.d.; without repeat columns it is `value_column` with the s.d. of an `sd` column
// (count 1: the stated s.d. is that of the value) or 0. Throws casefile::InputError naming the
// file, line and column for a missing column or a negative sd.
std::vector<MeasuredPoint> read_measurements(const std::filesystem::path& file,
                                             const std::vector<std::string>& condition_columns,
                                             const std::string& value_column);

}  // namespace wetmix::validate
