#include "render/colormap.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "render/error.hpp"

namespace wetmix::render {
namespace {
// Own table, hand-tuned so that relative luminance rises at every stop
// (0.015 … 0.77); the order follows the viridis idea of Smith & van der Walt (2015).
Colormap sequential_map() {
  return {"sequential",
          {{0.19f, 0.04f, 0.33f},
           {0.23f, 0.16f, 0.50f},
           {0.19f, 0.30f, 0.56f},
           {0.14f, 0.43f, 0.56f},
           {0.12f, 0.55f, 0.54f},
           {0.20f, 0.66f, 0.47f},
           {0.42f, 0.76f, 0.35f},
           {0.68f, 0.84f, 0.20f},
           {0.98f, 0.90f, 0.15f}},
          false};
}

Colormap moisture_map() {
  return {
      "moisture",
      {{0.93f, 0.87f, 0.70f}, {0.62f, 0.78f, 0.84f}, {0.30f, 0.52f, 0.76f}, {0.08f, 0.25f, 0.55f}},
      false};
}

Colormap diverging_map() {
  return {
      "diverging", {{0.23f, 0.30f, 0.75f}, {0.87f, 0.87f, 0.87f}, {0.71f, 0.02f, 0.15f}}, false};
}

Colormap material_map() {
  return {"material",
          {{0.85f, 0.70f, 0.45f},
           {0.50f, 0.52f, 0.56f},
           {0.25f, 0.45f, 0.75f},
           {0.80f, 0.30f, 0.25f},
           {0.35f, 0.65f, 0.35f},
           {0.60f, 0.40f, 0.70f},
           {0.95f, 0.60f, 0.20f},
           {0.20f, 0.65f, 0.65f}},
          true};
}
}  // namespace

Colormap colormap(std::string_view name) {
  if (name == "sequential" || name == "speed") return sequential_map();
  if (name == "moisture") return moisture_map();
  if (name == "diverging") return diverging_map();
  if (name == "material") return material_map();
  throw RenderError("colormap", "unknown colour map '" + std::string(name) +
                                    "' (expected sequential, moisture, diverging or material)");
}

Eigen::Vector3f colour_of(const Colormap& map, double fraction) {
  if (map.stops.empty()) throw RenderError("colormap", "colour map '" + map.name + "' is empty");
  const auto count = static_cast<long>(map.stops.size());
  if (map.categorical) {
    const long index = std::lround(std::isfinite(fraction) ? fraction : 0.0);
    return map.stops[static_cast<size_t>(((index % count) + count) % count)];
  }
  if (!std::isfinite(fraction)) fraction = 0.0;
  const double position = std::clamp(fraction, 0.0, 1.0) * static_cast<double>(count - 1);
  const long lower = std::min(static_cast<long>(position), count - 1);
  const long upper = std::min(lower + 1, count - 1);
  const auto weight = static_cast<float>(position - static_cast<double>(lower));
  return (1.0f - weight) * map.stops[static_cast<size_t>(lower)] +
         weight * map.stops[static_cast<size_t>(upper)];
}

Eigen::Vector3f colour_of(const Colormap& map, double value, double min, double max) {
  if (map.categorical) return colour_of(map, value);
  if (!(max > min)) throw RenderError("colormap.range", "max must be greater than min");
  return colour_of(map, (value - min) / (max - min));
}

std::vector<Eigen::Vector3f> colours_of(const Colormap& map, const std::vector<double>& values,
                                        double min, double max) {
  std::vector<Eigen::Vector3f> colours;
  colours.reserve(values.size());
  for (double value : values) colours.push_back(colour_of(map, value, min, max));
  return colours;
}

}  // namespace wetmix::render
