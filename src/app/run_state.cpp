#include "app/run_state.hpp"

namespace wetmix::app {

nlohmann::json RunState::to_json() const {
  nlohmann::json j;
  j["next_output"] = next_output;
  j["frame"] = frame;
  j["next_output_step"] = next_output_step;
  j["last_frame_step"] = last_frame_step;
  j["fill_progress"] = fill_progress;
  j["analysis_series"] = analysis_series;
  j["wall_seconds"] = wall_seconds;
  return j;
}

RunState RunState::from_json(const nlohmann::json& j) {
  RunState s;
  s.next_output = j.at("next_output").get<double>();
  s.frame = j.at("frame").get<std::int64_t>();
  s.next_output_step = j.at("next_output_step").get<std::uint64_t>();
  s.last_frame_step = j.at("last_frame_step").get<std::uint64_t>();
  s.fill_progress = j.at("fill_progress").get<std::vector<std::pair<std::size_t, std::size_t>>>();
  s.analysis_series = j.at("analysis_series");
  s.wall_seconds = j.at("wall_seconds").get<double>();
  return s;
}

}  // namespace wetmix::app
