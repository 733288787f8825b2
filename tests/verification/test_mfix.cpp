// MFiX DEM verification cases DEM-01…05 as LAMMPS reproduces them
// (unittest/granular/test_dem_0*), plus the static Hertz overlap. DEM-06
// (terminal velocity in a fluid) needs drag, which wetmix does not model.
#include <gtest/gtest.h>

#include "dem_fixture.hpp"

using namespace wetmix;
using namespace wetmix::testing;

namespace {

const core::Material kGlass = material("glass", 5.0e10, 0.3, 2600.0);

core::Simulation floor_sim(const Contact& c, double dt, const models::EffectOptions& opt = {},
                           std::initializer_list<const char*> fx = {"hertz_mindlin"}) {
  const std::vector<core::Material> mats{kGlass};
  core::SimulationConfig cfg;
  cfg.dt = dt;
  core::Simulation sim(mats, pair_table(mats, effects(fx), c, opt), cfg);
  sim.add_wall(std::make_unique<core::PlaneWall>("floor", 0, Vec3::Zero(), Vec3::UnitZ()));
  return sim;
}

// Apex heights (bottom of the sphere above the floor) of successive bounces.
std::vector<double> bounce_apexes(double e, double h0, int bounces) {
  const double r = 0.05;
  auto sim = floor_sim(Contact{e, 0.0}, 4e-6);
  sim.add_particle(Vec3(0, 0, r + h0), r, 0);
  std::vector<double> apex;
  double prev_v = 0.0;
  while (static_cast<int>(apex.size()) < bounces && sim.time() < 10.0) {
    sim.step();
    const double v = sim.particles().velocity[0].z();
    if (prev_v > 0.0 && v <= 0.0) apex.push_back(sim.particles().position[0].z() - r);
    prev_v = v;
  }
  return apex;
}

}  // namespace

// DEM-01: free fall and first bounce: the apex is e² h0 (energy after impact e² mgh0).
TEST(MfixDem, Dem01FreeFallBounce) {
  for (double e : {0.5, 0.9}) {
    const auto apex = bounce_apexes(e, 0.5, 1);
    ASSERT_EQ(apex.size(), 1u);
    EXPECT_NEAR(apex[0] / (e * e * 0.5), 1.0, 0.005)
        << "e = " << e << " ratio " << apex[0] / (e * e * 0.5);
  }
}

// DEM-02: repeated bouncing: h_n = e^(2n) h0.
TEST(MfixDem, Dem02RepeatedBounce) {
  const double e = 0.8, h0 = 0.5;
  const auto apex = bounce_apexes(e, h0, 4);
  ASSERT_EQ(apex.size(), 4u);
  for (int n = 1; n <= 4; ++n)
    EXPECT_NEAR(apex[n - 1] / (std::pow(e, 2 * n) * h0), 1.0, 0.01) << "bounce " << n;
}

// DEM-03: two-particle stack settles to the static Hertz overlaps
// δ = (F/(4/3 E* sqrt(R*)))^(2/3) with F = m2 g (top) and (m1+m2) g (bottom).
TEST(MfixDem, Dem03TwoParticleStack) {
  const double r = 0.05, g = 9.81;
  auto sim = floor_sim(Contact{0.3, 0.0}, 4e-6);
  sim.add_particle(Vec3(0, 0, r), r, 0);
  sim.add_particle(Vec3(0, 0, 3 * r + 1e-5), r, 0);
  sim.run(100000);
  const auto& p = sim.particles();
  const double m = p.mass[0];
  const double estar = e_star(kGlass, kGlass);
  int bottom = p.position[0].z() < p.position[1].z() ? 0 : 1;
  const double d_floor = r - p.position[bottom].z();
  const double d_pair = 2 * r - (p.position[1] - p.position[0]).norm();
  EXPECT_NEAR(d_floor / hertz_static_overlap(2 * m * g, r, estar), 1.0, 1e-3);
  EXPECT_NEAR(d_pair / hertz_static_overlap(m * g, r / 2, estar), 1.0, 1e-3);
}

// A sphere at rest on a plane settles to the Hertz static overlap within 0.1 %.
TEST(MfixDem, SphereRestsAtHertzOverlap) {
  const double r = 0.0025, g = 9.81;
  const core::Material sand = material("sand", 2.0 * 1e8 * 1.25, 0.25, 2500.0);  // G = 1e8 Pa
  const std::vector<core::Material> mats{sand};
  core::SimulationConfig cfg;
  const double tr = core::rayleigh_time(r, 2500.0, 1e8, 0.25);
  cfg.dt = 0.05 * tr;
  core::Simulation sim(mats, pair_table(mats, effects({"hertz_mindlin"}), Contact{0.5, 0.3}), cfg);
  sim.add_wall(std::make_unique<core::PlaneWall>("floor", 0, Vec3::Zero(), Vec3::UnitZ()));
  sim.add_particle(Vec3(0, 0, r + 1e-6), r, 0);
  sim.run(200000);
  const double m = sim.particles().mass[0];
  const double expect = hertz_static_overlap(m * g, r, e_star(sand, sand));
  EXPECT_NEAR((r - sim.particles().position[0].z()) / expect, 1.0, 1e-3);
}

// DEM-04: a sphere launched sliding without spin on a rough plane rolls after
// t = 2u0/(7μg) at u = 5u0/7.
TEST(MfixDem, Dem04SlideThenRoll) {
  const double r = 0.05, u0 = 1.0, mu = 0.3, g = 9.81;
  auto sim = floor_sim(Contact{0.5, mu}, 4e-6);
  sim.add_particle(
      Vec3(0, 0, r - hertz_static_overlap(sphere_mass(r, 2600) * g, r, e_star(kGlass, kGlass))), r,
      0, Vec3(u0, 0, 0));
  const double t_roll = 2 * u0 / (7 * mu * g);
  double t_seen = -1.0;
  while (sim.time() < 2 * t_roll) {
    sim.step();
    const auto& p = sim.particles();
    const double slip = p.velocity[0].x() - r * p.omega[0].y();
    if (t_seen < 0 && slip < 1e-3 * u0) t_seen = sim.time();
  }
  EXPECT_NEAR(sim.particles().velocity[0].x() / (5 * u0 / 7), 1.0, 0.005);
  EXPECT_NEAR(t_seen / t_roll, 1.0, 0.01);
}
