#include "validate/run_plan.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "validate/mpi_world.hpp"
#include "validate/run_cache.hpp"
#include "validate/subprocess.hpp"

namespace wetmix::validate {
namespace {

// A cached run is one whose summary says it finished (run outputs, design.md).
bool finished_summary(const std::filesystem::path& dir) {
  std::ifstream in(dir / "summary.json");
  if (!in) return false;
  const auto summary = nlohmann::json::parse(in, nullptr, false);
  if (summary.is_discarded() || !summary.contains("status")) return false;
  const auto& status = summary["status"];
  return status == "completed" || status == "settled";
}

// Under MPI, RUNS are all ranks' runs and JOBS this rank's: each rank holds about 1/size.
int threads_per_run(std::size_t runs, int jobs) {
  const int cores = cores_for_this_rank();
  const auto size = static_cast<std::size_t>(mpi_world().size);
  const auto concurrent = static_cast<int>(std::min<std::size_t>((runs + size - 1) / size, jobs));
  if (concurrent >= cores) return 1;
  return std::max(1, cores / std::max(concurrent, 1));
}

}  // namespace

std::string number_override(const std::string& path, double value) {
  return fmt::format("{}={}", path, value);
}

std::vector<PlannedRun> plan_runs(const Study& study, const std::vector<MeasuredPoint>& points,
                                  const std::filesystem::path& output_dir,
                                  const std::string& executable_hash) {
  std::vector<PlannedRun> runs;
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (int seed = 1; seed <= study.replicates; ++seed) {
      PlannedRun run{i, seed, study.fixed};
      for (std::size_t c = 0; c < study.conditions.size(); ++c)
        run.overrides.push_back(
            number_override(study.conditions[c].case_path, points[i].condition_values[c]));
      run.overrides.push_back(fmt::format("simulation.seed={}", seed));
      run.key = cache_key({study.case_file, run.overrides, executable_hash});
      run.dir = output_dir / "runs" / run.key;
      run.cached = finished_summary(run.dir);
      runs.push_back(std::move(run));
    }
  }
  return runs;
}

int execute_runs(const Study& study, std::vector<PlannedRun>& runs,
                 const std::filesystem::path& wetmix, RunSlots slots) {
  const int jobs = slots.jobs;
  std::vector<Command> commands;
  std::vector<std::size_t> which;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    if (runs[r].cached) continue;
    std::filesystem::create_directories(runs[r].dir);
    std::filesystem::remove(runs[r].dir / "summary.json");
    which.push_back(r);
  }
  // No rank starts a run before every rank has planned and cleared its folders: a run that
  // finished early would otherwise look cached to a rank still planning.
  mpi_barrier();
  const int threads = slots.threads > 0 ? slots.threads : threads_per_run(which.size(), jobs);
  for (std::size_t r : which) {
    // Several runs share the cores: OpenMP threads that spin while they wait for each other
    // burn the time the other runs need (a two-thread mixer run among four jobs on 2 cores took
    // ~3x the CPU time per step of a one-thread run); so they sleep unless the user says.
    Command cmd{{wetmix.string(), "run", study.case_file.string()},
                runs[r].dir / "run.log",
                {"OMP_WAIT_POLICY=PASSIVE"}};
    for (const auto& o : runs[r].overrides) cmd.argv.insert(cmd.argv.end(), {"--set", o});
    cmd.argv.insert(cmd.argv.end(), {"--output", runs[r].dir.string(), "--threads",
                                     std::to_string(threads), "--quiet"});
    if (std::filesystem::exists(runs[r].dir / "checkpoint.h5")) cmd.argv.push_back("--resume");
    commands.push_back(std::move(cmd));
  }
  std::string failures;
  const auto& world = mpi_world();
  const auto codes = run_commands_on_ranks(commands, jobs, [&](std::size_t k, int code) {
    if (world.size > 1)
      std::fprintf(stderr, "compare: rank %d/%d: run %zu/%zu done (exit %d): %s\n", world.rank,
                   world.size, k + 1, commands.size(), code, runs[which[k]].dir.c_str());
    else
      std::fprintf(stderr, "compare: run %zu/%zu done (exit %d): %s\n", k + 1, commands.size(),
                   code, runs[which[k]].dir.c_str());
  });
  // Every rank sees every exit code and (on a shared file system) every summary.
  for (std::size_t k = 0; k < commands.size(); ++k)
    if (codes[k] != 0 || !finished_summary(runs[which[k]].dir))
      failures += fmt::format("{}{} (exit {}, log {})", failures.empty() ? "" : "; ",
                              runs[which[k]].dir.string(), codes[k], commands[k].log.string());
  if (!failures.empty()) throw RunFailure("compare: runs failed: " + failures);
  return static_cast<int>(codes.size());
}

}  // namespace wetmix::validate
