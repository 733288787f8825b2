// Rolling friction (EDEM type A, CDT, EPSD2) and linear cohesion against their
// analytic balances.
#include <gtest/gtest.h>

#include "dem_fixture.hpp"

using namespace wetmix;
using namespace wetmix::testing;

namespace {

// Pebble density and Poisson ratio (paper Table 5) with a softer shear modulus
// (1e8 Pa, the sand's) to keep the steps few: the balances tested do not depend on G.
const core::Material kPebble = material("pebble", 2 * 1e8 * 1.35, 0.35, 2680.0);

core::Simulation rolling_sim(const std::string& model, double mu_r, const Vec3& plane_normal) {
  const std::vector<core::Material> mats{kPebble};
  core::SimulationConfig cfg;
  cfg.dt = 0.1 * core::rayleigh_time(0.006, 2680, 1e8, 0.35);
  Contact c{0.5, 0.6, mu_r};
  core::Simulation sim(mats,
                       pair_table(mats, effects({"hertz_mindlin", "rolling_friction"}), c,
                                  {{"rolling_friction", {{"model", model}}}}),
                       cfg);
  sim.add_wall(std::make_unique<core::PlaneWall>("floor", 0, Vec3::Zero(), plane_normal));
  return sim;
}

double rest_overlap(double r, double load) {
  return hertz_static_overlap(load, r, e_star(kPebble, kPebble));
}

}  // namespace

// A rolling sphere on a flat plane decelerates at a = −(5/7) μr g (I = 2/5 mR²):
// m a = F, I α = −F R − μr m g R, a = α R.
TEST(RollingFriction, RollingSphereDecelerates) {
  const double r = 0.006, mu_r = 0.1, g = 9.81, v0 = 0.5;
  for (const char* model : {"type_a", "cdt", "epsd2"}) {
    auto sim = rolling_sim(model, mu_r, Vec3::UnitZ());
    const double m = sphere_mass(r, 2680);
    sim.add_particle(Vec3(0, 0, r - rest_overlap(r, m * g)), r, 0, Vec3(v0, 0, 0),
                     Vec3(0, v0 / r, 0));
    sim.run(static_cast<std::uint64_t>(0.05 / sim.dt()));  // let EPSD2's spring mobilise
    const double t0 = sim.time(), u0 = sim.particles().velocity[0].x();
    sim.run(static_cast<std::uint64_t>(0.2 / sim.dt()));
    const double a = (sim.particles().velocity[0].x() - u0) / (sim.time() - t0);
    EXPECT_NEAR(a / (-5.0 / 7.0 * mu_r * g), 1.0, 0.01) << model;
  }
}

// On an incline the sphere stays put below tanθ = μr and rolls above with
// a = (5/7) g (sinθ − μr cosθ).
TEST(RollingFriction, InclineThreshold) {
  const double r = 0.006, mu_r = 0.1, g = 9.81;
  for (const char* model : {"type_a", "cdt"}) {
    for (double ratio : {0.8, 1.25}) {
      const double theta = std::atan(ratio * mu_r);
      const Vec3 n(-std::sin(theta), 0, std::cos(theta));  // plane falling towards −x
      auto sim = rolling_sim(model, mu_r, n);
      const double m = sphere_mass(r, 2680);
      const Vec3 x0 = (r - rest_overlap(r, m * g * std::cos(theta))) * n;
      sim.add_particle(x0, r, 0);
      const double duration = 0.3;
      sim.run(static_cast<std::uint64_t>(duration / sim.dt()));
      const Vec3 downhill(-std::cos(theta), 0, -std::sin(theta));  // unit, along the plane, down
      const double s = (sim.particles().position[0] - x0).dot(downhill);
      if (ratio < 1.0) {
        // Type A holds (its torque acts against the spin the other torques would
        // cause): only the tangential spring's elastic deflection, ~0.1 µm, shows.
        // CDT acts only once a spin exists, so it creeps by a few µm (the known CDT
        // jitter, physics.md §2) — still 3000× less than rolling above the threshold.
        const double tolerance = std::string(model) == "type_a" ? 1e-6 : 1e-5;
        EXPECT_LT(std::abs(s), tolerance) << model << " must stay put";
      } else {
        const double a = 5.0 / 7.0 * g * (std::sin(theta) - mu_r * std::cos(theta));
        EXPECT_NEAR(s / (0.5 * a * duration * duration), 1.0, 0.03) << model;
      }
    }
  }
}

namespace {

// Net normal force of a cohesive Hertz contact: Fh(δ) − k π R δ (hertz area).
double cohesive_force(double d, double r, double estar, double k) {
  return 4.0 / 3.0 * estar * std::sqrt(r) * std::pow(d, 1.5) - k * std::numbers::pi * r * d;
}

// The stable overlap (above the force minimum) carrying `load`; bisection.
double cohesive_equilibrium(double load, double r, double estar, double k) {
  const double d_min = std::pow(k * std::numbers::pi * r / (2 * estar * std::sqrt(r)), 2.0);
  double lo = d_min, hi = d_min + 1.0;
  while (cohesive_force(hi, r, estar, k) < load) hi *= 2;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (cohesive_force(mid, r, estar, k) < load ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

core::Simulation cohesive_sim(double k, const Vec3& gravity, const Vec3& plane_normal) {
  const std::vector<core::Material> mats{kPebble};
  core::SimulationConfig cfg;
  cfg.gravity = gravity;
  cfg.dt = 0.1 * core::rayleigh_time(0.006, 2680, 1e8, 0.35);
  Contact c{0.3, 0.5, 0.0, k};
  core::Simulation sim(mats, pair_table(mats, effects({"hertz_mindlin", "linear_cohesion"}), c),
                       cfg);
  sim.add_wall(std::make_unique<core::PlaneWall>("plane", 0, Vec3::Zero(), plane_normal));
  return sim;
}

}  // namespace

// A cohesive sphere resting on a plane settles where Hertz balances weight + k·A.
TEST(LinearCohesion, EquilibriumOverlap) {
  const double r = 0.006, g = 9.81, k = 2e7;
  auto sim = cohesive_sim(k, Vec3(0, 0, -g), Vec3::UnitZ());
  const double m = sphere_mass(r, 2680);
  const double estar = e_star(kPebble, kPebble);
  sim.add_particle(Vec3(0, 0, r - 1e-7), r, 0);
  sim.run(static_cast<std::uint64_t>(0.05 / sim.dt()));
  const double d = r - sim.particles().position[0].z();
  EXPECT_NEAR(d / cohesive_equilibrium(m * g, r, estar, k), 1.0, 1e-3);
}

// Hung under a ceiling, the sphere holds a pull below the analytic pull-off force
// F = max_δ (k π R δ − Fh(δ)) and falls off above it.
TEST(LinearCohesion, PullOffForce) {
  const double r = 0.006, k = 2e7;
  const double m = sphere_mass(r, 2680);
  const double estar = e_star(kPebble, kPebble);
  const double d_star = std::pow(k * std::numbers::pi * r / (2 * estar * std::sqrt(r)), 2.0);
  const double pull_off = -cohesive_force(d_star, r, estar, k);
  for (double ratio : {0.97, 1.03}) {
    const double g = ratio * pull_off / m;
    auto sim = cohesive_sim(k, Vec3(0, 0, -g), -Vec3::UnitZ());  // ceiling at z = 0
    const double d0 = ratio < 1 ? cohesive_equilibrium(-ratio * pull_off, r, estar, k) : d_star;
    sim.add_particle(Vec3(0, 0, -(r - d0)), r, 0);
    double gap = 0.0;
    for (std::uint64_t n = 0; n < static_cast<std::uint64_t>(0.02 / sim.dt()) && gap <= 0.0; ++n) {
      sim.step();
      gap = -sim.particles().position[0].z() - r;
    }
    if (ratio < 1)
      EXPECT_LT(gap, 0.0) << "holds below the pull-off force";
    else
      EXPECT_GT(gap, 0.0) << "detaches above it";
  }
}
