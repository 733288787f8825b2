#include "app/view_mixer.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "app/view_common.hpp"
#include "case/input_error.hpp"
#include "render/camera.hpp"
#include "render/overlay.hpp"

namespace wetmix::app {

namespace {

const Eigen::Vector3f kDrumColour{0.80f, 0.80f, 0.82f};
const Eigen::Vector3f kRotorColour{0.30f, 0.42f, 0.62f};  // steel blue: apart from sand grey

double radians(double degrees) {
  return degrees * std::numbers::pi / 180.0;
}

const RotationSpec& rotation_of(const ViewCase& c, const char* view) {
  if (!c.rotation)
    throw casefile::InputError("--view", 0, "view",
                               std::string(view) +
                                   ": the case has no rotating body (no "
                                   "[[bodies.motion]] of type rotate)");
  return *c.rotation;
}

// Across the axis, horizontal: z × axis (or x when the axis is vertical).
Eigen::Vector3d across(const Eigen::Vector3d& axis) {
  const Eigen::Vector3d side = Eigen::Vector3d::UnitZ().cross(axis);
  return side.norm() > 1e-6 ? side.normalized() : Eigen::Vector3d::UnitX();
}

// Direction from the target to the eye: `round_deg` from `start` towards `towards`, raised by
// `elevation_deg` above the horizontal.
Eigen::Vector3d view_direction(const Eigen::Vector3d& start, const Eigen::Vector3d& towards,
                               double round_deg, double elevation_deg) {
  const double a = radians(round_deg), e = radians(elevation_deg);
  return (std::cos(e) * (std::cos(a) * start + std::sin(a) * towards) +
          std::sin(e) * Eigen::Vector3d::UnitZ())
      .normalized();
}

bool contains(const std::vector<std::size_t>& list, std::size_t b) {
  return std::find(list.begin(), list.end(), b) != list.end();
}

// The drum without the end cap on the eye's side: triangles whose normal is along the axis
// and whose centroid lies on the eye's side of the axis point along it.
render::MeshDraw drop_near_cap(render::MeshDraw mesh, const RotationSpec& r,
                               const Eigen::Vector3d& toward_eye) {
  const double eye_side = toward_eye.dot(r.axis) >= 0 ? 1.0 : -1.0;
  std::vector<std::array<uint32_t, 3>> kept;
  const Eigen::Matrix3d rotation = mesh.pose.topLeftCorner<3, 3>();
  const Eigen::Vector3d shift = mesh.pose.topRightCorner<3, 1>();
  for (const auto& t : mesh.triangles) {
    Eigen::Vector3d v[3];
    for (int k = 0; k < 3; ++k) v[k] = rotation * mesh.vertices[t[k]].cast<double>() + shift;
    const Eigen::Vector3d normal = (v[1] - v[0]).cross(v[2] - v[0]).normalized();
    const Eigen::Vector3d centroid = (v[0] + v[1] + v[2]) / 3.0;
    const bool cap = std::abs(normal.dot(r.axis)) > 0.99;
    if (!(cap && eye_side * r.axis.dot(centroid - r.point) > 0)) kept.push_back(t);
  }
  mesh.triangles = std::move(kept);
  return mesh;
}

Eigen::AlignedBox3d bounds_of(const ViewCase& c, const FrameData& frame,
                              const std::vector<std::size_t>& bodies) {
  Eigen::AlignedBox3d box;
  for (std::size_t b : bodies) box.extend(posed_bounds(c.bodies[b].mesh, pose_of(frame, b)));
  return box;
}

void finish(ViewPicture& view, const ViewCase& c, const FrameData& frame,
            const Eigen::AlignedBox3d& box, const Eigen::Vector3d& toward_eye, double aspect) {
  view.scene.spheres = spheres_by_material(frame);
  view.scene.legend = material_legend(frame, c.materials);
  view.camera = render::fit_camera(toward_eye, Eigen::Vector3d::UnitZ(), box, aspect);
  view.scene.scale_bar_m = scale_bar_for(view.camera, aspect);
}

}  // namespace

std::vector<std::size_t> drum_bodies(const ViewCase& c, const FrameData& frame) {
  const RotationSpec& r = rotation_of(c, "drum");
  std::vector<std::size_t> drum;
  Eigen::AlignedBox3d drum_box;
  for (std::size_t b = 0; b < c.bodies.size(); ++b) {
    const auto box = posed_bounds(c.bodies[b].mesh, pose_of(frame, b));
    if (!c.bodies[b].rotates && box.contains(r.point)) drum.push_back(b), drum_box.extend(box);
  }
  for (std::size_t b = 0; b < c.bodies.size(); ++b)
    if (!c.bodies[b].rotates && !contains(drum, b) &&
        posed_bounds(c.bodies[b].mesh, pose_of(frame, b)).intersects(drum_box))
      drum.push_back(b);
  return drum;
}

ViewPicture mixing_view(const ViewCase& c, const FrameData& frame, double aspect) {
  const RotationSpec& r = rotation_of(c, "mixing");
  const std::vector<std::size_t> drum = drum_bodies(c, frame);
  const Eigen::Vector3d toward_eye = view_direction(across(r.axis), -r.axis, 35.0, 40.0);
  // Cut through the axis, normal to the eye direction's part across the axis.
  const Eigen::Vector3d cut_normal = (toward_eye - toward_eye.dot(r.axis) * r.axis).normalized();
  const Eigen::AlignedBox3d drum_box = bounds_of(c, frame, drum);
  ViewPicture view;
  Eigen::AlignedBox3d box = drum_box;
  for (std::size_t b = 0; b < c.bodies.size(); ++b) {
    const auto pose = pose_of(frame, b);
    const bool in_drum = contains(drum, b);
    if (!in_drum && !posed_bounds(c.bodies[b].mesh, pose).intersects(drum_box)) continue;
    render::MeshDraw mesh =
        in_drum ? drop_near_cap(mesh_draw_cut(c.bodies[b].mesh, pose, r.point, cut_normal), r,
                                toward_eye)
                : mesh_draw(c.bodies[b].mesh, pose);
    mesh.colour = c.bodies[b].rotates ? kRotorColour : kDrumColour;
    view.scene.meshes.push_back(std::move(mesh));
    box.extend(posed_bounds(c.bodies[b].mesh, pose));
  }
  view.scene.caption =
      render::time_stamp(frame.time) + fmt::format("   mixing at {:.0f} rpm", r.rpm);
  finish(view, c, frame, box, toward_eye, aspect);
  return view;
}

ViewPicture discharge_view(const ViewCase& c, const FrameData& frame, double aspect) {
  if (!c.door)
    throw casefile::InputError("--view", 0, "view",
                               "discharge: the case has no door (no [[bodies.motion]] of type "
                               "hinge)");
  const RotationSpec& r = rotation_of(c, "discharge");
  const std::vector<std::size_t> drum = drum_bodies(c, frame);
  const Eigen::Vector3d toward_eye = view_direction(-r.axis, across(r.axis), 25.0, 30.0);
  ViewPicture view;
  Eigen::AlignedBox3d box = particle_bounds(frame);
  for (std::size_t b = 0; b < c.bodies.size(); ++b) {
    const auto pose = pose_of(frame, b);
    render::MeshDraw mesh = contains(drum, b)
                                ? mesh_draw_cut(c.bodies[b].mesh, pose, r.point, -r.axis)
                                : mesh_draw(c.bodies[b].mesh, pose);
    mesh.colour = c.bodies[b].rotates ? kRotorColour : kDrumColour;
    view.scene.meshes.push_back(std::move(mesh));
    box.extend(posed_bounds(c.bodies[b].mesh, pose));
  }
  view.scene.caption = render::time_stamp(frame.time) +
                       fmt::format("   discharge (door opens at {:.2f} s)", c.door->start);
  finish(view, c, frame, box, toward_eye, aspect);
  return view;
}

}  // namespace wetmix::app
