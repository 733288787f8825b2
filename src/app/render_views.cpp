#include "app/render_views.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/options_json.hpp"
#include "app/view_common.hpp"
#include "app/view_heap.hpp"
#include "app/view_mixer.hpp"
#include "app/view_sampler.hpp"
#include "case/input_error.hpp"

namespace wetmix::app {

namespace {

// The analysis a view draws, and its summary.json key.
const std::optional<AnalysisRef>& analysis_of(View view, const ViewCase& c) {
  static const std::optional<AnalysisRef> none;
  return view == View::heap ? c.heap : view == View::sampler ? c.sampler : none;
}

nlohmann::json compute_result(View view, const ViewCase& c, const FrameData& frame) {
  const std::vector<double> masses = masses_of(frame, c.densities);
  const analysis::ParticleArrays arrays{frame.positions, frame.radii, frame.materials, masses};
  if (view == View::heap) {
    const nlohmann::json options = c.heap ? c.heap->options : nlohmann::json::object();
    return analysis::angle_of_repose(arrays,
                                     analysis::angle_of_repose_options(options, c.materials));
  }
  if (!c.sampler)
    throw casefile::InputError("--view", 0, "view",
                               "sampler: the case has no [[analysis]] of type sampler_smh");
  return analysis::sampler_smh(arrays, analysis::sampler_options(c.sampler->options, c.materials));
}

}  // namespace

View view_named(const std::string& name) {
  if (name == "heap") return View::heap;
  if (name == "mixing") return View::mixing;
  if (name == "discharge") return View::discharge;
  if (name == "sampler") return View::sampler;
  throw casefile::InputError(
      "--view", 0, "view",
      "unknown view '" + name + "' (expected heap, mixing, discharge or sampler)");
}

std::string view_name(View view) {
  switch (view) {
    case View::heap:
      return "heap";
    case View::mixing:
      return "mixing";
    case View::discharge:
      return "discharge";
    case View::sampler:
      break;
  }
  return "sampler";
}

std::size_t frame_nearest(const std::vector<double>& times, double time) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < times.size(); ++k)
    if (std::abs(times[k] - time) < std::abs(times[best] - time)) best = k;
  return best;
}

std::size_t default_view_frame(View view, const ViewCase& c, const std::vector<double>& times) {
  if (times.empty()) throw casefile::InputError("--view", 0, "view", "the run has no frames");
  switch (view) {
    case View::mixing:
      if (!c.rotation)
        throw casefile::InputError("--view", 0, "view",
                                   "mixing: the case has no rotating body; pick a frame with "
                                   "--time");
      {  // mid-mixing: halfway through the rotation before the door opens
        const double stop =
            std::min(c.rotation->window.stop, c.door ? c.door->start : c.rotation->window.stop);
        return frame_nearest(times, 0.5 * (c.rotation->window.start + stop));
      }
    case View::discharge:
      if (!c.door)
        throw casefile::InputError("--view", 0, "view",
                                   "discharge: the case has no door (hinge motion)");
      return frame_nearest(times, c.door->stop);
    case View::heap:
    case View::sampler:
      break;
  }
  return times.size() - 1;
}

nlohmann::json view_results(View view, const ViewCase& c, const FrameData& frame,
                            const nlohmann::json& summary) {
  if (view == View::mixing || view == View::discharge) return nullptr;
  const auto& ref = analysis_of(view, c);
  const bool final_frame = summary.is_object() && summary.contains("time") &&
                           std::abs(summary["time"].get<double>() - frame.time) <=
                               1e-9 * std::max(1.0, std::abs(frame.time));
  if (ref && final_frame && summary.contains(ref->name) && summary[ref->name].is_object())
    return summary[ref->name];
  return compute_result(view, c, frame);
}

ViewPicture build_view(View view, const ViewCase& c, const FrameData& frame,
                       const nlohmann::json& results, double aspect) {
  switch (view) {
    case View::heap:
      return heap_view(c, frame, results, aspect);
    case View::mixing:
      return mixing_view(c, frame, aspect);
    case View::discharge:
      return discharge_view(c, frame, aspect);
    case View::sampler:
      break;
  }
  return sampler_view(c, frame, results, aspect);
}

}  // namespace wetmix::app
