// Helpers shared by the mesh-wall tests: sand grains (paper Table 5), a
// simulation with chosen effects, mesh walls and records of one particle.
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include "../verification/dem_fixture.hpp"
#include "core/mesh_wall.hpp"
#include "geometry/mesh_generators.hpp"

namespace wetmix::testing {

// Sand (paper Table 5): G = 1e8 Pa, ν = 0.25, ρ = 2500 kg/m³, so E = 2G(1 + ν).
inline const core::Material kSand = material("sand", 2.5e8, 0.25, 2500.0);
inline constexpr double kSandRadius = 0.0025;
inline constexpr double kGravity = 9.81;

struct SimSetup {
  Contact contact{0.3, 0.5};
  std::vector<const char*> effect_names{"hertz_mindlin"};
  models::EffectOptions options{};
  Vec3 gravity = Vec3(0, 0, -kGravity);
  double dt = 0.0;  // 0: 0.2 Rayleigh times of a sand grain (physics.md §6)
};

inline core::Simulation make_sim(const SimSetup& s) {
  const std::vector<core::Material> mats{kSand};
  core::SimulationConfig cfg;
  cfg.gravity = s.gravity;
  cfg.dt = s.dt > 0 ? s.dt : 0.2 * core::rayleigh_time(kSandRadius, 2500.0, 1e8, 0.25);
  std::vector<std::size_t> enabled;
  for (const char* n : s.effect_names) enabled.push_back(*models::effect_index(n));
  return core::Simulation(mats, pair_table(mats, enabled, s.contact, s.options), cfg);
}

inline std::unique_ptr<core::MeshWall> mesh_wall(geometry::TriangleMesh mesh,
                                                 geometry::MotionTimeline motion = {}) {
  return std::make_unique<core::MeshWall>("mesh", 0, geometry::MeshScene(std::move(mesh)),
                                          std::move(motion));
}

inline std::unique_ptr<core::PlaneWall> plane_wall(const Vec3& point, const Vec3& normal,
                                                   const Vec3& velocity = Vec3::Zero()) {
  return std::make_unique<core::PlaneWall>("plane", 0, point, normal, velocity);
}

// A closed box [-0.05, 0.05]³ m and in it a blade (0.08 × 0.006 × 0.03 m on
// the floor) turning at 30 rad/s about z: walls 0 and 1 of the stirred-box tests.
// The blade turns from `start` (s); at rest before.
inline void add_stirred_box(core::Simulation& sim, double start = 0.0) {
  sim.add_wall(mesh_wall(geometry::make_box(Vec3(-0.05, -0.05, -0.05), Vec3(0.05, 0.05, 0.05),
                                            geometry::NormalDirection::Inward)));
  geometry::MotionTimeline spin;
  spin.add(geometry::Rotate{.axis = Vec3::UnitZ(), .angular_speed = 30.0, .start = start});
  sim.add_wall(
      mesh_wall(geometry::make_box(Vec3(-0.04, -0.003, -0.05), Vec3(0.04, 0.003, -0.02)), spin));
}

// Square plate z = 0 over [-half, half]², n × n cells of two triangles.
inline geometry::TriangleMesh square_plate(double half, int n) {
  return geometry::make_rectangle(Vec3(-half, -half, 0), Vec3(2 * half, 0, 0), Vec3(0, 2 * half, 0),
                                  n, n);
}

// Static Hertz overlap of a sand grain on a sand wall under load `load`.
inline double sand_wall_overlap(double load, double radius = kSandRadius) {
  return hertz_static_overlap(load, radius, e_star(kSand, kSand));
}

// One particle's state after every step.
struct Track {
  std::vector<Vec3> position, velocity, omega, force, torque;
};

inline Track run_tracked(core::Simulation& sim, int steps) {
  Track t;
  const auto& p = sim.particles();
  for (int s = 0; s < steps; ++s) {
    sim.step();
    t.position.push_back(p.position[0]);
    t.velocity.push_back(p.velocity[0]);
    t.omega.push_back(p.omega[0]);
    t.force.push_back(p.force[0]);
    t.torque.push_back(p.torque[0]);
  }
  return t;
}

// Largest |a_k − b_k| over two histories.
inline double max_difference(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double d = 0.0;
  for (std::size_t k = 0; k < a.size() && k < b.size(); ++k) d = std::max(d, (a[k] - b[k]).norm());
  return d;
}

inline double max_norm(const std::vector<Vec3>& a) {
  double m = 0.0;
  for (const Vec3& v : a) m = std::max(m, v.norm());
  return m;
}

}  // namespace wetmix::testing
