// Small helpers to build simulations in verification tests.
#pragma once

#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "core/simulation.hpp"
#include "core/time_step.hpp"

namespace wetmix::testing {

using core::Vec3;

inline core::Material material(const std::string& name, double young, double poisson,
                               double density) {
  core::Material m;
  m.name = name;
  m.props.density = density;
  m.props.poisson_ratio = poisson;
  m.props.shear_modulus = young / (2.0 * (1.0 + poisson));
  return m;
}

// One set of interaction values for every pair.
struct Contact {
  double restitution = 1.0;
  double friction = 0.0;
  double rolling = 0.0;
  double cohesion = 0.0;
};

inline std::vector<std::size_t> effects(std::initializer_list<const char*> names) {
  std::vector<std::size_t> out;
  for (auto n : names) out.push_back(*models::effect_index(n));
  return out;
}

inline core::PairTable pair_table(const std::vector<core::Material>& mats,
                                  const std::vector<std::size_t>& enabled, const Contact& c,
                                  const models::EffectOptions& options = {}) {
  return core::PairTable(mats, enabled, options, [&](std::size_t, std::size_t) {
    core::InteractionValues v;
    v.numbers = {{"restitution", c.restitution},
                 {"static_friction", c.friction},
                 {"rolling_friction", c.rolling},
                 {"cohesion_energy_density", c.cohesion}};
    return v;
  });
}

// E* of two materials (paper eq. 3).
inline double e_star(const core::Material& a, const core::Material& b) {
  auto inv = [](const core::Material& m) {
    return (1 - m.props.poisson_ratio * m.props.poisson_ratio) / m.props.young_modulus();
  };
  return 1.0 / (inv(a) + inv(b));
}

inline double sphere_mass(double r, double density) {
  return density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

// Hertz impact of relative speed v: peak overlap, peak force, duration
// (Johnson 1985, §11.4): δm = (15 m* v²/(16 E* sqrt(R*)))^(2/5), Fm = 4/3 E* sqrt(R*) δm^1.5,
// tc = 2 δm/v ∫0^1 dx/sqrt(1 − x^(5/2)) = 2.943275 δm/v.
struct HertzImpact {
  double overlap, force, duration;
};
inline HertzImpact hertz_impact(double m_eff, double r_eff, double estar, double v) {
  const double dm = std::pow(15.0 * m_eff * v * v / (16.0 * estar * std::sqrt(r_eff)), 0.4);
  return {dm, 4.0 / 3.0 * estar * std::sqrt(r_eff) * std::pow(dm, 1.5), 2.0 * 1.4716376 * dm / v};
}

// Static Hertz overlap under load F: δ = (F / (4/3 E* sqrt(R*)))^(2/3).
inline double hertz_static_overlap(double load, double r_eff, double estar) {
  return std::pow(load / (4.0 / 3.0 * estar * std::sqrt(r_eff)), 2.0 / 3.0);
}

}  // namespace wetmix::testing
