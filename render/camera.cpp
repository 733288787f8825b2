#include "render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "render/error.hpp"

namespace wetmix::render {
namespace {
constexpr double kFrameMargin = 1.08;  // leaves a thin border around the bounds

double degrees_to_radians(double degrees) {
  return degrees * std::numbers::pi / 180.0;
}
}  // namespace

Camera camera_preset(std::string_view name, const Eigen::AlignedBox3d& bounds) {
  if (bounds.isEmpty()) throw RenderError("camera.preset", "empty scene bounds");
  Camera camera;
  const Eigen::Vector3d centre = bounds.center();
  const double radius = std::max(0.5 * bounds.diagonal().norm(), 1e-6);
  // The bounding sphere subtends the vertical field of view: sin(fov/2) = R / distance.
  const double distance =
      kFrameMargin * radius / std::sin(0.5 * degrees_to_radians(camera.fov_y_deg));
  Eigen::Vector3d direction;  // from target to eye
  if (name == "front") {
    direction = {0, -1, 0};
  } else if (name == "side") {
    direction = {1, 0, 0};
  } else if (name == "top") {
    direction = {0, 0, 1};
    camera.up = {0, 1, 0};
  } else if (name == "iso") {
    direction = Eigen::Vector3d(1, -1, 1).normalized();
  } else {
    throw RenderError("camera.preset", "unknown preset '" + std::string(name) +
                                           "' (expected front, side, top or iso)");
  }
  camera.target = centre;
  camera.eye = centre + distance * direction;
  return camera;
}

Camera fit_camera(const Eigen::Vector3d& toward_eye, const Eigen::Vector3d& up,
                  const Eigen::AlignedBox3d& box, double aspect, double fov_y_deg, double margin) {
  if (box.isEmpty()) throw RenderError("camera.fit", "empty box");
  if (!(aspect > 0 && margin >= 1)) throw RenderError("camera.fit", "aspect > 0, margin >= 1");
  Camera camera;
  camera.fov_y_deg = fov_y_deg;
  camera.up = up;
  camera.target = box.center();
  const Eigen::Vector3d back = toward_eye.normalized();
  const Eigen::Vector3d right = up.cross(back).normalized();
  if (!right.allFinite()) throw RenderError("camera.up", "up vector is parallel to the view");
  const Eigen::Vector3d true_up = back.cross(right);
  // Pinhole: a point at (x, y) across the view and z towards the eye from the target is in
  // the image when |x| ≤ (D − z)·tan(fov/2)·aspect/margin and |y| ≤ (D − z)·tan(fov/2)/margin.
  const double tan_half = std::tan(0.5 * degrees_to_radians(fov_y_deg));
  double distance = 1e-6;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d offset =
        box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)) - camera.target;
    const double z = offset.dot(back);
    distance = std::max({distance, z + margin * std::abs(offset.dot(right)) / (tan_half * aspect),
                         z + margin * std::abs(offset.dot(true_up)) / tan_half});
  }
  camera.eye = camera.target + distance * back;
  return camera;
}

std::optional<Eigen::Vector2d> project_to_pixel(const Camera& camera, int width, int height,
                                                const Eigen::Vector3d& point) {
  const Eigen::Vector4d eye_space = view_matrix(camera) * point.homogeneous();
  if (eye_space.z() >= 0) return std::nullopt;  // the camera looks along −z
  const Eigen::Vector4d clip =
      projection_matrix(camera, double(width) / height, 1e-3, 1e3) * eye_space;
  const double ndc_x = clip.x() / clip.w(), ndc_y = clip.y() / clip.w();
  return Eigen::Vector2d(0.5 * (ndc_x + 1) * width, 0.5 * (1 - ndc_y) * height);
}

Eigen::Matrix4d view_matrix(const Camera& camera) {
  // gluLookAt: rows are the camera axes (right, up, back) in world coordinates.
  if (!((camera.eye - camera.target).norm() > 0))
    throw RenderError("camera.eye", "eye and target coincide");
  const Eigen::Vector3d back = (camera.eye - camera.target).normalized();
  const Eigen::Vector3d right = camera.up.cross(back).normalized();
  const Eigen::Vector3d true_up = back.cross(right);
  if (!right.allFinite() || right.norm() < 0.5)
    throw RenderError("camera.up", "up vector is parallel to the view direction");
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = right.transpose();
  view.block<1, 3>(1, 0) = true_up.transpose();
  view.block<1, 3>(2, 0) = back.transpose();
  view.block<3, 1>(0, 3) = -view.block<3, 3>(0, 0) * camera.eye;
  return view;
}

Eigen::Matrix4d projection_matrix(const Camera& camera, double aspect, double near_m,
                                  double far_m) {
  if (!(camera.fov_y_deg > 0 && camera.fov_y_deg < 180))
    throw RenderError("camera.fov_y_deg", "must be in (0, 180)");
  // gluPerspective: f = cot(fov_y / 2); z maps [-near, -far] to NDC [-1, 1].
  const double f = 1.0 / std::tan(0.5 * degrees_to_radians(camera.fov_y_deg));
  Eigen::Matrix4d projection = Eigen::Matrix4d::Zero();
  projection(0, 0) = f / aspect;
  projection(1, 1) = f;
  projection(2, 2) = (far_m + near_m) / (near_m - far_m);
  projection(2, 3) = 2.0 * far_m * near_m / (near_m - far_m);
  projection(3, 2) = -1.0;
  return projection;
}

double pixels_per_metre_at_target(const Camera& camera, int image_height) {
  // Pinhole model: the image height spans 2·d·tan(fov/2) metres at depth d.
  const double depth = (camera.target - camera.eye).norm();
  return image_height / (2.0 * depth * std::tan(0.5 * degrees_to_radians(camera.fov_y_deg)));
}

}  // namespace wetmix::render
