// A sand grain at rest on tessellated planes settles to the static Hertz
// overlap δ = (m g / (4/3 E* sqrt(R)))^(2/3) (paper eq. 1 with R* = R), as on
// an analytic plane, wherever it sits on the triangulation.
#include <gtest/gtest.h>

#include <random>

#include "mesh_wall_fixture.hpp"

using namespace wetmix;
using namespace wetmix::testing;

namespace {

// Drops the grain from touching height at (x, y) and returns its overlap after
// 0.05 s (some 50 damped periods of the Hertz oscillation).
double settled_overlap(std::unique_ptr<core::Wall> floor, double x, double y) {
  auto sim = make_sim(SimSetup{});
  sim.add_wall(std::move(floor));
  sim.add_particle(Vec3(x, y, kSandRadius), kSandRadius, 0);
  sim.run(static_cast<std::uint64_t>(0.05 / sim.dt()));
  return kSandRadius - sim.particles().position[0].z();
}

double expected_overlap() {
  return sand_wall_overlap(sphere_mass(kSandRadius, 2500.0) * kGravity);
}

}  // namespace

TEST(MeshWallResting, PlaneSettlesToHertzOverlap) {
  const double plane = settled_overlap(plane_wall(Vec3::Zero(), Vec3::UnitZ()), 0, 0);
  EXPECT_NEAR(plane / expected_overlap(), 1.0, 1e-3);
}

TEST(MeshWallResting, TessellatedPlanesMatchTheAnalyticPlane) {
  const double plane = settled_overlap(plane_wall(Vec3::Zero(), Vec3::UnitZ()), 0, 0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> where(-0.1, 0.1);
  for (int cells : {1, 10, 100}) {  // 2, 200 and 20 000 triangles
    for (int trial = 0; trial < 3; ++trial) {
      const double x = where(rng), y = where(rng);
      const double mesh = settled_overlap(mesh_wall(square_plate(0.2, cells)), x, y);
      EXPECT_NEAR(mesh / plane, 1.0, 1e-3)
          << 2 * cells * cells << " triangles at " << x << ", " << y;
      EXPECT_NEAR(mesh / expected_overlap(), 1.0, 1e-3);
    }
  }
  // On a seam and on a vertex of the 20 000-triangle plate (cells of 4 mm).
  for (const Vec3& at : {Vec3(0.002, 0.0, 0), Vec3(0.004, 0.004, 0), Vec3(0.0, 0.0, 0)}) {
    const double mesh = settled_overlap(mesh_wall(square_plate(0.2, 100)), at.x(), at.y());
    EXPECT_NEAR(mesh / plane, 1.0, 1e-3) << "at " << at.transpose();
  }
}

TEST(MeshWallResting, VertexSharedByEightTriangles) {
  const double plane = settled_overlap(plane_wall(Vec3::Zero(), Vec3::UnitZ()), 0, 0);
  const double mesh = settled_overlap(mesh_wall(geometry::make_fan(Vec3::Zero(), 0.05, 8)), 0, 0);
  EXPECT_NEAR(mesh / plane, 1.0, 1e-3);
  EXPECT_NEAR(mesh / expected_overlap(), 1.0, 1e-3);
}
