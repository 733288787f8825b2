#include "render/sphere_set.hpp"

#include <cstdio>

#include "render/error.hpp"

namespace wetmix::render {

SphereSet make_sphere_set(const std::vector<Eigen::Vector3d>& centres,
                          const std::vector<double>& radii, const std::vector<double>& values,
                          const Colormap& map, double min, double max) {
  if (radii.size() != centres.size() || values.size() != centres.size())
    throw RenderError("spheres", "centres, radii and values differ in length (" +
                                     std::to_string(centres.size()) + ", " +
                                     std::to_string(radii.size()) + ", " +
                                     std::to_string(values.size()) + ")");
  SphereSet spheres;
  spheres.centres.reserve(centres.size());
  spheres.radii.reserve(centres.size());
  for (size_t i = 0; i < centres.size(); ++i) {
    spheres.centres.push_back(centres[i].cast<float>());
    spheres.radii.push_back(static_cast<float>(radii[i]));
  }
  spheres.colours = colours_of(map, values, min, max);
  return spheres;
}

std::string frame_file_name(int index) {
  if (index < 0) throw RenderError("frame", "index must not be negative");
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05d.png", index);
  return name;
}

}  // namespace wetmix::render
