// Run-level state beyond the simulation itself, saved with every checkpoint.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

namespace wetmix::app {

struct RunState {
  double next_output = 0.0;  // simulated time of the next frame
  std::int64_t frame = 0;    // index of the next frame
  std::uint64_t next_output_step = 0;
  std::uint64_t last_frame_step = 0;  // step of the last frame written
  std::vector<std::pair<std::size_t, std::size_t>> fill_progress;
  nlohmann::json analysis_series = nlohmann::json::object();
  double wall_seconds = 0.0;  // spent before this process (resumed runs)
  std::uint64_t steps_at_start = 0;

  nlohmann::json to_json() const;
  static RunState from_json(const nlohmann::json& j);
};

}  // namespace wetmix::app
