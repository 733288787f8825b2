#pragma once
// The exit codes of the study commands (compare, diagnose): 2 for bad input with its one-line
// message naming file, line and key; 1 when a run or a plot failed; else what BODY returns.

#include <cstdio>
#include <exception>

#include "case/input_error.hpp"
#include "validate/run_plan.hpp"

namespace wetmix::validate {

template <class Body>
int exit_code_of(const char* command, Body&& body) {
  try {
    return body();
  } catch (const casefile::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const RunFailure& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", command, e.what());
    return 1;
  }
}

}  // namespace wetmix::validate
