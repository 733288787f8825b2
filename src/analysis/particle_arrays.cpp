#include "analysis/particle_arrays.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "analysis/input_error.hpp"

namespace wetmix::analysis {
namespace {

std::string key_of(std::string_view analysis_name, std::string_view array) {
  return std::string(analysis_name) + "." + std::string(array);
}

void check_length(std::size_t length, std::size_t expected, bool required,
                  std::string_view analysis_name, std::string_view array) {
  if (length == expected) return;
  if (length == 0 && !required) return;
  throw InputError(key_of(analysis_name, array),
                   "has " + std::to_string(length) + " entries, expected " +
                       std::to_string(expected) + " (one per position)");
}

}  // namespace

void check_arrays(const ParticleArrays& particles, RequiredArrays required,
                  std::string_view analysis_name) {
  const std::size_t count = particles.positions.size();
  check_length(particles.radii.size(), count, required.radii, analysis_name, "radii");
  check_length(particles.materials.size(), count, required.materials, analysis_name, "materials");
  check_length(particles.masses.size(), count, required.masses, analysis_name, "masses");
  for (std::size_t i = 0; i < count; ++i) {
    if (!particles.positions[i].allFinite()) {
      throw InputError(key_of(analysis_name, "positions"),
                       "particle " + std::to_string(i) + " has a non-finite position");
    }
  }
  for (std::size_t i = 0; i < particles.radii.size(); ++i) {
    if (!(particles.radii[i] > 0.0) || !std::isfinite(particles.radii[i])) {
      throw InputError(key_of(analysis_name, "radii"),
                       "particle " + std::to_string(i) + " has a radius that is not positive");
    }
  }
  for (std::size_t i = 0; i < particles.masses.size(); ++i) {
    if (!(particles.masses[i] >= 0.0) || !std::isfinite(particles.masses[i])) {
      throw InputError(key_of(analysis_name, "masses"),
                       "particle " + std::to_string(i) + " has a negative or non-finite mass");
    }
  }
}

bool material_selected(std::span<const int> filter, int material) {
  return filter.empty() || std::find(filter.begin(), filter.end(), material) != filter.end();
}

}  // namespace wetmix::analysis
