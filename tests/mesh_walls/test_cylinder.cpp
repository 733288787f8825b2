// A grain sliding along the bottom facet inside a horizontal 64-facet drum
// with Coulomb friction μ: it slides, spins up and rolls. Rigid-body theory
// (sphere, I = 2/5 m R²): v = v0 − μ g t and R ω_y = 5/2 μ g t until rolling at
// t* = 2 v0 / (7 μ g), then v = 5/7 v0 (Newton–Euler with the kinetic friction
// μ m g at the contact point: m dv/dt = −μ m g, I dω/dt = μ m g R).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "mesh_wall_fixture.hpp"

using namespace wetmix;
using namespace wetmix::testing;

namespace {

constexpr double kDrumRadius = 0.1;
constexpr int kFacets = 64;

// make_cylinder's drum (axis z, facet 0 spanning angles [0, 2π/64]) turned so
// its axis is x and the middle of facet 0 points down (−z).
geometry::TriangleMesh horizontal_drum() {
  const geometry::TriangleMesh drum = geometry::make_cylinder(kDrumRadius, -0.3, 0.3, kFacets, true,
                                                              geometry::NormalDirection::Inward);
  const double a = std::numbers::pi / kFacets;
  Eigen::Matrix3d body, world;
  body << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;  // columns u, w, z
  world << 0, 0, 1, 0, 1, 0, -1, 0, 0;  // u → −z, w → y, z → x
  const Eigen::Matrix3d turn = world * body.transpose();
  std::vector<Vec3> vertices;
  for (const Vec3& v : drum.vertices) vertices.push_back(turn * v);
  return geometry::make_mesh(std::move(vertices), drum.triangles);
}

// The floor height of the bottom facet: the polygon's inner radius.
double floor_height() {
  return -kDrumRadius * std::cos(std::numbers::pi / kFacets);
}

Track slide(std::unique_ptr<core::Wall> wall, double mu, double v0, double seconds) {
  SimSetup setup;
  setup.contact = Contact{0.5, mu};
  auto sim = make_sim(setup);
  sim.add_wall(std::move(wall));
  const double r = kSandRadius;
  const double overlap = sand_wall_overlap(sphere_mass(r, 2500.0) * kGravity);
  sim.add_particle(Vec3(-0.1, 0, floor_height() + r - overlap), r, 0, Vec3(v0, 0, 0));
  return run_tracked(sim, static_cast<int>(seconds / sim.dt()));
}

}  // namespace

TEST(MeshWallCylinder, SlidesThenRollsAtFiveSevenths) {
  const double mu = 0.3, v0 = 1.0;
  const double t_roll = 2 * v0 / (7 * mu * kGravity);
  const Track t = slide(mesh_wall(horizontal_drum()), mu, v0, 1.5 * t_roll);
  const double dt = 0.2 * core::rayleigh_time(kSandRadius, 2500.0, 1e8, 0.25);
  const auto half = static_cast<std::size_t>(0.5 * t_roll / dt);
  EXPECT_NEAR(t.velocity[half].x() / (v0 - mu * kGravity * 0.5 * t_roll), 1.0, 5e-3);
  EXPECT_NEAR(t.omega[half].y() * kSandRadius / (2.5 * mu * kGravity * 0.5 * t_roll), 1.0, 5e-3);
  EXPECT_NEAR(t.velocity.back().x() / (5.0 / 7.0 * v0), 1.0, 5e-3);
  double sideways = 0.0, height_error = 0.0;
  const double r = kSandRadius;
  const double overlap = sand_wall_overlap(sphere_mass(r, 2500.0) * kGravity);
  for (std::size_t k = 0; k < t.position.size(); ++k) {
    sideways = std::max(sideways, std::abs(t.position[k].y()));
    height_error =
        std::max(height_error, std::abs(t.position[k].z() - (floor_height() + r - overlap)));
  }
  EXPECT_LT(sideways, 1e-12);
  EXPECT_LT(height_error, 0.01 * overlap);  // normal load stays m g
}

TEST(MeshWallCylinder, SameAsAnAnalyticPlaneAtTheFacet) {
  const double mu = 0.3, v0 = 1.0, seconds = 0.12;
  const Track mesh = slide(mesh_wall(horizontal_drum()), mu, v0, seconds);
  const Track plane = slide(plane_wall(Vec3(0, 0, floor_height()), Vec3::UnitZ()), mu, v0, seconds);
  EXPECT_LT(max_difference(mesh.position, plane.position), 1e-9);
  EXPECT_LT(max_difference(mesh.force, plane.force), 1e-6 * max_norm(plane.force));
}
