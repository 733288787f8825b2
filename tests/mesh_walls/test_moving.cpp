// Moving mesh walls carry particles: a grain pushed by a rotating blade follows
// the bead-on-a-rotating-rod solution, and a grain on a translating floor is
// dragged by friction as rigid-body theory says.
#include <gtest/gtest.h>

#include <cmath>

#include "mesh_wall_fixture.hpp"

using namespace wetmix;
using namespace wetmix::testing;

// A zero-thickness vertical blade along x (s in [0.02, 0.22] m) turning about z
// at ω. Without friction or gravity the blade can push only along its normal,
// so along the blade the rotating frame gives s'' = ω² s (centrifugal; the
// Coriolis term 2 ω ḋ vanishes while the grain stays on the blade):
// s(t) = s0 cosh ωt + (ṡ0/ω) sinh ωt, and the blade's push is
// N = m (2 ω ṡ − ω² d) at the centre's distance d from the blade plane.
TEST(MeshWallMoving, RotatingBladeCarriesTheGrain) {
  const double w = 5.0, s0 = 0.05, sdot0 = 0.1, r = kSandRadius;
  geometry::MotionTimeline spin;
  spin.add(geometry::Rotate{.axis = Vec3::UnitZ(), .angular_speed = w});
  SimSetup setup;
  setup.contact = Contact{0.5, 0.0};
  setup.gravity = Vec3::Zero();
  auto sim = make_sim(setup);
  auto blade_mesh =
      geometry::make_rectangle(Vec3(0.02, 0, -0.02), Vec3(0.2, 0, 0), Vec3(0, 0, 0.04), 20, 4);
  const int blade = sim.add_wall(mesh_wall(std::move(blade_mesh), spin));
  // On the leading side (+y), moving with the blade plus ṡ0 along it.
  const Vec3 x0(s0, r, 0);
  sim.add_particle(x0, r, 0, Vec3(sdot0, 0, 0) + w * Vec3::UnitZ().cross(x0));
  const auto& wall = dynamic_cast<const core::MeshWall&>(*sim.walls()[blade]);
  const auto& p = sim.particles();
  const double m = p.mass[0];
  const double t_end = 0.3;
  double worst_s = 0.0, worst_normal_speed = 0.0;
  while (sim.time() < t_end) {
    sim.step();
    const double t = sim.time();
    const Vec3 body = wall.pose().to_body(p.position[0]);
    const double s = s0 * std::cosh(w * t) + sdot0 / w * std::sinh(w * t);
    worst_s = std::max(worst_s, std::abs(body.x() / s - 1));
    // The grain's speed along the blade normal equals the blade's there.
    const Vec3 n = wall.pose().rotation * Vec3::UnitY();
    const Vec3 contact = p.position[0] - r * n;
    const double relative = (p.velocity[0] - wall.velocity_at(contact)).dot(n);
    worst_normal_speed = std::max(worst_normal_speed, std::abs(relative) / (w * s));
  }
  EXPECT_LT(worst_s, 2e-3);
  EXPECT_LT(worst_normal_speed, 2e-3);
  const double t = sim.time();
  const double sdot = s0 * w * std::sinh(w * t) + sdot0 * std::cosh(w * t);
  const double d = wall.pose().to_body(p.position[0]).y();
  const double push = m * (2 * w * sdot - w * w * d);
  EXPECT_NEAR(sim.wall_loads()[blade].force.norm() / push, 1.0, 0.01);
  EXPECT_GT(d, r - 1e-5);  // still on the blade, barely pressed in
}

namespace {

// A grain at rest on a floor moving at V along x from t = 0 on.
Track drag(std::unique_ptr<core::Wall> floor, const SimSetup& setup, double seconds) {
  auto sim = make_sim(setup);
  sim.add_wall(std::move(floor));
  const double load = sphere_mass(kSandRadius, 2500.0) * kGravity;
  sim.add_particle(Vec3(0, 0, kSandRadius - sand_wall_overlap(load)), kSandRadius, 0);
  return run_tracked(sim, static_cast<int>(seconds / sim.dt()));
}

std::unique_ptr<core::MeshWall> moving_floor(double speed) {
  geometry::MotionTimeline slide;
  // Already moving at t = 0, like the analytic plane (at the instant of a
  // start the timeline's rate is the one before it, 0).
  slide.add(geometry::Translate{.velocity = Vec3(speed, 0, 0), .start = -1.0});
  return mesh_wall(square_plate(0.2, 40), slide);
}

}  // namespace

// Kinetic friction μ m g drives the grain, v = μ g t and R ω = −5/2 μ g t, until
// the contact point moves with the floor at t* = 2V/(7 μ g); then it rolls at
// 2V/7 (Newton–Euler with I = 2/5 m R²).
TEST(MeshWallMoving, TranslatingFloorDragsTheGrain) {
  const double speed = 0.1, mu = 0.3;
  SimSetup setup;
  setup.contact = Contact{0.5, mu};
  const double seconds = 0.03, t_roll = 2 * speed / (7 * mu * kGravity);
  const Track mesh = drag(moving_floor(speed), setup, seconds);
  const double dt = 0.2 * core::rayleigh_time(kSandRadius, 2500.0, 1e8, 0.25);
  const auto half = static_cast<std::size_t>(0.5 * t_roll / dt);
  EXPECT_NEAR(mesh.velocity[half].x() / (mu * kGravity * (half + 1) * dt), 1.0, 0.01);
  EXPECT_NEAR(mesh.velocity.back().x() / (2 * speed / 7), 1.0, 5e-3);
  // The analytic plane moving at V gives the same history.
  const Track plane =
      drag(plane_wall(Vec3::Zero(), Vec3::UnitZ(), Vec3(speed, 0, 0)), setup, seconds);
  EXPECT_LT(max_difference(mesh.velocity, plane.velocity), 1e-9);
}

// With type-A rolling friction μr the spin is braked after t*: rolling without
// slip, (7/5) m dv/dt = μr m g, so v = 2V/7 + 5/7 μr g (t − t*) until v = V and
// ω = 0 at t* + V/(μr g); from then on the grain moves with the floor.
TEST(MeshWallMoving, RollingFrictionMakesTheGrainMoveWithTheFloor) {
  const double speed = 0.1, mu = 0.3, mu_r = 0.2;
  SimSetup setup;
  setup.contact = Contact{0.5, mu, mu_r};
  setup.effect_names = {"hertz_mindlin", "rolling_friction"};
  const double t_roll = 2 * speed / (7 * mu * kGravity);
  const double t_carried = t_roll + speed / (mu_r * kGravity);
  const Track t = drag(moving_floor(speed), setup, 1.3 * t_carried);
  const double dt = 0.2 * core::rayleigh_time(kSandRadius, 2500.0, 1e8, 0.25);
  const double t_mid = 0.5 * (t_roll + t_carried);
  const auto mid = static_cast<std::size_t>(t_mid / dt);
  // During the braked rolling the sliding phase is slowed by the same torque,
  // so compare the slope, which does not depend on where it started.
  const auto later = mid + static_cast<std::size_t>(0.1 * (t_carried - t_roll) / dt);
  const double slope = (t.velocity[later].x() - t.velocity[mid].x()) / ((later - mid) * dt);
  EXPECT_NEAR(slope / (5.0 / 7.0 * mu_r * kGravity), 1.0, 0.01);
  EXPECT_NEAR(t.velocity.back().x() / speed, 1.0, 5e-3);
  EXPECT_LT(t.omega.back().norm() * kSandRadius, 5e-3 * speed);
}
