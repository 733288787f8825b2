#pragma once
// Independent pinhole model for the renderer tests: the camera basis, the ray
// through a pixel centre, and byte colours. Written from the definitions
// (gluLookAt / gluPerspective), not from the renderer's code.
#include <Eigen/Core>
#include <cmath>
#include <numbers>

#include "render/renderer.hpp"

namespace wetmix::render::test {

struct Pinhole {
  Eigen::Vector3d eye, right, up, forward;
  double tan_half_fov;
  int width, height;

  Pinhole(const Camera& camera, int image_width, int image_height)
      : eye(camera.eye), width(image_width), height(image_height) {
    forward = (camera.target - camera.eye).normalized();
    right = forward.cross(camera.up).normalized();
    up = right.cross(forward);
    tan_half_fov = std::tan(0.5 * camera.fov_y_deg * std::numbers::pi / 180.0);
  }

  // Direction (world) of the ray through image point (u, v); v grows downwards.
  Eigen::Vector3d ray(double u, double v) const {
    const double aspect = double(width) / height;
    const double ndc_x = 2.0 * u / width - 1.0, ndc_y = 1.0 - 2.0 * v / height;
    return forward + ndc_x * aspect * tan_half_fov * right + ndc_y * tan_half_fov * up;
  }

  // Image point (u, v) of a world point in front of the camera.
  Eigen::Vector2d project(const Eigen::Vector3d& point) const {
    const Eigen::Vector3d d = point - eye;
    const double depth = d.dot(forward);
    const double aspect = double(width) / height;
    const double ndc_x = d.dot(right) / (depth * tan_half_fov * aspect);
    const double ndc_y = d.dot(up) / (depth * tan_half_fov);
    return {0.5 * (ndc_x + 1.0) * width, 0.5 * (1.0 - ndc_y) * height};
  }
};

// The silhouette of a sphere is the conic Q(u, v) = |d|²(|c|² − r²) − (d·c)² = 0
// (the ray d grazes the sphere: sin² of its angle to c equals r²/|c|²); Q < 0
// inside. Returns Q/|∇Q|, the signed distance in pixels to first order.
inline double silhouette_distance_px(const Pinhole& camera, const Eigen::Vector3d& centre,
                                     double radius, double u, double v) {
  const Eigen::Vector3d c = centre - camera.eye;
  auto conic = [&](double x, double y) {
    const Eigen::Vector3d d = camera.ray(x, y);
    return d.squaredNorm() * (c.squaredNorm() - radius * radius) - std::pow(d.dot(c), 2);
  };
  constexpr double h = 1e-3;
  const double du = (conic(u + h, v) - conic(u - h, v)) / (2 * h);
  const double dv = (conic(u, v + h) - conic(u, v - h)) / (2 * h);
  return conic(u, v) / std::hypot(du, dv);
}

inline Eigen::Vector3i bytes_of(const Image& image, int x, int y) {
  const uint8_t* p = image.pixel(x, y);
  return {p[0], p[1], p[2]};
}

inline Eigen::Vector3i bytes_of(const Eigen::Vector3f& colour) {
  return (colour * 255.0f).array().round().cast<int>();
}

inline int max_difference(const Eigen::Vector3i& a, const Eigen::Vector3i& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

// Colour of a lit surface whose normal makes cos_angle with the direction to the eye.
inline Eigen::Vector3f lit(const Eigen::Vector3f& colour, double cos_angle) {
  return colour * static_cast<float>(kAmbientLight + (1.0 - kAmbientLight) * std::abs(cos_angle));
}

}  // namespace wetmix::render::test
