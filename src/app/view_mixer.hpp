// The mixer mid-mixing with the drum cut away (paper Figure 12) and the discharge through the
// door into the sampler (Figure 13), particles coloured by material.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "app/render_views.hpp"

namespace wetmix::app {

// The bodies that form the drum: those that do not rotate and whose bounds contain the
// rotation axis point, or touch such a body's bounds (the door).
std::vector<std::size_t> drum_bodies(const ViewCase& c, const FrameData& frame);

// Looking obliquely down into the drum, 35° round from across the axis towards its −axis end,
// 40° above the horizontal; the drum's half facing the eye and its near end cap are removed.
ViewPicture mixing_view(const ViewCase& c, const FrameData& frame, double aspect);

// Looking along the axis from its −axis end, 25° round and 30° above the horizontal, with the
// drum's near half along the axis removed, over the drum, the door and the sampler.
ViewPicture discharge_view(const ViewCase& c, const FrameData& frame, double aspect);

}  // namespace wetmix::app
