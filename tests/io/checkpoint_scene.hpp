// A small granular scene for the checkpoint tests: a few hundred polydisperse
// spheres of two materials falling onto a floor plane, Hertz–Mindlin with
// damping and friction plus EPSD2 rolling friction (both keep contact history).
#pragma once

#include <memory>
#include <random>

#include "core/simulation.hpp"
#include "core/time_step.hpp"

namespace wetmix::testing {

inline std::vector<core::Material> scene_materials(std::size_t count = 2) {
  std::vector<core::Material> mats(count);
  for (std::size_t m = 0; m < count; ++m) {
    mats[m].name = m == 0 ? "sand" : "pebble";
    mats[m].props.density = m == 0 ? 2500.0 : 2650.0;
    mats[m].props.shear_modulus = m == 0 ? 1.0e8 : 1.2e8;
    mats[m].props.poisson_ratio = 0.25;
  }
  return mats;
}

inline core::PairTable scene_pairs(const std::vector<core::Material>& mats) {
  const std::vector<std::size_t> enabled{*models::effect_index("hertz_mindlin"),
                                         *models::effect_index("rolling_friction")};
  const models::EffectOptions options{{"rolling_friction", {{"model", "epsd2"}}}};
  return core::PairTable(mats, enabled, options, [](std::size_t, std::size_t) {
    core::InteractionValues v;
    v.numbers = {{"restitution", 0.5}, {"static_friction", 0.5}, {"rolling_friction", 0.1}};
    return v;
  });
}

// dt = 0.2 T_R of the smallest sphere (EDEM's 20 % Rayleigh rule, physics.md §6).
inline std::unique_ptr<core::Simulation> empty_scene(int threads, std::size_t materials = 2,
                                                     double dt_fraction = 0.2) {
  const auto mats = scene_materials(materials);
  core::SimulationConfig config;
  config.threads = threads;
  config.dt = dt_fraction * core::rayleigh_time(0.002, 2500.0, 1.0e8, 0.25);
  auto sim = std::make_unique<core::Simulation>(mats, scene_pairs(mats), config);
  sim->add_wall(
      std::make_unique<core::PlaneWall>("floor", 0, core::Vec3::Zero(), core::Vec3::UnitZ()));
  return sim;
}

// A 10 × 10 × layers lattice with gaps of 0.4–2.0 mm, falling at about 0.3 m/s
// with random velocities of ±0.3 m/s and spin, the lowest layer just above the floor.
inline void pour(core::Simulation& sim, int layers, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double pitch = 0.0060;
  for (int z = 0; z < layers; ++z)
    for (int y = 0; y < 10; ++y)
      for (int x = 0; x < 10; ++x) {
        const double r = 0.0024 + 0.0004 * u(rng);
        const core::Vec3 at(pitch * x, pitch * y, 0.0031 + pitch * z);
        const core::Vec3 v(0.3 * u(rng), 0.3 * u(rng), -0.3 + 0.3 * u(rng));
        const core::Vec3 w(20 * u(rng), 20 * u(rng), 20 * u(rng));
        sim.add_particle(at, r, (x + y + z) % static_cast<int>(sim.materials().size()), v, w);
      }
}

}  // namespace wetmix::testing
