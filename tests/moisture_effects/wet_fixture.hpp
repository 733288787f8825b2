// Wet materials and simulations for the moisture-effect tests (paper Table 5 grains).
#pragma once

#include <cmath>
#include <limits>
#include <numbers>

#include "../verification/dem_fixture.hpp"

namespace wetmix::testing {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

// A grain material with moisture ω (dry basis) and nominal radius R.
inline core::Material wet_material(const std::string& name, double shear_modulus, double poisson,
                                   double density, double radius, double moisture) {
  core::Material m = material(name, 2.0 * shear_modulus * (1.0 + poisson), poisson, density);
  m.props.nominal_radius = radius;
  m.props.moisture = moisture;
  return m;
}

inline core::Material wall_material(const std::string& name) {
  core::Material m = material(name, 2.0 * 1e8 * 1.35, 0.35, 2680.0);
  m.props.is_wall = true;
  return m;
}

// Paper eq. 5: V = 8 π ρ_p R³ ω / (3 n_c ρ_l), two like grains.
inline double eq5_volume(double density, double radius, double moisture, double n_c = 6.0,
                         double liquid_density = 1000.0) {
  return 8.0 * std::numbers::pi * density * std::pow(radius, 3) * moisture /
         (3.0 * n_c * liquid_density);
}

// One grain's share V_w / n_c, V_w = ω 4/3 π R³ ρ_p / ρ_l (physics.md §5): the particle–wall
// bridge.
inline double wall_bridge_volume(double density, double radius, double moisture, double n_c = 6.0,
                                 double liquid_density = 1000.0) {
  return 0.5 * eq5_volume(density, radius, moisture, n_c, liquid_density);
}

// Pair table with the same restitution and friction for every pair plus string keys.
inline core::PairTable wet_pair_table(const std::vector<core::Material>& mats,
                                      const std::vector<std::size_t>& enabled,
                                      const models::EffectOptions& options,
                                      const std::map<std::string, std::string>& strings = {},
                                      const std::map<std::string, double>& numbers = {}) {
  return core::PairTable(mats, enabled, options, [&](std::size_t, std::size_t) {
    core::InteractionValues v;
    v.numbers = {{"restitution", 0.3}, {"static_friction", 0.5}};
    v.numbers.insert(numbers.begin(), numbers.end());
    v.strings = strings;
    return v;
  });
}

// Index of the particle with the given id (the store is reordered by the neighbour grid).
inline std::size_t index_of(const core::ParticleStore& s, std::uint32_t id) {
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.id[i] == id) return i;
  return s.size();
}

}  // namespace wetmix::testing
