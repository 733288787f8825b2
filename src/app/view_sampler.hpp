// The sampler from above, each cell coloured by its pebble mass ratio X_i with the value and
// the number of grains printed in it and a legend (paper Figure 14), from a sampler_smh result.
#pragma once

#include <nlohmann/json.hpp>

#include "app/render_views.hpp"
#include "render/colormap.hpp"

namespace wetmix::app {

// Grey of a cell that holds no counted mass (X_i undefined).
inline const Eigen::Vector3f kEmptyCellColour{0.80f, 0.80f, 0.80f};

// The legend range: the used cells' ratios widened outward to multiples of 0.05 (a range of at
// least 0.05), so small differences between cells stay visible.
std::pair<double, double> ratio_range(const nlohmann::json& result);

// Floor height under the grid: the lowest body whose bounds cover the grid's centre, else the
// lowest particle bottom inside the grid, else 0.
double sampler_floor_z(const ViewCase& c, const FrameData& frame, const nlohmann::json& result);

ViewPicture sampler_view(const ViewCase& c, const FrameData& frame, const nlohmann::json& result,
                         double aspect);

}  // namespace wetmix::app
