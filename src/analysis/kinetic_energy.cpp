#include "analysis/kinetic_energy.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "analysis/input_error.hpp"

namespace wetmix::analysis {
namespace {

void check_motion(const MotionArrays& m) {
  const std::size_t count = m.masses.size();
  auto check_length = [count](std::size_t length, const char* name) {
    if (length != count) {
      throw InputError(std::string("kinetic_energy.") + name,
                       "has " + std::to_string(length) + " entries, expected " +
                           std::to_string(count) + " (one per mass)");
    }
  };
  check_length(m.velocities.size(), "velocities");
  check_length(m.angular_velocities.size(), "angular_velocities");
  check_length(m.radii.size(), "radii");
  for (std::size_t i = 0; i < count; ++i) {
    if (!m.velocities[i].allFinite() || !m.angular_velocities[i].allFinite() ||
        !(m.masses[i] >= 0.0) || !std::isfinite(m.masses[i]) || !(m.radii[i] > 0.0) ||
        !std::isfinite(m.radii[i])) {
      throw InputError("kinetic_energy.particles",
                       "particle " + std::to_string(i) + " has a non-finite or negative value");
    }
  }
}

}  // namespace

KineticEnergy kinetic_energy(const MotionArrays& motion) {
  check_motion(motion);
  KineticEnergy energy;
  energy.per_particle.reserve(motion.masses.size());
  for (std::size_t i = 0; i < motion.masses.size(); ++i) {
    const double m = motion.masses[i];
    const double inertia =
        0.4 * m * motion.radii[i] * motion.radii[i];  // solid sphere, I = 2/5 mR²
    const double translational = 0.5 * m * motion.velocities[i].squaredNorm();
    const double rotational = 0.5 * inertia * motion.angular_velocities[i].squaredNorm();
    energy.translational += translational;
    energy.rotational += rotational;
    energy.per_particle.push_back(translational + rotational);
    energy.max_per_particle = std::max(energy.max_per_particle, translational + rotational);
  }
  energy.total = energy.translational + energy.rotational;
  if (!motion.masses.empty()) {
    energy.mean_per_particle = energy.total / static_cast<double>(motion.masses.size());
  }
  return energy;
}

bool is_settled(const KineticEnergy& energy, double threshold_per_particle) {
  if (!(threshold_per_particle > 0.0) || !std::isfinite(threshold_per_particle)) {
    throw InputError("kinetic_energy.settle_threshold", "must be a positive energy in J");
  }
  return energy.mean_per_particle < threshold_per_particle;
}

void to_json(nlohmann::json& out, const KineticEnergy& e) {
  out = {{"translational", e.translational},
         {"rotational", e.rotational},
         {"total", e.total},
         {"mean_per_particle", e.mean_per_particle},
         {"max_per_particle", e.max_per_particle},
         {"particles", e.per_particle.size()}};
}

nlohmann::json summary_json(const KineticEnergy& energy, const KineticEnergyOptions& options) {
  nlohmann::json out = energy;
  if (options.settle_threshold) {
    out["settle_threshold"] = *options.settle_threshold;
    out["settled"] = is_settled(energy, *options.settle_threshold);
  }
  return out;
}

}  // namespace wetmix::analysis
