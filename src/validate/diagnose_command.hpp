#pragma once
// The `wetmix diagnose STUDY.toml [...]` entry point the app's main calls.

#include <filesystem>
#include <string>

#include "validate/diagnose.hpp"

namespace wetmix::validate {

struct DiagnoseCommandOptions {
  std::filesystem::path study;
  DiagnoseOptions diagnose;
  std::string criterion = "aic";  // aic | bic
  bool full_case = false;         // rank with the full case even when the study has a probe
};

// Exit code: 0 when the diagnosis ran (its verdict is in diagnosis.md and diagnosis.json); 2 for
// bad input; 1 when a run or a plot failed.
int diagnose_command(DiagnoseCommandOptions options);

}  // namespace wetmix::validate
