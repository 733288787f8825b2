// Rigid motions against closed-form poses and twists, and twist against a
// central difference of the pose.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "geometry/errors.hpp"
#include "geometry/mesh_generators.hpp"
#include "geometry/mesh_scene.hpp"
#include "geometry/motion.hpp"
#include "geometry/world_query.hpp"

namespace wg = wetmix::geometry;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

constexpr double kExact = 1e-12;

Vector3d rotate_about(const Vector3d& x, const Vector3d& point, const Vector3d& axis,
                      double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()) * (x - point) + point;
}

// Checks twist(t) against (pose(t+h) - pose(t-h)) / 2h for body points and R.
void expect_twist_matches_pose(const wg::MotionTimeline& m, double t) {
  const double h = 1e-6;
  const wg::Pose before = m.pose(t - h), now = m.pose(t), after = m.pose(t + h);
  const wg::Twist tw = m.twist(t);
  for (const Vector3d& x : {Vector3d(0, 0, 0), Vector3d(0.3, -0.2, 0.5), Vector3d(-1, 2, 0.1)}) {
    const Vector3d fd = (after.apply(x) - before.apply(x)) / (2 * h);
    EXPECT_NEAR((tw.velocity_at(now.apply(x)) - fd).norm(), 0.0, 1e-7) << "t " << t;
  }
  // dR/dt R^T = [w]x
  const Matrix3d spin = (after.rotation - before.rotation) / (2 * h) * now.rotation.transpose();
  const Vector3d w_fd(spin(2, 1), spin(0, 2), spin(1, 0));
  EXPECT_NEAR((tw.angular - w_fd).norm(), 0.0, 1e-7) << "t " << t;
}

}  // namespace

TEST(Motion, TranslateMovesBetweenStartAndStop) {
  wg::MotionTimeline m;
  m.add(wg::Translate{.velocity = {1, 2, 3}, .start = 1.0, .stop = 3.0});
  EXPECT_EQ(m.pose(0.5).translation, Vector3d::Zero());
  EXPECT_NEAR((m.pose(2.0).translation - Vector3d(1, 2, 3)).norm(), 0, kExact);
  EXPECT_NEAR((m.pose(9.0).translation - Vector3d(2, 4, 6)).norm(), 0, kExact);
  EXPECT_EQ(m.twist(2.0).linear_at_origin, Vector3d(1, 2, 3));
  EXPECT_EQ(m.twist(4.0).linear_at_origin, Vector3d::Zero());
  EXPECT_TRUE(m.pose(2.0).rotation.isIdentity(0.0));
}

TEST(Motion, RotateWithRampUp) {
  const Vector3d a(1, 0, 0), k = Vector3d::UnitZ();
  wg::MotionTimeline m;
  m.add(wg::Rotate{
      .axis_point = a, .axis = 2 * k, .angular_speed = 2.0, .start = 0.5, .ramp_up = 0.5});
  const Vector3d x(2, 0, 0);
  // During the ramp (u = 0.25 s): angle = w u^2 / (2 ramp) = 0.125 rad, rate = w u / ramp = 1.
  EXPECT_NEAR((m.pose(0.75).apply(x) - rotate_about(x, a, k, 0.125)).norm(), 0, kExact);
  EXPECT_NEAR((m.twist(0.75).angular - k).norm(), 0, kExact);
  // After it (u = 1.5 s): angle = w (u - ramp / 2) = 2.5 rad.
  const Vector3d p = m.pose(2.0).apply(x);
  EXPECT_NEAR((p - rotate_about(x, a, k, 2.5)).norm(), 0, kExact);
  const Vector3d v_expected = 2.0 * k.cross(p - a);
  EXPECT_NEAR((m.twist(2.0).velocity_at(p) - v_expected).norm(), 0, kExact);
  EXPECT_EQ(m.pose(0.2).apply(x), x);
  expect_twist_matches_pose(m, 0.7);
  expect_twist_matches_pose(m, 3.3);
}

TEST(Motion, RpmConversion) {
  EXPECT_NEAR(wg::rad_per_s_from_rpm(60.0), 2 * M_PI, kExact);
  EXPECT_NEAR(wg::rad_per_s_from_rpm(30.0), M_PI, kExact);
}

TEST(Motion, HingeOpensAndStaysOpen) {
  const Vector3d a(0, 0, 1), k = Vector3d::UnitX();
  wg::MotionTimeline m;
  m.add(wg::Hinge{
      .axis_point = a, .axis = k, .opening_angle = M_PI / 2, .duration = 2.0, .start = 1.0});
  const Vector3d x(0, 1, 1);
  EXPECT_NEAR((m.pose(2.0).apply(x) - rotate_about(x, a, k, M_PI / 4)).norm(), 0, kExact);
  EXPECT_NEAR((m.pose(5.0).apply(x) - Vector3d(0, 0, 2)).norm(), 0, kExact);  // 90 deg about x
  EXPECT_NEAR((m.twist(2.0).angular - (M_PI / 4) * k).norm(), 0, kExact);
  EXPECT_EQ(m.twist(5.0).angular, Vector3d::Zero());
  expect_twist_matches_pose(m, 1.5);
}

TEST(Motion, LaterMotionsApplyOnTopInTheWorldFrame) {
  const double w = 1.5;
  const Vector3d v(0.1, 0, 0.2), k = Vector3d::UnitZ(), x(0.4, 0.1, 0.3);
  wg::MotionTimeline spin_then_move;
  spin_then_move.add(wg::Rotate{.axis = k, .angular_speed = w});
  spin_then_move.add(wg::Translate{.velocity = v});
  const double t = 1.7;
  // x_world = R_z(w t) x + v t; v(p) = v + w k x (p - v t)
  const Vector3d p = Eigen::AngleAxisd(w * t, k) * x + v * t;
  EXPECT_NEAR((spin_then_move.pose(t).apply(x) - p).norm(), 0, kExact);
  const Vector3d q(0.3, -0.5, 0.2);
  EXPECT_NEAR((spin_then_move.twist(t).velocity_at(q) - (v + w * k.cross(q - v * t))).norm(), 0,
              kExact);

  wg::MotionTimeline move_then_spin;
  move_then_spin.add(wg::Translate{.velocity = v});
  move_then_spin.add(wg::Rotate{.axis = k, .angular_speed = w});
  // x_world = R_z(w t) (x + v t); v(p) = w k x p + R v
  const Eigen::AngleAxisd r(w * t, k);
  EXPECT_NEAR((move_then_spin.pose(t).apply(x) - r * (x + v * t)).norm(), 0, kExact);
  EXPECT_NEAR((move_then_spin.twist(t).velocity_at(q) - (w * k.cross(q) + r * v)).norm(), 0,
              kExact);
}

TEST(Motion, TwistOfACompositionMatchesFiniteDifferences) {
  wg::MotionTimeline m;
  m.add(wg::Rotate{.axis_point = {0.1, 0.2, 0},
                   .axis = {0, 1, 1},
                   .angular_speed = 3.0,
                   .start = 0.1,
                   .stop = 5.0,
                   .ramp_up = 1.0});
  m.add(wg::Hinge{.axis_point = {0, 0, 1},
                  .axis = {1, 0, 0},
                  .opening_angle = 1.2,
                  .duration = 2.0,
                  .start = 0.5});
  m.add(wg::Translate{.velocity = {0.3, -0.1, 0.05}, .start = 0.0, .stop = 4.0});
  m.add(wg::Rotate{.axis_point = {1, 1, 1}, .axis = {1, 0, 0}, .angular_speed = -0.7});
  for (double t : {0.3, 0.8, 1.4, 2.2, 3.1, 4.5, 6.0}) expect_twist_matches_pose(m, t);
  const wg::Pose p = m.pose(2.2);
  EXPECT_NEAR((p.rotation.transpose() * p.rotation - Matrix3d::Identity()).norm(), 0, kExact);
  EXPECT_NEAR(p.rotation.determinant(), 1.0, kExact);
  const Vector3d x(0.7, -0.3, 0.2);
  EXPECT_NEAR((p.to_body(p.apply(x)) - x).norm(), 0, kExact);
}

TEST(Motion, StaticAndBadParameters) {
  wg::MotionTimeline m;
  EXPECT_TRUE(m.is_static());
  m.add(wg::Rotate{.angular_speed = 0.0});
  EXPECT_TRUE(m.is_static());
  m.add(wg::Translate{.velocity = {0, 0, 1}});
  EXPECT_FALSE(m.is_static());
  try {
    m.add(wg::Rotate{.axis = Vector3d::Zero(), .angular_speed = 1.0});
    FAIL() << "no throw";
  } catch (const wg::MotionError& e) {
    EXPECT_EQ(e.key, "axis");
  }
  try {
    m.add(wg::Hinge{.opening_angle = 1.0, .duration = 0.0});
    FAIL() << "no throw";
  } catch (const wg::MotionError& e) {
    EXPECT_EQ(e.key, "duration");
  }
  EXPECT_THROW(m.add(wg::Translate{.start = 2.0, .stop = 1.0}), wg::MotionError);
  EXPECT_THROW(m.add(wg::Rotate{.angular_speed = 1.0, .ramp_up = -1.0}), wg::MotionError);
}

TEST(Motion, WorldQueryOfARotatedBox) {
  // Unit cube turned 90 degrees about z around its centre and lifted by 2:
  // the body face y = 0 (normal -y) faces +x in the world.
  wg::MotionTimeline m;
  m.add(wg::Rotate{.axis_point = {0.5, 0.5, 0}, .axis = {0, 0, 1}, .angular_speed = M_PI / 2});
  m.add(wg::Translate{.velocity = {0, 0, 2}, .stop = 1.0});
  const wg::MeshScene box(wg::make_box({0, 0, 0}, {1, 1, 1}));
  const wg::Pose pose = m.pose(1.0);
  std::vector<wg::SurfaceContact> cs;
  wg::query_world(box, pose, {1.04, 0.3, 2.5}, 0.1, cs);
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_NEAR(cs[0].distance, 0.04, kExact);
  EXPECT_NEAR((cs[0].normal - Vector3d::UnitX()).norm(), 0, kExact);
  EXPECT_NEAR((cs[0].point - Vector3d(1.0, 0.3, 2.5)).norm(), 0, kExact);
}
