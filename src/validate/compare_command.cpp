#include "validate/compare_command.hpp"

#include <cstdio>

#include "validate/command_exit.hpp"
#include "validate/compare.hpp"
#include "validate/mpi_world.hpp"

namespace wetmix::validate {

int compare_command(const CompareOptions& options) {
  return exit_code_of("compare", [&] {
    start_mpi_if_launched();
    const Study study = load_study(options.study);
    const CompareResult r = compare(study, {options.jobs, options.threads}, options.output);
    if (!writes_outputs()) return 0;
    std::fprintf(stderr,
                 "compare: %zu points, %d failing, rmse %.6g, max relative error %.4f; %s\n",
                 r.comparison.points.size(), r.comparison.failing_count(), r.comparison.rmse,
                 r.comparison.max_relative_error, (r.output_dir / "report.md").c_str());
    return 0;
  });
}

}  // namespace wetmix::validate
