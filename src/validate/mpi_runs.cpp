#include "validate/mpi_runs.hpp"

#include <mpi.h>

namespace wetmix::validate {

std::vector<int> run_commands_mpi(const std::vector<Command>& commands, int jobs_per_rank) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  std::vector<Command> mine;  // round-robin: the runs are alike in cost
  std::vector<std::size_t> index;
  for (std::size_t i = static_cast<std::size_t>(rank); i < commands.size();
       i += static_cast<std::size_t>(size)) {
    mine.push_back(commands[i]);
    index.push_back(i);
  }
  const auto my_codes = run_commands(mine, jobs_per_rank);
  std::vector<int> local(commands.size(), 0), codes(commands.size(), 0);
  for (std::size_t k = 0; k < index.size(); ++k) local[index[k]] = my_codes[k];
  // Each index is set on exactly one rank and 0 elsewhere, so a sum gathers them.
  MPI_Allreduce(local.data(), codes.data(), static_cast<int>(codes.size()), MPI_INT, MPI_SUM,
                MPI_COMM_WORLD);
  return codes;
}

}  // namespace wetmix::validate
