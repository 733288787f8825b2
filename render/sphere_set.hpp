#pragma once
// Building a SphereSet from the plain arrays a run writes (double positions and
// radii, one scalar per particle), and the frame file names of design.md.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "render/colormap.hpp"
#include "render/scene.hpp"

namespace wetmix::render {

// Spheres coloured by `values` on [min, max] (or by index for a categorical
// map). Throws RenderError("spheres", …) when the arrays differ in length.
SphereSet make_sphere_set(const std::vector<Eigen::Vector3d>& centres,
                          const std::vector<double>& radii, const std::vector<double>& values,
                          const Colormap& map, double min, double max);

// "frame_00042.png" (design.md: frames/frame_NNNNN.png).
std::string frame_file_name(int index);

}  // namespace wetmix::render
