// Pieces the figure views share: spheres coloured by material with a legend, posed body
// meshes (whole, or with the half facing the camera cut away), boxes, and analysis inputs.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "app/frame_render.hpp"
#include "app/view_case.hpp"
#include "render/camera.hpp"
#include "render/scene.hpp"

namespace wetmix::app {

Eigen::Matrix4d matrix_of(const geometry::Pose& pose);

// A body mesh as drawn, posed.
render::MeshDraw mesh_draw(const geometry::TriangleMesh& mesh, const geometry::Pose& pose,
                           float opacity = 1.0f);

// The mesh clipped to n·(x − point) ≤ 0 (each triangle cut exactly at the plane): the part on
// the side n points to is removed, from this body alone (other bodies stay whole).
render::MeshDraw mesh_draw_cut(const geometry::TriangleMesh& mesh, const geometry::Pose& pose,
                               const Eigen::Vector3d& point, const Eigen::Vector3d& n);

Eigen::AlignedBox3d posed_bounds(const geometry::TriangleMesh& mesh, const geometry::Pose& pose);
Eigen::AlignedBox3d particle_bounds(const FrameData& frame);

// Particles coloured by material (the categorical "material" map), and a legend naming the
// materials the frame holds (none when it holds fewer than two).
render::SphereSet spheres_by_material(const FrameData& frame);
std::optional<render::Legend> material_legend(const FrameData& frame,
                                              const std::vector<std::string>& names);

// The pose of body b in this frame (identity when the frame has none).
geometry::Pose pose_of(const FrameData& frame, std::size_t b);

// Masses ρ·(4/3)πr³ (sphere volume) by the material densities, for the analyses.
std::vector<double> masses_of(const FrameData& frame, const std::vector<double>& densities);

// Scale-bar length: the largest 1, 2 or 5 × 10^k metres that spans at most a fifth of the
// image width at the camera's target depth (at least 2/5 of that fifth, so ≥ 4 px from 50 px).
double scale_bar_for(const render::Camera& camera, double aspect);

}  // namespace wetmix::app
