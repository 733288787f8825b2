#pragma once
// Pinhole camera, the view and projection matrices it implies, and the presets
// (front, side, top, iso) that frame a bounding box.
#include <Eigen/Geometry>
#include <optional>
#include <string_view>

namespace wetmix::render {

struct Camera {
  Eigen::Vector3d eye{0, -1, 0};
  Eigen::Vector3d target{0, 0, 0};
  Eigen::Vector3d up{0, 0, 1};
  double fov_y_deg = 35;
};

// front: looks along +y; side: along -x; top: along -z (image up = +y);
// iso: along (-1, 1, -1). The eye is far enough that the bounding sphere of
// `bounds` fits the vertical field of view. Throws RenderError on an unknown name.
Camera camera_preset(std::string_view name, const Eigen::AlignedBox3d& bounds);

// Looks at the centre of `box` from direction `toward_eye` (target → eye) with image up
// near `up`, from the nearest distance at which every corner of the box lies inside the
// image shrunk by `margin` (1.08: an 8 % border) in both width and height.
Camera fit_camera(const Eigen::Vector3d& toward_eye, const Eigen::Vector3d& up,
                  const Eigen::AlignedBox3d& box, double aspect, double fov_y_deg = 35,
                  double margin = 1.08);

// Image point (x right, y down, pixel centres at +0.5) of a world point; empty when the
// point is not in front of the eye.
std::optional<Eigen::Vector2d> project_to_pixel(const Camera& camera, int width, int height,
                                                const Eigen::Vector3d& point);

// World → camera (OpenGL convention: camera looks along -z, y up).
Eigen::Matrix4d view_matrix(const Camera& camera);

// Perspective projection (gluPerspective convention, depth range [-1, 1]).
Eigen::Matrix4d projection_matrix(const Camera& camera, double aspect, double near_m, double far_m);

// Pixels per metre for a length perpendicular to the view at the target's depth.
double pixels_per_metre_at_target(const Camera& camera, int image_height);

}  // namespace wetmix::render
