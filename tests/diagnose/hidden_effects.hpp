#pragma once
// The generator side of the hidden-effect tests: runs a "truth" case (the baseline with an
// effect it lacks) at each condition and writes a measurement CSV with stated Gaussian noise.
// It shares nothing with the diagnosis but that CSV.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace wetmix::test {

struct Generator {
  std::filesystem::path truth_case;
  std::string condition_path;    // e.g. "simulation.duration"
  std::string column;            // its CSV column
  std::vector<double> values;    // the conditions measured
  std::string observable;        // dotted path into summary.json
  double relative_noise = 0.01;  // s.d. of the measurement, relative to the true value
  std::uint64_t seed = 1;
};

// Writes CSV (columns: COLUMN,value,sd) from the truth runs under WORK_DIR; returns the true
// (noise-free) values. Uses $WETMIX_EXE.
std::vector<double> generate_measurements(const Generator& g, const std::filesystem::path& csv,
                                          const std::filesystem::path& work_dir);

}  // namespace wetmix::test
