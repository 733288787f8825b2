#include "validate/mpi_world.hpp"

#include <algorithm>
#include <cstdlib>
#include <string>
#include <thread>

#include "case/input_error.hpp"

#ifdef WETMIX_WITH_MPI
#include <mpi.h>
#endif

namespace wetmix::validate {
namespace {

MpiWorld world_state;

// The launcher's environment: OpenMPI's names, then PMIx/PMI's (Slurm, MPICH).
int env_int(std::initializer_list<const char*> names, int fallback) {
  for (const char* n : names)
    if (const char* v = std::getenv(n)) return std::max(1, std::atoi(v));
  return fallback;
}

#ifdef WETMIX_WITH_MPI
void finalize_at_exit() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}
#endif

}  // namespace

void start_mpi_if_launched() {
  static bool started = false;
  if (started) return;
  started = true;
  const int launched = env_int({"OMPI_COMM_WORLD_SIZE", "PMIX_SIZE", "PMI_SIZE"}, 1);
  if (launched <= 1 && !std::getenv("OMPI_COMM_WORLD_RANK")) return;
#ifdef WETMIX_WITH_MPI
  MPI_Init(nullptr, nullptr);
  std::atexit(finalize_at_exit);
  MPI_Comm_rank(MPI_COMM_WORLD, &world_state.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &world_state.size);
  world_state.ranks_on_node = env_int({"OMPI_COMM_WORLD_LOCAL_SIZE", "MPI_LOCALNRANKS"}, 1);
#else
  if (launched > 1)
    throw casefile::InputError("command line", 0, "mpirun",
                               "started with " + std::to_string(launched) +
                                   " ranks, but this build has no MPI (install libopenmpi-dev "
                                   "and rebuild, or run without mpirun)");
#endif
}

const MpiWorld& mpi_world() {
  return world_state;
}

bool writes_outputs() {
  return world_state.rank == 0;
}

void mpi_barrier() {
#ifdef WETMIX_WITH_MPI
  if (world_state.size > 1) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

int cores_for_this_rank() {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, cores / std::max(1, world_state.ranks_on_node));
}

std::vector<int> run_commands_on_ranks(const std::vector<Command>& commands, int jobs,
                                       const std::function<void(std::size_t, int)>& on_done) {
  if (world_state.size == 1) return run_commands(commands, jobs, on_done);
#ifdef WETMIX_WITH_MPI
  std::vector<Command> mine;  // round-robin: the runs of a study are alike in cost
  std::vector<std::size_t> index;
  for (std::size_t i = static_cast<std::size_t>(world_state.rank); i < commands.size();
       i += static_cast<std::size_t>(world_state.size)) {
    mine.push_back(commands[i]);
    index.push_back(i);
  }
  const auto my_codes = run_commands(mine, jobs, [&](std::size_t k, int code) {
    if (on_done) on_done(index[k], code);
  });
  std::vector<int> local(commands.size(), 0), codes(commands.size(), 0);
  for (std::size_t k = 0; k < index.size(); ++k) local[index[k]] = my_codes[k];
  // Each index is set on exactly one rank and 0 elsewhere, so a sum gathers them.
  MPI_Allreduce(local.data(), codes.data(), static_cast<int>(codes.size()), MPI_INT, MPI_SUM,
                MPI_COMM_WORLD);
  return codes;
#else
  return run_commands(commands, jobs, on_done);
#endif
}

}  // namespace wetmix::validate
