// The liquid_bridge effect inside the DEM core: hysteresis of a pulled pair, a sphere hanging
// under a ceiling by its bridge, and momentum conservation in a bridged cluster.
#include <gtest/gtest.h>

#include <random>

#include "moisture/capillary_force.hpp"
#include "moisture/willett.hpp"
#include "wet_fixture.hpp"

using namespace wetmix;
using namespace wetmix::testing;

namespace {

// Pebble of paper Table 5 (ρ 2680, ν 0.35, R 6 mm) with the sand's shear modulus (1e8 Pa) to keep
// the steps few (no balance tested here depends on G), moisture 0.5 %.
constexpr double kR = 0.006, kRho = 2680.0, kG = 1e8, kNu = 0.35, kMoisture = 0.005;

core::Simulation pair_sim(const std::string& force, const std::string& rupture) {
  const std::vector<core::Material> mats{wet_material("pebble", kG, kNu, kRho, kR, kMoisture)};
  core::SimulationConfig cfg;
  cfg.gravity = Vec3::Zero();
  cfg.dt = 0.1 * core::rayleigh_time(kR, kRho, kG, kNu);
  cfg.skin = 1e-4;  // far below the rupture distance: the pair's range must widen the list
  const auto enabled = effects({"hertz_mindlin", "liquid_bridge"});
  const models::EffectOptions options{{"liquid_bridge", {{"force", force}, {"rupture", rupture}}}};
  return core::Simulation(mats, wet_pair_table(mats, enabled, options), cfg);
}

// Moves particle 0 along −x and particle 1 along +x at `speed` (< 0: towards each other) for
// one step; returns the surface gap and the x force on particle 0 (> 0: attraction).
std::pair<double, double> prescribed_step(core::Simulation& sim, double speed) {
  auto& s = sim.particles();
  const std::size_t a = index_of(s, 0), b = index_of(s, 1);
  s.velocity[a] = Vec3(-speed, 0, 0);
  s.velocity[b] = Vec3(speed, 0, 0);
  sim.step();
  const std::size_t a2 = index_of(s, 0), b2 = index_of(s, 1);
  return {(s.position[b2] - s.position[a2]).norm() - 2.0 * kR, s.force[a2].x()};
}

double analytic_rupture(const std::string& rule, double volume) {
  if (rule == "lian") return std::cbrt(volume);   // Lian et al. 1993, θ = 0
  const double v_star = volume / (kR * kR * kR);  // Willett eq. 15, θ = 0, R = R_p
  return kR * (std::cbrt(v_star) + 0.1 * std::pow(v_star, 2.0 / 3.0));
}

}  // namespace

// Pulled apart slowly, the bridge attracts with the force law up to s_c and not beyond; pushed
// back to half of s_c without touching, it stays broken; after a new contact it acts again.
TEST(LiquidBridgeDynamics, PairRupturesAtRuptureDistanceAndReformsOnlyOnContact) {
  const double volume = eq5_volume(kRho, kR, kMoisture);
  const double speed = 0.02;  // each sphere; 0.04 m/s of gap opening
  for (const auto& [force, rupture] : {std::pair<std::string, std::string>{"willett", "lian"},
                                       {"willett_simplified", "willett"},
                                       {"mikami", "lian"}}) {
    moisture::CapillaryModel model;
    model.law = force == "willett"              ? moisture::CapillaryLaw::willett
                : force == "willett_simplified" ? moisture::CapillaryLaw::willett_simplified
                                                : moisture::CapillaryLaw::mikami;
    const double s_c = analytic_rupture(rupture, volume);
    const double contact = moisture::capillary_force(0.0, volume, kR, kR, {}, model);
    auto sim = pair_sim(force, rupture);
    sim.add_particle(Vec3(-(kR - 5e-7), 0, 0), kR, 0);
    sim.add_particle(Vec3(kR - 5e-7, 0, 0), kR, 0);
    const double step_gap = 2.0 * speed * sim.dt();
    int attracted = 0;
    double last_attracted = 0.0, first_free = kInfinity;
    for (double gap = 0.0; gap < 1.3 * s_c;) {
      double fx;
      std::tie(gap, fx) = prescribed_step(sim, speed);
      if (gap <= 0.0) continue;
      const double expected =
          gap < s_c ? moisture::capillary_force(gap, volume, kR, kR, {}, model) : 0.0;
      ASSERT_NEAR(fx, expected, 1e-9 * contact) << force << " at gap " << gap;
      if (fx > 0.0) ++attracted, last_attracted = gap;
      if (fx == 0.0) first_free = std::min(first_free, gap);
    }
    EXPECT_GT(attracted, 100) << force;
    EXPECT_LT(s_c - last_attracted, 1.01 * step_gap) << force << ": attracts up to s_c";
    EXPECT_LT(first_free - s_c, 1.01 * step_gap) << force << ": free from s_c on";
    EXPECT_GE(first_free, s_c) << force;
    for (double gap = kInfinity; gap > 0.5 * s_c;) {
      double fx;
      std::tie(gap, fx) = prescribed_step(sim, -speed);
      ASSERT_EQ(fx, 0.0) << force << ": a ruptured bridge does not re-form across a gap";
    }
    double gap = 0.5 * s_c;
    while (gap > -1e-6) gap = prescribed_step(sim, -speed).first;  // touch again
    double fx = 0.0;
    while (gap < 0.3 * s_c) std::tie(gap, fx) = prescribed_step(sim, speed);
    EXPECT_NEAR(fx, moisture::capillary_force(gap, volume, kR, kR, {}, model), 1e-9 * contact)
        << force << ": the new contact formed a new bridge";
  }
}

namespace {

struct Hanging {
  double overlap;       // final overlap (> 0: still attached)
  double acceleration;  // mean z acceleration over the last 10 ms
};

// A wet pebble under a dry ceiling (z = 0, normal −z) under gravity g, starting at overlap δ0.
Hanging hang(double g, double start_overlap, double duration) {
  const std::vector<core::Material> mats{wet_material("pebble", kG, kNu, kRho, kR, kMoisture),
                                         wall_material("ceiling")};
  core::SimulationConfig cfg;
  cfg.gravity = Vec3(0, 0, -g);
  cfg.dt = 0.1 * core::rayleigh_time(kR, kRho, kG, kNu);
  core::Simulation sim(mats, wet_pair_table(mats, effects({"hertz_mindlin", "liquid_bridge"}), {}),
                       cfg);
  sim.add_wall(std::make_unique<core::PlaneWall>("ceiling", 1, Vec3::Zero(), -Vec3::UnitZ()));
  sim.add_particle(Vec3(0, 0, -(kR - start_overlap)), kR, 0);
  const auto steps = static_cast<std::uint64_t>(duration / sim.dt());
  const auto tail = static_cast<std::uint64_t>(0.01 / sim.dt());
  sim.run(steps - tail);
  const double v0 = sim.particles().velocity[0].z(), t0 = sim.time();
  sim.run(tail);
  const double z = sim.particles().position[0].z();
  return {kR + z, (sim.particles().velocity[0].z() - v0) / (sim.time() - t0)};
}

}  // namespace

// The particle–wall bridge (R2 = ∞: Willett with R = 2 R_p, V = the grain's share) holds the
// sphere while its weight is below the contact force, at the overlap where Hertz carries the
// difference; above it the sphere detaches, the bridge ruptures and the sphere falls freely.
TEST(LiquidBridgeDynamics, SphereHangsUnderCeilingOnlyBelowTheContactForce) {
  const double volume = wall_bridge_volume(kRho, kR, kMoisture);
  const double contact = moisture::willett_force(0.0, volume, kR, kInfinity, {});
  const double mass = sphere_mass(kR, kRho);
  const core::Material peb = wet_material("pebble", kG, kNu, kRho, kR, kMoisture);
  const double estar = e_star(peb, wall_material("ceiling"));
  {
    const double g = 0.9 * contact / mass;
    const double rest = hertz_static_overlap(contact - mass * g, kR, estar);
    const Hanging h = hang(g, rest, 0.05);
    EXPECT_NEAR(h.overlap / rest, 1.0, 1e-3) << "held where Hertz = F_contact − W";
  }
  {
    const double g = 1.1 * contact / mass;
    const double s_c = std::cbrt(volume);  // Lian et al. 1993, θ = 0
    const Hanging h = hang(g, 1e-9, 0.12);
    EXPECT_LT(h.overlap, -s_c) << "detached beyond the rupture distance";
    EXPECT_NEAR(h.acceleration / -g, 1.0, 1e-9) << "free fall once the bridge is gone";
  }
}

// Bridges are central pair forces: a cluster of wet spheres keeps its total momentum while
// bridges form, stretch and break (Newton's third law in the kernel).
TEST(LiquidBridgeDynamics, MomentumConservedWithBridges) {
  const double volume = eq5_volume(kRho, kR, kMoisture);
  auto sim = pair_sim("willett", "lian");
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  const double spacing = 2.0 * kR + 0.2 * std::cbrt(volume);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        sim.add_particle(spacing * Vec3(i, j, k), kR, 0, Vec3(u(rng), u(rng), u(rng)));
  const auto momentum = [&] {
    Vec3 p = Vec3::Zero();
    double scale = 0.0;
    for (std::size_t i = 0; i < sim.particles().size(); ++i) {
      p += sim.particles().mass[i] * sim.particles().velocity[i];
      scale += sim.particles().mass[i] * sim.particles().velocity[i].norm();
    }
    return std::pair{p, scale};
  };
  const auto [p0, scale] = momentum();
  std::size_t most_gap_bridges = 0;
  for (int n = 0; n < 4000; ++n) {
    sim.step();
    auto& list = sim.pair_list();
    const auto& s = sim.particles();
    std::size_t gap_bridges = 0;
    for (std::size_t p = 0; p < list.size(); ++p) {
      const auto [a, b] = list.pairs[p];
      gap_bridges += list.holds_state[p] && (s.position[a] - s.position[b]).norm() > 2.0 * kR;
    }
    most_gap_bridges = std::max(most_gap_bridges, gap_bridges);
  }
  EXPECT_GT(most_gap_bridges, 3u) << "bridges acted across gaps";
  EXPECT_LT((momentum().first - p0).norm(), 1e-12 * scale);
}
