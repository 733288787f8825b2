#include "geometry/motion.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "geometry/errors.hpp"

namespace wetmix::geometry {
namespace {

// One motion at time t: its transform (x' = R x + d) and its twist.
struct Step {
  Pose pose;
  Twist twist;
};

void require(bool ok, const char* key, const char* what) {
  if (!ok) throw MotionError(key, what);
}

void check_axis(const Eigen::Vector3d& point, const Eigen::Vector3d& axis) {
  require(point.allFinite(), "axis_point", "must be finite");
  require(axis.allFinite() && axis.norm() > 0.0, "axis", "must be a finite non-zero vector");
}

void check_interval(double start, double stop) {
  require(std::isfinite(start), "start", "must be finite");
  require(stop >= start, "stop", "must not be before start");
}

// Rotation by angle about the axis through point at rate: x' = R (x - a) + a,
// velocity w x (x' - a), so v0 = -w x a.
Step rotation_step(const Eigen::Vector3d& point, const Eigen::Vector3d& axis, double angle,
                   double rate) {
  const Eigen::Vector3d k = axis.normalized();
  Step s;
  s.pose.rotation = Eigen::AngleAxisd(angle, k).toRotationMatrix();
  s.pose.translation = point - s.pose.rotation * point;
  s.twist.angular = rate * k;
  s.twist.linear_at_origin = -s.twist.angular.cross(point);
  return s;
}

Step step_at(const Translate& m, double t) {
  const double moving = std::clamp(t - m.start, 0.0, m.stop - m.start);
  Step s;
  s.pose.translation = m.velocity * moving;
  if (t > m.start && t < m.stop) s.twist.linear_at_origin = m.velocity;
  return s;
}

// Angle after u seconds of rotation: integral of w * min(1, u'/ramp) du'.
double ramped_angle(double w, double ramp, double u) {
  if (ramp <= 0.0) return w * u;
  if (u <= ramp) return 0.5 * w * u * u / ramp;
  return w * (u - 0.5 * ramp);
}

Step step_at(const Rotate& m, double t) {
  const double u = std::clamp(t - m.start, 0.0, m.stop - m.start);
  const double angle = ramped_angle(m.angular_speed, m.ramp_up, u);
  double rate = 0.0;
  if (t > m.start && t < m.stop) {
    rate = m.ramp_up > 0.0 ? m.angular_speed * std::min(1.0, u / m.ramp_up) : m.angular_speed;
  }
  return rotation_step(m.axis_point, m.axis, angle, rate);
}

Step step_at(const Hinge& m, double t) {
  const double u = std::clamp(t - m.start, 0.0, m.duration);
  const double rate = m.opening_angle / m.duration;
  const bool opening = t > m.start && t < m.start + m.duration;
  return rotation_step(m.axis_point, m.axis, rate * u, opening ? rate : 0.0);
}

Step evaluate(const std::variant<Translate, Rotate, Hinge>& motion, double t) {
  return std::visit([t](const auto& m) { return step_at(m, t); }, motion);
}

}  // namespace

void MotionTimeline::add(const Translate& m) {
  require(m.velocity.allFinite(), "velocity", "must be finite");
  check_interval(m.start, m.stop);
  motions_.emplace_back(m);
}

void MotionTimeline::add(const Rotate& m) {
  check_axis(m.axis_point, m.axis);
  check_interval(m.start, m.stop);
  require(std::isfinite(m.angular_speed), "angular_speed", "must be finite");
  require(std::isfinite(m.ramp_up) && m.ramp_up >= 0.0, "ramp_up", "must be finite and >= 0");
  motions_.emplace_back(m);
}

void MotionTimeline::add(const Hinge& m) {
  check_axis(m.axis_point, m.axis);
  require(std::isfinite(m.start), "start", "must be finite");
  require(std::isfinite(m.opening_angle), "angle", "must be finite");
  require(std::isfinite(m.duration) && m.duration > 0.0, "duration", "must be finite and > 0");
  motions_.emplace_back(m);
}

Pose MotionTimeline::pose(double t) const {
  Pose total;
  for (const auto& motion : motions_) {
    const Pose p = evaluate(motion, t).pose;
    total.rotation = p.rotation * total.rotation;
    total.translation = p.rotation * total.translation + p.translation;
  }
  return total;
}

// Composition of rigid velocity fields: with x = R_n y + d_n and the inner
// twist (w', v0') at y, dx/dt = v0_n + w_n x x + R_n (v0' + w' x y), giving
// w = w_n + R_n w' and v0 = v0_n + R_n v0' - (R_n w') x d_n
// (adjoint map of SE(3); Murray, Li & Sastry 1994, section 2.4).
Twist MotionTimeline::twist(double t) const {
  Twist total;
  for (const auto& motion : motions_) {
    const Step s = evaluate(motion, t);
    const Eigen::Vector3d w_inner = s.pose.rotation * total.angular;
    total.linear_at_origin = s.twist.linear_at_origin + s.pose.rotation * total.linear_at_origin -
                             w_inner.cross(s.pose.translation);
    total.angular = s.twist.angular + w_inner;
  }
  return total;
}

bool MotionTimeline::is_static() const {
  return std::all_of(motions_.begin(), motions_.end(), [](const auto& motion) {
    if (const auto* m = std::get_if<Translate>(&motion)) return m->velocity.isZero(0.0);
    if (const auto* m = std::get_if<Rotate>(&motion)) return m->angular_speed == 0.0;
    return std::get<Hinge>(motion).opening_angle == 0.0;
  });
}

}  // namespace wetmix::geometry
