// The tangential spring (Mindlin, paper eq. 2) and the EPSD2 rolling spring
// (Iwashita & Oda 1998) of a wall contact must survive the contact point moving
// from one triangle to its neighbour: the grain rolls across seams, a vertex
// and diagonals of a 4 mm grid while the EPSD2 torque brakes it, and both
// springs hold load all the way. The force and torque histories must equal
// those on an analytic plane; a spring lost at a seam would jump by its load.
#include <gtest/gtest.h>

#include <cmath>

#include "mesh_wall_fixture.hpp"

using namespace wetmix;
using namespace wetmix::testing;

namespace {

constexpr double kCell = 0.004;  // square_plate(0.2, 100)

Track braked_roll(std::unique_ptr<core::Wall> floor, const Vec3& start, const Vec3& v) {
  SimSetup setup;
  setup.contact = Contact{0.5, 0.5, 0.1};
  setup.effect_names = {"hertz_mindlin", "rolling_friction"};
  setup.options = {{"rolling_friction", {{"model", "epsd2"}}}};
  auto sim = make_sim(setup);
  sim.add_wall(std::move(floor));
  const double r = kSandRadius;
  const double load = sphere_mass(r, 2500.0) * kGravity;
  sim.add_particle(start + Vec3(0, 0, r - sand_wall_overlap(load)), r, 0, v,
                   Vec3::UnitZ().cross(v) / r);
  // Braked at 5/7 μr g = 0.7 m/s² it stops after some 0.07 s; then rests.
  return run_tracked(sim, static_cast<int>(0.1 / sim.dt()));
}

// How many grid lines x = k·cell, y = k·cell and diagonals x − y = k·cell the
// centre crossed (the contact point lies right under it).
int crossings(const Track& t) {
  int n = 0;
  auto cell = [](double c) { return std::floor(c / kCell); };
  for (std::size_t k = 1; k < t.position.size(); ++k) {
    const Vec3 &a = t.position[k - 1], &b = t.position[k];
    n += cell(a.x()) != cell(b.x());
    n += cell(a.y()) != cell(b.y());
    n += cell(a.x() - a.y()) != cell(b.x() - b.y());
  }
  return n;
}

}  // namespace

TEST(MeshWallHistory, SpringsSurviveSeamsAndVertices) {
  // Rolling at 0.1 m/s from just before the vertex (0, 0), 25° to the grid.
  const Vec3 start(-0.0003, -0.0001, 0);
  const Vec3 v = 0.1 * Vec3(std::cos(0.44), std::sin(0.44), 0);
  const Track mesh = braked_roll(mesh_wall(square_plate(0.2, 100)), start, v);
  const Track plane = braked_roll(plane_wall(Vec3::Zero(), Vec3::UnitZ()), start, v);
  EXPECT_GE(crossings(mesh), 4);
  // Both springs hold load: a tangential force and a torque well above round-off.
  std::vector<Vec3> tangential, plane_tangential;
  for (const Vec3& f : mesh.force) tangential.push_back(Vec3(f.x(), f.y(), 0));
  for (const Vec3& f : plane.force) plane_tangential.push_back(Vec3(f.x(), f.y(), 0));
  const double ft_scale = max_norm(plane_tangential);
  const double torque_scale = max_norm(plane.torque);
  const double mg = sphere_mass(kSandRadius, 2500.0) * kGravity;
  EXPECT_GT(ft_scale, 0.03 * mg);  // braking alone needs 5/7 μr m g
  EXPECT_GT(torque_scale, 0.05 * mg * kSandRadius);
  EXPECT_LT(max_difference(tangential, plane_tangential), 1e-6 * ft_scale);
  EXPECT_LT(max_difference(mesh.torque, plane.torque), 1e-6 * torque_scale);
  EXPECT_LT(max_difference(mesh.position, plane.position), 1e-10);
}
