// The paper's figure views of a run (`wetmix render DIR --view NAME`): the settled heap with
// its fitted cone lines (Figures 8, 10), the mixer mid-mixing with the drum cut away
// (Figure 12), the discharge into the sampler (Figure 13), and the sampler from above with each
// cell coloured by its pebble mass ratio (Figure 14). docs/render.md shows each.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/frame_render.hpp"
#include "app/view_case.hpp"
#include "render/camera.hpp"
#include "render/scene.hpp"

namespace wetmix::app {

enum class View { heap, mixing, discharge, sampler };

// Throws casefile::InputError("--view", 0, "view", …) for an unknown name.
View view_named(const std::string& name);
std::string view_name(View view);

// The frame a view shows when no time is asked for: heap and sampler the last frame, mixing
// the one nearest the middle of the rotation before the door opens, discharge the one nearest
// the door fully open.
// Throws casefile::InputError when the case lacks what the view needs (no rotation, no door).
std::size_t default_view_frame(View view, const ViewCase& c, const std::vector<double>& times);

// The frame nearest `time` (s).
std::size_t frame_nearest(const std::vector<double>& times, double time);

struct ViewPicture {
  render::Scene scene;
  render::Camera camera;
};

// `results`: the analysis result the view draws (angle_of_repose for heap, sampler_smh for
// sampler) when it belongs to this frame, else null and the view computes it from the frame.
ViewPicture build_view(View view, const ViewCase& c, const FrameData& frame,
                       const nlohmann::json& results, double aspect);

// The result a view draws for `frame`: summary.json's entry when the frame is the run's final
// state (the summary's time), else computed from the frame with the case's options.
nlohmann::json view_results(View view, const ViewCase& c, const FrameData& frame,
                            const nlohmann::json& summary);

}  // namespace wetmix::app
