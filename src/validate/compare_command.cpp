#include "validate/compare_command.hpp"

#include <cstdio>

#include "case/input_error.hpp"
#include "validate/compare.hpp"
#include "validate/run_plan.hpp"

namespace wetmix::validate {

int compare_command(const CompareOptions& options) {
  try {
    const Study study = load_study(options.study);
    const CompareResult r = compare(study, options.jobs, options.output);
    std::fprintf(stderr,
                 "compare: %zu points, %d failing, rmse %.6g, max relative error %.4f; %s\n",
                 r.comparison.points.size(), r.comparison.failing_count(), r.comparison.rmse,
                 r.comparison.max_relative_error, (r.output_dir / "report.md").c_str());
    return 0;
  } catch (const casefile::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const RunFailure& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "compare: %s\n", e.what());
    return 1;
  }
}

}  // namespace wetmix::validate
