// Invariants: energy in an undamped frictionless box, linear and angular
// momentum in colliding clouds with friction, damping and CDT rolling friction.
#include <gtest/gtest.h>

#include <random>

#include "dem_fixture.hpp"

using namespace wetmix;
using namespace wetmix::testing;

namespace {

const core::Material kSand = material("sand", 2 * 1e8 * 1.25, 0.25, 2500.0);  // paper Table 5

// Places n spheres of radius r on a jittered lattice inside [lo, hi]³ with
// random velocities of scale v.
void fill_lattice(core::Simulation& sim, int n, double r, double lo, double hi, double v,
                  unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double pitch = 2.4 * r;
  const int per_side = static_cast<int>((hi - lo - 2 * r) / pitch) + 1;
  int placed = 0;
  for (int z = 0; z < per_side && placed < n; ++z)
    for (int y = 0; y < per_side && placed < n; ++y)
      for (int x = 0; x < per_side && placed < n; ++x, ++placed) {
        const Vec3 p = Vec3::Constant(lo + r + 0.1 * r) + pitch * Vec3(x, y, z) +
                       0.1 * r * Vec3(u(rng), u(rng), u(rng));
        sim.add_particle(p, r, 0, v * Vec3(u(rng), u(rng), u(rng)));
      }
  ASSERT_EQ(placed, n);
}

// Kinetic + Hertz elastic energy (8/15) E* sqrt(R*) δ^(5/2) over pairs and walls.
double total_energy(const core::Simulation& sim, double box_lo, double box_hi) {
  const auto& p = sim.particles();
  const double estar = e_star(kSand, kSand);
  double e = sim.kinetic_energy();
  const auto elastic = [&](double d, double reff) {
    return d > 0 ? 8.0 / 15.0 * estar * std::sqrt(reff) * std::pow(d, 2.5) : 0.0;
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double d = p.radius[i] + p.radius[j] - (p.position[i] - p.position[j]).norm();
      e += elastic(d, p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]));
    }
    for (int a = 0; a < 3; ++a) {
      e += elastic(p.radius[i] - (p.position[i][a] - box_lo), p.radius[i]);
      e += elastic(p.radius[i] - (box_hi - p.position[i][a]), p.radius[i]);
    }
  }
  return e;
}

}  // namespace

// 1000 particles in a box of six planes, no gravity, e = 1, μ = 0: velocity Verlet
// keeps the total energy to 1e-6 over 1e5 steps.
TEST(Invariants, EnergyConservedInElasticBox) {
  const std::vector<core::Material> mats{kSand};
  const double r = 0.0025, lo = 0.0, hi = 0.08, v = 0.5;
  core::SimulationConfig cfg;
  cfg.gravity = Vec3::Zero();
  const double m = sphere_mass(r, 2500);
  const double tc =
      core::hertz_contact_time(m / 2, r / 2, e_star(kSand, kSand), 2 * std::sqrt(3.0) * v);
  cfg.dt = tc / 400;
  core::Simulation sim(mats, pair_table(mats, effects({"hertz_mindlin"}), Contact{1.0, 0.0}), cfg);
  for (int a = 0; a < 3; ++a) {
    Vec3 n = Vec3::Zero();
    n[a] = 1;
    sim.add_wall(std::make_unique<core::PlaneWall>("lo", 0, Vec3::Constant(lo), n));
    sim.add_wall(std::make_unique<core::PlaneWall>("hi", 0, Vec3::Constant(hi), -n));
  }
  fill_lattice(sim, 1000, r, lo, hi, v, 7);
  const double e0 = total_energy(sim, lo, hi);
  double worst = 0.0;
  for (int block = 0; block < 20; ++block) {
    sim.run(5000);
    worst = std::max(worst, std::abs(total_energy(sim, lo, hi) / e0 - 1.0));
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(sim.rebuild_count(), 10u);  // the particles really moved through the grid
}

// Colliding cloud with friction, damping and EPSD2 rolling friction (equal and
// opposite torques): Σ m v and Σ (x × m v + I ω) stay constant. (The constant-
// torque forms are not tested here: type A acts on each particle on its own, and
// the CDT guard, which stops a spin instead of reversing it, clips one side.)
TEST(Invariants, MomentumConservedInCollisions) {
  const std::vector<core::Material> mats{kSand};
  const double r = 0.0025, size = 0.045;
  core::SimulationConfig cfg;
  cfg.gravity = Vec3::Zero();
  cfg.dt = 0.2 * core::rayleigh_time(r, 2500, 1e8, 0.25);
  Contact c{0.3, 0.5, 0.2};
  core::Simulation sim(mats,
                       pair_table(mats, effects({"hertz_mindlin", "rolling_friction"}), c,
                                  {{"rolling_friction", {{"model", "epsd2"}}}}),
                       cfg);
  fill_lattice(sim, 343, r, 0.0, size, 0.1, 11);
  auto& cloud = sim.particles();
  for (std::size_t i = 0; i < cloud.size(); ++i)  // the cloud collapses on itself
    cloud.velocity[i] -= 10.0 * (cloud.position[i] - Vec3::Constant(0.5 * size));
  const auto momenta = [&] {
    const auto& p = sim.particles();
    Vec3 lin = Vec3::Zero(), ang = Vec3::Zero();
    double scale = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      lin += p.mass[i] * p.velocity[i];
      ang += p.position[i].cross(p.mass[i] * p.velocity[i]) + p.inertia[i] * p.omega[i];
      scale += p.mass[i] * p.velocity[i].norm();
    }
    return std::tuple{lin, ang, scale};
  };
  const auto [l0, a0, s0] = momenta();
  std::size_t most_contacts = 0;
  for (int block = 0; block < 20; ++block) {
    sim.run(500);
    most_contacts = std::max(most_contacts, sim.contact_count());
  }
  ASSERT_GT(most_contacts, 100u);
  const auto [l1, a1, s1] = momenta();
  EXPECT_LT((l1 - l0).norm(), 1e-12 * s0);
  EXPECT_LT((a1 - a0).norm(), 1e-12 * s0 * size);
  EXPECT_LT(s1, s0);  // and the collisions dissipated energy
}

// The same run on one and on two threads agrees to round-off.
TEST(Invariants, ThreadCountDoesNotChangeResults) {
  const std::vector<core::Material> mats{kSand};
  const double r = 0.0025;
  std::vector<Vec3> final_positions[2];
  for (int threads : {1, 2}) {
    core::SimulationConfig cfg;
    cfg.dt = 0.2 * core::rayleigh_time(r, 2500, 1e8, 0.25);
    cfg.threads = threads;
    core::Simulation sim(mats, pair_table(mats, effects({"hertz_mindlin"}), Contact{0.5, 0.5}),
                         cfg);
    sim.add_wall(std::make_unique<core::PlaneWall>("floor", 0, Vec3::Zero(), Vec3::UnitZ()));
    fill_lattice(sim, 200, r, 0.0, 0.04, 0.1, 3);
    sim.run(2000);
    auto& out = final_positions[threads - 1];
    const auto& p = sim.particles();
    out.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) out[p.id[i]] = p.position[i];
  }
  double worst = 0.0;
  for (std::size_t i = 0; i < final_positions[0].size(); ++i)
    worst = std::max(worst, (final_positions[0][i] - final_positions[1][i]).norm());
  EXPECT_LT(worst, 1e-9);
}
