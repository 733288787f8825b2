#pragma once
// Kinetic energy of a set of solid spheres, and the "settled" test used to end a heap run.

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <span>
#include <vector>

namespace wetmix::analysis {

struct MotionArrays {
  std::span<const Eigen::Vector3d> velocities;          // [m/s]
  std::span<const Eigen::Vector3d> angular_velocities;  // [rad/s]
  std::span<const double> masses;                       // [kg]
  std::span<const double> radii;                        // [m]
};

struct KineticEnergyOptions {
  std::optional<double> settle_threshold;  // [J per particle]; when set, summary says "settled"
};

struct KineticEnergy {
  double translational = 0.0;  // Σ ½ m v² [J]
  double rotational = 0.0;     // Σ ½ I ω², I = (2/5) m R² [J]
  double total = 0.0;
  double mean_per_particle = 0.0;    // total / N [J]; 0 for no particles
  double max_per_particle = 0.0;     // [J]
  std::vector<double> per_particle;  // translational + rotational of each particle [J]
};

// Throws InputError (key "kinetic_energy.<array>") on length mismatch or bad values.
KineticEnergy kinetic_energy(const MotionArrays& motion);

// Settled when the mean kinetic energy per particle is below threshold_per_particle [J].
// Throws InputError (key "kinetic_energy.settle_threshold") unless the threshold is positive.
bool is_settled(const KineticEnergy& energy, double threshold_per_particle);

// Totals only; the per-particle list stays out of summary.json.
void to_json(nlohmann::json& out, const KineticEnergy& energy);
// The totals plus "settled" (is_settled) and "settle_threshold" when a threshold is set.
nlohmann::json summary_json(const KineticEnergy& energy, const KineticEnergyOptions& options);

}  // namespace wetmix::analysis
