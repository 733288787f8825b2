// A grain rolling without slip across a tessellated plane: with the load m g
// at the static Hertz overlap (paper eq. 1) and no rolling friction, |F_n| stays
// m g, the speed stays v0 and the path stays straight; a kick at a seam or a
// vertex would show in all three.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mesh_wall_fixture.hpp"

using namespace wetmix;
using namespace wetmix::testing;

namespace {

struct RollResult {
  double worst_force_error;  // max |F_n − m g| / (m g)
  double worst_offset;       // max distance of the centre from the straight line
  double worst_speed_error;  // max |v − v0| / v0
  double travel;
};

// Rolls at 0.5 m/s for 0.2 s from `start` along `heading` (unit, in the plane).
RollResult roll(std::unique_ptr<core::Wall> floor, const Vec3& start, const Vec3& heading) {
  auto sim = make_sim(SimSetup{});
  sim.add_wall(std::move(floor));
  const double r = kSandRadius, v0 = 0.5;
  const double load = sphere_mass(r, 2500.0) * kGravity;
  const Vec3 v = v0 * heading;
  // Rolling: the contact point at −R z is at rest, v + ω × (−R z) = 0.
  sim.add_particle(start + Vec3(0, 0, r - sand_wall_overlap(load)), r, 0, v,
                   Vec3::UnitZ().cross(v) / r);
  RollResult out{0, 0, 0, 0};
  const auto& p = sim.particles();
  const int steps = static_cast<int>(0.2 / sim.dt());
  for (int s = 0; s < steps; ++s) {
    sim.step();
    const Vec3 d = p.position[0] - start;
    const Vec3 across = d - d.dot(heading) * heading - d.dot(Vec3::UnitZ()) * Vec3::UnitZ();
    out.worst_force_error = std::max(out.worst_force_error, std::abs(p.force[0].z() / load - 1));
    out.worst_offset = std::max(out.worst_offset, across.norm());
    out.worst_speed_error =
        std::max(out.worst_speed_error, std::abs(p.velocity[0].norm() / v0 - 1));
    out.travel = d.dot(heading);
  }
  return out;
}

// Against theory, with the integrator's own start-up error in v (a few 1e-5,
// the same on the analytic plane), and against the analytic plane on the same
// path, which the mesh must reproduce to round-off.
void expect_smooth(const Vec3& start, const Vec3& heading, const char* what) {
  const RollResult plane = roll(plane_wall(Vec3::Zero(), Vec3::UnitZ()), start, heading);
  const RollResult mesh = roll(mesh_wall(square_plate(0.2, 100)), start, heading);
  for (const RollResult& r : {plane, mesh}) {
    EXPECT_LT(r.worst_force_error, 5e-3) << what;
    EXPECT_LT(r.worst_offset, 1e-9) << what;
    EXPECT_LT(r.worst_speed_error, 1e-4) << what;
    EXPECT_GT(r.travel, 0.09) << what;  // crossed some 20 cells of 4 mm
  }
  EXPECT_NEAR(mesh.worst_force_error, plane.worst_force_error, 1e-9) << what;
  EXPECT_NEAR(mesh.worst_speed_error, plane.worst_speed_error, 1e-9) << what;
  EXPECT_NEAR(mesh.travel, plane.travel, 1e-9) << what;
}

}  // namespace

// 20° to the grid: seams, diagonals and cells at every phase.
TEST(MeshWallRolling, ObliqueAcrossSeams) {
  expect_smooth(Vec3(-0.05, 0.0013, 0), Vec3(std::cos(0.35), std::sin(0.35), 0), "oblique");
}

// Exactly along a row of edges (y = 0), through a vertex every 4 mm.
TEST(MeshWallRolling, AlongAnEdgeRowThroughVertices) {
  expect_smooth(Vec3(-0.05, 0, 0), Vec3::UnitX(), "edge row");
}

// Along the cell diagonals (x = y), which are triangle edges joining vertices.
TEST(MeshWallRolling, AlongTheDiagonals) {
  const double s = std::numbers::sqrt2 / 2;
  expect_smooth(Vec3(-0.04, -0.04, 0), Vec3(s, s, 0), "diagonal");
}
