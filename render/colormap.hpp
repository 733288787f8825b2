#pragma once
// Colour maps: evenly spaced colour stops, interpolated linearly (continuous
// maps) or picked by integer index (categorical maps, e.g. material ids).
#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

namespace wetmix::render {

struct Colormap {
  std::string name;
  std::vector<Eigen::Vector3f> stops;  // sRGB in [0, 1], evenly spaced over [0, 1]
  bool categorical = false;            // true: value is an index, stops cycle
};

// Named maps: "sequential" (dark violet → teal → yellow, luminance rises
// monotonically; for speed), "moisture" (dry sand → deep blue), "diverging"
// (blue → grey → red) and "material" (categorical). Throws RenderError otherwise.
Colormap colormap(std::string_view name);

// Continuous map: `fraction` in [0, 1] (clamped). Categorical: round(fraction)
// is the index, taken modulo the number of stops.
Eigen::Vector3f colour_of(const Colormap& map, double fraction);

// Colour of `value` on [min, max] (continuous), or of index `value` (categorical).
Eigen::Vector3f colour_of(const Colormap& map, double value, double min, double max);

// One colour per value, for SphereSet::colours.
std::vector<Eigen::Vector3f> colours_of(const Colormap& map, const std::vector<double>& values,
                                        double min, double max);

}  // namespace wetmix::render
