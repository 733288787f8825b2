#pragma once
// The `wetmix compare STUDY.toml [--jobs N] [--output DIR]` entry point the app's main calls.

#include <filesystem>

namespace wetmix::validate {

struct CompareOptions {
  std::filesystem::path study;
  int jobs = 0;                  // 0 = all cores
  int threads = 0;               // per run; 0 = the cores over the concurrent runs
  std::filesystem::path output;  // empty = STUDY_DIR/compare
};

// Exit code: 0 when the compare ran (failing points are its result, in report.md and
// summary.json); 2 for bad input (one line on stderr naming file, line and key); 1 when a run
// or a plot failed.
int compare_command(const CompareOptions& options);

}  // namespace wetmix::validate
