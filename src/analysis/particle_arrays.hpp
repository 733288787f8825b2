#pragma once
// Plain views of particle state, so analyses do not depend on the DEM core's storage.
// All spans that are present must have the same length (one entry per particle).

#include <Eigen/Core>
#include <span>
#include <string_view>
#include <vector>

namespace wetmix::analysis {

struct ParticleArrays {
  std::span<const Eigen::Vector3d> positions;  // centres [m]
  std::span<const double> radii;               // [m]
  std::span<const int> materials;              // material index per particle
  std::span<const double> masses;              // [kg]
};

// Which spans an analysis needs; absent ones may be empty.
struct RequiredArrays {
  bool radii = false;
  bool materials = false;
  bool masses = false;
};

// Throws InputError (key = "<analysis>.<array>") if a required span is missing, lengths differ,
// or a value is not finite / radius not positive / mass negative.
void check_arrays(const ParticleArrays& particles, RequiredArrays required,
                  std::string_view analysis_name);

// True if `material` is listed in `filter`, or if `filter` is empty (no filtering).
bool material_selected(std::span<const int> filter, int material);

}  // namespace wetmix::analysis
