#include "app/frame_render.hpp"

#include <algorithm>
#include <cmath>

#include "app/view_common.hpp"
#include "render/renderer.hpp"

namespace wetmix::app {

using core::Vec3;

FrameData frame_of(const core::ParticleStore& p, double time, std::vector<geometry::Pose> poses) {
  FrameData f;
  f.time = time;
  f.positions = p.position;
  f.velocities = p.velocity;
  f.radii = p.radius;
  f.materials.assign(p.material.begin(), p.material.end());
  f.body_poses = std::move(poses);
  return f;
}

namespace {

std::string color_name(casefile::ColorBy c) {
  switch (c) {
    case casefile::ColorBy::speed:
      return "speed";
    case casefile::ColorBy::moisture:
      return "moisture";
    default:
      return "material";
  }
}

}  // namespace

FrameRenderer::FrameRenderer(const casefile::CaseSpec& spec,
                             std::vector<geometry::TriangleMesh> meshes,
                             const RenderChoices& choices)
    : spec_(spec), meshes_(std::move(meshes)) {
  const auto& r = spec.render;
  color_by_ = choices.color_by.value_or(color_name(r.color_by.value));
  camera_ = choices.camera.value_or(r.camera.value.preset);
  width_ = choices.width.value_or(static_cast<int>(r.width.value));
  height_ = choices.height.value_or(static_cast<int>(r.height.value));
  renderer_ = std::make_unique<render::OffscreenRenderer>(width_, height_, 4);
  for (const auto& m : spec.materials) {
    moisture_.push_back(m.moisture.value);
    material_names_.push_back(m.name.value);
  }
}

FrameRenderer::~FrameRenderer() = default;

void FrameRenderer::render(const FrameData& f, const std::filesystem::path& png) {
  render::Scene scene;
  std::vector<double> values(f.positions.size());
  double lo = 0.0, hi = 1.0;
  render::Colormap map = render::colormap(color_by_);
  if (color_by_ == "speed") {
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = f.velocities[i].norm();
    hi = std::max(1e-3, values.empty() ? 1.0 : *std::max_element(values.begin(), values.end()));
    scene.legend = render::Legend{"speed (m/s)", lo, hi, map};
  } else if (color_by_ == "moisture") {
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = moisture_[f.materials[i]];
    hi = std::max(1e-3, *std::max_element(moisture_.begin(), moisture_.end()));
    scene.legend = render::Legend{"moisture (-)", lo, hi, map};
  } else {
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = f.materials[i];
    hi = std::max<double>(1, static_cast<double>(moisture_.size()) - 1);
    scene.legend = material_legend(f, material_names_);
  }
  scene.spheres = render::make_sphere_set(f.positions, f.radii, values, map, lo, hi);
  const float opacity = static_cast<float>(spec_.render.body_opacity.value);
  for (std::size_t b = 0; b < meshes_.size() && b < f.body_poses.size(); ++b)
    scene.meshes.push_back(mesh_draw(meshes_[b], f.body_poses[b], opacity));
  if (spec_.render.cut_plane) {
    const auto& cp = spec_.render.cut_plane->value;
    scene.cut_plane =
        Eigen::Vector4d(cp.normal.x(), cp.normal.y(), cp.normal.z(), -cp.normal.dot(cp.point));
  }
  scene.caption = render::time_stamp(f.time);
  const Eigen::AlignedBox3d bounds = render::scene_bounds(scene);
  render::Camera camera;
  const auto& cs = spec_.render.camera.value;
  if (!camera_.empty())
    camera = render::camera_preset(camera_, bounds);
  else
    camera = render::Camera{cs.eye, cs.target, cs.up, cs.fov_deg > 0 ? cs.fov_deg : 35.0};
  scene.scale_bar_m = scale_bar_for(camera, double(width_) / height_);
  render::write_png(png, renderer_->render(scene, camera));
}

}  // namespace wetmix::app
