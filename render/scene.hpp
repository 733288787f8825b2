#pragma once
// Plain-data description of one frame: spheres, triangle meshes, 3-D line
// segments, an optional cut plane, and the 2-D overlays (legend, caption,
// scale bar). Nothing here knows about the DEM core.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "render/colormap.hpp"

namespace wetmix::render {

// Lighting model (spheres and meshes): one point light at the eye, so a
// surface facing the camera shows exactly its own colour:
// shown = colour · (kAmbientLight + (1 − kAmbientLight)·|n·l|), l towards the eye.
constexpr float kAmbientLight = 0.3f;

struct SphereSet {
  std::vector<Eigen::Vector3f> centres;  // m, world frame
  std::vector<float> radii;              // m
  std::vector<Eigen::Vector3f> colours;  // sRGB in [0, 1]; same length as centres
};

struct MeshDraw {
  std::vector<Eigen::Vector3f> vertices;  // m, body frame
  std::vector<std::array<uint32_t, 3>> triangles;
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();  // body → world
  Eigen::Vector3f colour{0.7f, 0.7f, 0.72f};
  float opacity = 1;  // < 1: blended after the opaque geometry
};

struct Legend {
  std::string label;  // e.g. "speed (m/s)"
  double min = 0, max = 1;
  Colormap map;
  // Categorical maps: categories[k] labels index k (e.g. material names); empty: the index.
  std::vector<std::string> categories;
};

// Text centred on the image point of a world position (e.g. a value inside a sampler cell),
// drawn on a light panel after the 3-D passes; skipped when the point is behind the eye.
struct TextLabel {
  Eigen::Vector3d at = Eigen::Vector3d::Zero();  // m, world frame
  std::string text;
};

struct Scene {
  SphereSet spheres;
  std::vector<MeshDraw> meshes;
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> lines;  // world segments
  Eigen::Vector3f line_colour{0.85f, 0.10f, 0.10f};
  float line_width_px = 3;
  bool lines_on_top = true;  // false: lines are hidden behind nearer spheres and meshes
  // (n, d): mesh fragments with n·x + d > 0 are cut away (spheres and lines are kept).
  std::optional<Eigen::Vector4d> cut_plane;
  std::optional<Legend> legend;
  std::vector<TextLabel> labels;
  std::string caption;     // top-left text, e.g. time_stamp(t)
  double scale_bar_m = 0;  // > 0: bottom-left bar of this length at the target's depth
  Eigen::Vector3f background{1, 1, 1};
};

}  // namespace wetmix::render
