#pragma once
// The ranks a compare or diagnose is spread over (design.md, "More than one machine";
// docs/validation.md §2): `mpirun -n N wetmix compare STUDY` runs command i on rank i mod N,
// gathers every exit code on every rank, and lets rank 0 alone write the reports, plots and
// ledger. Without MPI in the build, or when mpirun did not start the process, a world of one.

#include <cstddef>
#include <functional>
#include <vector>

#include "validate/subprocess.hpp"

namespace wetmix::validate {

struct MpiWorld {
  int rank = 0;
  int size = 1;
  int ranks_on_node = 1;  // ranks sharing this machine's cores
};

// Starts MPI once if mpirun launched this process (MPI_Finalize runs at exit). Throws
// casefile::InputError (exit 2) when mpirun started several ranks but the build has no MPI: each
// rank would then run the whole study and write the same files.
void start_mpi_if_launched();

const MpiWorld& mpi_world();

// Rank 0 writes the outputs; every rank computes them from the same runs.
bool writes_outputs();

// Waits for every rank (no-op in a world of one).
void mpi_barrier();

// The cores this rank may use: the machine's, shared among the ranks on it.
int cores_for_this_rank();

// Runs the commands spread over the ranks, `jobs` at a time on each; returns every exit code
// on every rank. `on_done(index, code)` is called on the rank that ran command `index`.
std::vector<int> run_commands_on_ranks(const std::vector<Command>& commands, int jobs,
                                       const std::function<void(std::size_t, int)>& on_done = {});

}  // namespace wetmix::validate
