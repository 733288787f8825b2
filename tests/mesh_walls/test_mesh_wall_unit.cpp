// MeshWall on its own: contacts of a moved body in world coordinates, the
// broad phase, the deepest-first cut, and the wall velocity from the twist.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "mesh_wall_fixture.hpp"

using namespace wetmix;
using namespace wetmix::testing;

namespace {

// A unit plate z = 0 over [-0.5, 0.5]², lifted by 1 m and turned 90° about x
// at t = 1 s: then the plate lies in the plane y = 0 through (0, 0, 1).
core::MeshWall turned_plate() {
  geometry::MotionTimeline m;
  m.add(geometry::Translate{.velocity = Vec3(0, 0, 1), .start = 0, .stop = 1});
  m.add(geometry::Rotate{.axis_point = Vec3(0, 0, 1),
                         .axis = Vec3::UnitX(),
                         .angular_speed = std::numbers::pi / 2,
                         .start = 0,
                         .stop = 2});
  return core::MeshWall("plate", 0, geometry::MeshScene(square_plate(0.5, 4)), m);
}

}  // namespace

TEST(MeshWallUnit, ContactsComeBackInTheWorldFrame) {
  auto wall = turned_plate();
  wall.update(1.0);
  core::WallHit hit[4];
  const Vec3 centre(0.1, -0.004, 1.2);
  ASSERT_EQ(wall.find(centre, 0.005, 0.0, hit, 4), 1);
  EXPECT_NEAR(hit[0].distance, 0.004, 1e-12);
  EXPECT_LT((hit[0].normal - Vec3(0, -1, 0)).norm(), 1e-12);
  EXPECT_LT((hit[0].point - Vec3(0.1, 0, 1.2)).norm(), 1e-12);
  // Out of reach, and within reach only through the margin.
  EXPECT_EQ(wall.find(centre, 0.003, 0.0, hit, 4), 0);
  EXPECT_EQ(wall.find(centre, 0.003, 0.0015, hit, 4), 1);
}

TEST(MeshWallUnit, VelocityAndPoseFollowTheTimeline) {
  auto wall = turned_plate();
  wall.update(1.5);  // translation done, rotating at π/2 rad/s about the x axis through (0,0,1)
  const Vec3 p(0.2, 0.3, 1.4);
  const Vec3 w(std::numbers::pi / 2, 0, 0);
  EXPECT_LT((wall.angular_velocity() - w).norm(), 1e-12);
  EXPECT_LT((wall.velocity_at(p) - w.cross(p - Vec3(0, 0, 1))).norm(), 1e-12);
  const double angle = std::numbers::pi / 2 * 1.5;  // (π/2 rad/s) · 1.5 s
  const Eigen::Matrix3d expected = Eigen::AngleAxisd(angle, Vec3::UnitX()).toRotationMatrix();
  EXPECT_LT((wall.pose().rotation - expected).norm(), 1e-12);
}

TEST(MeshWallUnit, BroadPhaseUsesTheWorldBounds) {
  auto wall = turned_plate();
  wall.update(1.0);  // the plate spans x, z in [-0.5, 0.5] + (0, 0, 1) at y = 0
  const Eigen::AlignedBox3d box = wall.world_bounds();
  EXPECT_NEAR(box.min().z(), 0.5, 1e-12);
  EXPECT_NEAR(box.max().z(), 1.5, 1e-12);
  EXPECT_NEAR(box.sizes().y(), 0.0, 1e-12);
  EXPECT_TRUE(wall.may_touch(Vec3(0, 0.009, 1), 0.01));
  EXPECT_FALSE(wall.may_touch(Vec3(0, 0.011, 1), 0.01));
  EXPECT_FALSE(wall.may_touch(Vec3(0, 0, 0.3), 0.01));           // where the plate was at t = 0
  EXPECT_TRUE(wall.may_touch(Vec3(0.505, 0.005, 1.505), 0.01));  // near the box corner
  EXPECT_FALSE(wall.may_touch(Vec3(0.508, 0.005, 1.508), 0.01));
}

TEST(MeshWallUnit, KeepsTheDeepestWhenSlotsRunOut) {
  // Inside a box corner three walls touch; with room for two, the two nearest stay.
  core::MeshWall box("box", 0,
                     geometry::MeshScene(geometry::make_box(Vec3::Zero(), Vec3::Constant(1.0))));
  core::WallHit hit[3];
  const Vec3 centre(0.003, 0.001, 0.002);
  ASSERT_EQ(box.find(centre, 0.005, 0.0, hit, 3), 3);
  ASSERT_EQ(box.find(centre, 0.005, 0.0, hit, 2), 2);
  EXPECT_NEAR(std::min(hit[0].distance, hit[1].distance), 0.001, 1e-12);
  EXPECT_NEAR(std::max(hit[0].distance, hit[1].distance), 0.002, 1e-12);
}

// find_for (the per-particle triangle cache and its distance bound) answers as
// find() does at every position of a grain walking beside a wall, in and out of
// contact: a bound kept from one place and applied at another would skip a contact.
TEST(MeshWallUnit, CachedAnswersEqualFreshOnesAlongAWalk) {
  core::MeshWall wall("plate", 0, geometry::MeshScene(square_plate(0.5, 4)));
  wall.reset_particles(1, 0.0015);  // skin 1.5 mm: the cache is used
  const double radius = 0.005;
  core::WallHit cached[4], fresh[4];
  auto same_at = [&](const Vec3& c) {
    const int n = wall.find_for(0, c, radius, 0.0, cached, 4);
    ASSERT_EQ(n, wall.find(c, radius, 0.0, fresh, 4)) << "at z = " << c.z();
    for (int h = 0; h < n; ++h) EXPECT_EQ(cached[h].distance, fresh[h].distance);
  };
  // Gathered 0.1 mm out of contact, an exact query 0.6 mm out (the bound moves
  // there), then 0.2 mm into contact, 0.3 mm from where the cache was gathered.
  for (double z : {0.0051, 0.0056, 0.0048}) same_at(Vec3(0.1, 0.05, z));
  // And a random walk across the contact distance, regathering as it goes.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> step(-0.0003, 0.0003);
  Vec3 c(0.1, 0.05, 0.0052);
  int touching = 0;
  for (int i = 0; i < 4000; ++i) {
    c += Vec3(step(rng), step(rng), step(rng));
    c.z() = std::clamp(c.z(), 0.0042, 0.0062);
    same_at(c);
    touching += wall.find(c, radius, 0.0, fresh, 4) > 0;
  }
  EXPECT_GT(touching, 400);  // the walk does cross the contact distance
  EXPECT_LT(touching, 3600);
}
