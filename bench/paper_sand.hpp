// The paper's sand for benchmarks: Table 5 (ρ 2500 kg/m³, G 1e8 Pa, ν 0.25) and
// the sand–sand contact of Table 6 (e 0.05, μ 0.32, μr 0.15), Hertz–Mindlin with
// rolling friction, dt = 0.2 T_R of a 5 mm grain (physics.md §6).
#pragma once

#include <vector>

#include "core/simulation.hpp"
#include "core/time_step.hpp"

namespace wetmix::bench {

inline core::Simulation paper_sand_engine(double radius, int threads) {
  core::Material sand;
  sand.name = "sand";
  sand.props.density = 2500;
  sand.props.shear_modulus = 1e8;
  sand.props.poisson_ratio = 0.25;
  const std::vector<core::Material> mats{sand};
  const std::vector<std::size_t> fx{*models::effect_index("hertz_mindlin"),
                                    *models::effect_index("rolling_friction")};
  core::PairTable table(mats, fx, {}, [](std::size_t, std::size_t) {
    core::InteractionValues v;
    v.numbers = {{"restitution", 0.05}, {"static_friction", 0.32}, {"rolling_friction", 0.15}};
    return v;
  });
  core::SimulationConfig cfg;
  cfg.dt = 0.2 * core::rayleigh_time(radius, 2500, 1e8, 0.25);
  cfg.threads = threads;
  return core::Simulation(mats, table, cfg);
}

}  // namespace wetmix::bench
