// `wetmix run`: the step loop with fills, output frames, analyses, rendering,
// checkpoints, progress and the instability guard.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace wetmix::app {

struct RunOptions {
  std::filesystem::path case_file;
  std::vector<std::string> overrides;  // --set PATH=VALUE
  std::optional<std::filesystem::path> output;
  bool resume = false;
  int threads = 0;     // 0: the case's [simulation] threads
  bool quiet = false;  // no progress lines
};

// Exit code: 0 done, 1 failed run (after a checkpoint), 2 bad input, 130/143 on
// SIGINT/SIGTERM (after a checkpoint).
int run_case(const RunOptions& options);

}  // namespace wetmix::app
