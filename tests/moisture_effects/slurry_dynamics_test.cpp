// slurry_cohesion_loss in the running kernel: a slurry-wet sand grain hung under a ceiling by its
// from_moisture cohesion holds below the analytic pull-off force of the reduced k = f k_m and falls
// off above it, although the full k_m would still hold it.
#include <gtest/gtest.h>

#include <cmath>

#include "wet_fixture.hpp"

using namespace wetmix;
using namespace wetmix::testing;

namespace {

constexpr double kR = 0.0025, kRho = 2500.0, kG = 1e8, kNu = 0.25;  // paper Table 5 sand
constexpr double kMoisture = 0.121;                                 // Table 2's wettest sand
constexpr double kWidth = 0.01;
const double kRetained = std::exp(-(kMoisture - 0.109) / kWidth);  // paper §3.1.2 threshold

// Attraction minus Hertz at a plane (A = π R δ, R* = R): k π R δ − 4/3 E* sqrt(R) δ^1.5.
double net_pull(double d, double estar, double k) {
  return k * std::numbers::pi * kR * d - 4.0 / 3.0 * estar * std::sqrt(kR) * std::pow(d, 1.5);
}

// Its maximum (the pull-off force) is at δ* = (k π R / (2 E* sqrt(R)))².
double peak_overlap(double estar, double k) {
  return std::pow(k * std::numbers::pi * kR / (2.0 * estar * std::sqrt(kR)), 2.0);
}

// The stable overlap (above δ*) at which the net pull carries `load`; bisection.
double hanging_overlap(double load, double estar, double k) {
  double lo = peak_overlap(estar, k), hi = 2.0 * lo;
  while (net_pull(hi, estar, k) > load) hi *= 2.0;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (net_pull(mid, estar, k) > load ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

const std::vector<core::Material> kMaterials{wet_material("sand", kG, kNu, kRho, kR, kMoisture),
                                             wall_material("ceiling")};

// Under the ceiling (z = 0, normal −z) at gravity g from overlap δ0: still attached after 20 ms?
bool holds(const std::vector<std::size_t>& enabled, double g, double start_overlap) {
  core::SimulationConfig cfg;
  cfg.gravity = Vec3(0, 0, -g);
  cfg.dt = 0.1 * core::rayleigh_time(kR, kRho, kG, kNu);
  core::Simulation sim(
      kMaterials,
      wet_pair_table(kMaterials, enabled, {}, {{"cohesion_energy_density", "from_moisture"}},
                     {{"slurry_decay_width", kWidth}}),
      cfg);
  sim.add_wall(std::make_unique<core::PlaneWall>("ceiling", 1, Vec3::Zero(), -Vec3::UnitZ()));
  sim.add_particle(Vec3(0, 0, -(kR - start_overlap)), kR, 0);
  for (std::uint64_t n = 0; n < static_cast<std::uint64_t>(0.02 / sim.dt()); ++n) {
    sim.step();
    if (-sim.particles().position[0].z() - kR > 0.0) return false;
  }
  return true;
}

}  // namespace

TEST(SlurryCohesionLossDynamics, HangingGrainFollowsTheReducedPullOffForce) {
  const models::PairInputs in{kMaterials[0].props,
                              kMaterials[1].props,
                              {},
                              {{"cohesion_energy_density", "from_moisture"}},
                              {}};
  const double k_m = models::LinearCohesion::configure(in).k;
  ASSERT_GT(k_m, 0.0);
  const double k = kRetained * k_m;
  const double estar = e_star(kMaterials[0], kMaterials[1]);
  const double pull_off = net_pull(peak_overlap(estar, k), estar, k);
  const double mass = sphere_mass(kR, kRho);
  const auto with_loss = effects({"hertz_mindlin", "linear_cohesion", "slurry_cohesion_loss"});
  const double below = 0.97 * pull_off;
  EXPECT_TRUE(holds(with_loss, below / mass, hanging_overlap(below, estar, k)));
  const double above = 1.03 * pull_off;
  EXPECT_FALSE(holds(with_loss, above / mass, peak_overlap(estar, k)));
  // Without the loss the same pull is far below k_m's pull-off: the grain stays.
  EXPECT_TRUE(holds(effects({"hertz_mindlin", "linear_cohesion"}), above / mass,
                    hanging_overlap(above, estar, k_m)));
}
