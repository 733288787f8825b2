// A grain in a box of 12 triangles against a box of six analytic planes:
// the same bounces (restitution, rebound direction; Chrono DEM-Engine issue
// #73), and in a corner the static Hertz overlap on each wall under its share
// of gravity (paper eq. 1, R* = R).
#include <gtest/gtest.h>

#include <cmath>

#include "mesh_wall_fixture.hpp"

using namespace wetmix;
using namespace wetmix::testing;

namespace {

constexpr double kBox = 0.1;  // inner size of the box [0, 0.1]³

void add_plane_box(core::Simulation& sim) {
  for (int axis = 0; axis < 3; ++axis) {
    const Vec3 n = Vec3::Unit(axis);
    sim.add_wall(plane_wall(Vec3::Zero(), n));
    sim.add_wall(plane_wall(kBox * n, -n));
  }
}

void add_mesh_box(core::Simulation& sim) {
  sim.add_wall(mesh_wall(
      geometry::make_box(Vec3::Zero(), Vec3::Constant(kBox), geometry::NormalDirection::Inward)));
}

// A 6 mm pebble thrown into the box, 100 steps per Hertz contact at 1 m/s; it
// meets the floor after 0.04 s and the wall x = 0.1 after 0.06 s.
Track throw_pebble(void (*add_box)(core::Simulation&), double restitution) {
  const double r = 0.006;
  const double m = sphere_mass(r, 2500.0);
  SimSetup setup;
  setup.contact = Contact{restitution, 0.3};
  setup.dt = core::hertz_contact_time(m, r, e_star(kSand, kSand), 1.0) / 100;
  auto sim = make_sim(setup);
  add_box(sim);
  sim.add_particle(Vec3(0.07, 0.04, 0.05), r, 0, Vec3(0.4, 0.25, -1.0), Vec3(0, 0, 30));
  return run_tracked(sim, static_cast<int>(0.12 / setup.dt));
}

// Step indices where the velocity along `axis` changes sign through a wall.
std::vector<std::size_t> reversals(const Track& t, int axis) {
  std::vector<std::size_t> out;
  for (std::size_t k = 1; k < t.velocity.size(); ++k) {
    const bool touching = t.force[k].norm() > 0 || t.force[k - 1].norm() > 0;
    if (touching && t.velocity[k - 1][axis] * t.velocity[k][axis] < 0) out.push_back(k);
  }
  return out;
}

}  // namespace

TEST(MeshWallBox, BouncesLikeTheAnalyticBox) {
  const double e = 0.6;
  const Track mesh = throw_pebble(add_mesh_box, e);
  const Track plane = throw_pebble(add_plane_box, e);
  ASSERT_EQ(mesh.position.size(), plane.position.size());
  EXPECT_LT(max_difference(mesh.position, plane.position), 1e-9);
  EXPECT_LT(max_difference(mesh.velocity, plane.velocity), 1e-7);
  EXPECT_LT(max_difference(mesh.omega, plane.omega), 1e-4);
  // It met the floor and the wall x = 0.1.
  EXPECT_FALSE(reversals(mesh, 2).empty());
  EXPECT_FALSE(reversals(mesh, 0).empty());
}

TEST(MeshWallBox, FloorRestitutionAndRebound) {
  // Frictionless: the floor reverses v_z by e and keeps the tangential velocity.
  for (double e : {0.3, 0.8}) {
    const double r = 0.006;
    SimSetup setup;
    setup.contact = Contact{e, 0.0};
    setup.gravity = Vec3::Zero();
    setup.dt = core::hertz_contact_time(sphere_mass(r, 2500.0), r, e_star(kSand, kSand), 1.0) / 500;
    auto sim = make_sim(setup);
    add_mesh_box(sim);
    const Vec3 v_in(0.3, -0.2, -1.0);
    sim.add_particle(Vec3(0.05, 0.05, r + 1e-4), r, 0, v_in);
    sim.run(static_cast<std::uint64_t>(2e-3 / setup.dt));  // contact lasts ~0.4 ms
    const Vec3 v_out = sim.particles().velocity[0];
    EXPECT_NEAR(v_out.z() / -v_in.z(), e, 0.01 * e);
    EXPECT_NEAR(v_out.x(), v_in.x(), 1e-12);
    EXPECT_NEAR(v_out.y(), v_in.y(), 1e-12);
  }
}

namespace {

// Frictionless grain settled into the corner at the origin under gravity g;
// returns the overlap on the walls x = 0, y = 0, z = 0.
Vec3 corner_overlaps(const Vec3& g, const Vec3& start) {
  SimSetup setup;
  setup.contact = Contact{0.3, 0.0};
  setup.gravity = g;
  auto sim = make_sim(setup);
  add_mesh_box(sim);
  sim.add_particle(start, kSandRadius, 0);
  sim.run(static_cast<std::uint64_t>(0.06 / sim.dt()));
  return Vec3::Constant(kSandRadius) - sim.particles().position[0];
}

}  // namespace

TEST(MeshWallBox, SettlesIntoAThreeWallCorner) {
  const Vec3 g = kGravity * Vec3(-1.0, -0.5, -2.0).normalized();
  const double m = sphere_mass(kSandRadius, 2500.0);
  const Vec3 overlap = corner_overlaps(g, Vec3::Constant(kSandRadius));
  for (int axis = 0; axis < 3; ++axis)
    EXPECT_NEAR(overlap[axis] / sand_wall_overlap(m * std::abs(g[axis])), 1.0, 1e-3)
        << "wall " << axis;
}

TEST(MeshWallBox, SettlesIntoATwoWallCorner) {
  const Vec3 g = kGravity * Vec3(-1.0, 0.0, -2.0).normalized();
  const double m = sphere_mass(kSandRadius, 2500.0);
  const Vec3 overlap = corner_overlaps(g, Vec3(kSandRadius, 0.05, kSandRadius));
  EXPECT_NEAR(overlap.x() / sand_wall_overlap(m * std::abs(g.x())), 1.0, 1e-3);
  EXPECT_NEAR(overlap.z() / sand_wall_overlap(m * std::abs(g.z())), 1.0, 1e-3);
  EXPECT_DOUBLE_EQ(overlap.y(), kSandRadius - 0.05);  // never pushed along y
}
