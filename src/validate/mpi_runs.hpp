#pragma once
// Spreading a compare's runs over MPI ranks (built only with WETMIX_MPI and OpenMPI found:
// WETMIX_WITH_MPI is then defined).

#include <vector>

#include "validate/subprocess.hpp"

namespace wetmix::validate {

// Every rank calls it with the same commands (after MPI_Init). Command i runs on rank
// i mod size, `jobs_per_rank` at a time there; the exit codes are gathered on every rank.
std::vector<int> run_commands_mpi(const std::vector<Command>& commands, int jobs_per_rank);

}  // namespace wetmix::validate
