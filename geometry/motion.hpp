// Prescribed rigid motions of a body on a timeline, evaluated analytically.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <variant>
#include <vector>

namespace wetmix::geometry {

inline constexpr double kForever = std::numeric_limits<double>::infinity();

// x_world = rotation * x_body + translation
struct Pose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Vector3d apply(const Eigen::Vector3d& x_body) const {
    return rotation * x_body + translation;
  }
  // x_body = R^T (x_world - t), for querying a body-frame MeshScene.
  Eigen::Vector3d to_body(const Eigen::Vector3d& x_world) const {
    return rotation.transpose() * (x_world - translation);
  }
};

// Rigid velocity field in the world frame: v(p) = linear_at_origin + angular x p.
struct Twist {
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();
  Eigen::Vector3d linear_at_origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_at(const Eigen::Vector3d& p) const {
    return linear_at_origin + angular.cross(p);
  }
};

// Constant velocity from start to stop; at rest before and after.
struct Translate {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  double start = 0.0;
  double stop = kForever;
};

// Rotation about the axis through axis_point along axis (right-hand rule).
// The rate rises linearly from 0 over ramp_up seconds, holds angular_speed,
// and drops to 0 at stop.
struct Rotate {
  Eigen::Vector3d axis_point = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double angular_speed = 0.0;  // rad/s; see rad_per_s_from_rpm
  double start = 0.0;
  double stop = kForever;
  double ramp_up = 0.0;
};

// A door: turns by opening_angle (rad, sign by the right-hand rule about axis)
// at a constant rate during [start, start + duration], then stays open.
struct Hinge {
  Eigen::Vector3d axis_point = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double opening_angle = 0.0;
  double duration = 0.0;
  double start = 0.0;
};

// 1 rpm = 2 pi rad per 60 s.
constexpr double rad_per_s_from_rpm(double rpm) {
  return rpm * 2.0 * 3.14159265358979323846 / 60.0;
}

// Motions compose in the world frame in the order added: a later motion moves
// the body already placed by the earlier ones, its axis fixed in the world.
// pose(t) = M_n(t) o ... o M_1(t). Parameters are checked in add() and throw
// MotionError naming the key.
class MotionTimeline {
 public:
  void add(const Translate& motion);
  void add(const Rotate& motion);
  void add(const Hinge& motion);

  Pose pose(double t) const;
  Twist twist(double t) const;
  // No motion can move the body (none added, or all with zero speed).
  bool is_static() const;
  std::size_t size() const { return motions_.size(); }

 private:
  std::vector<std::variant<Translate, Rotate, Hinge>> motions_;
};

}  // namespace wetmix::geometry
