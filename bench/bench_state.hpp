// A particle state shared by our benchmarks and the LIGGGHTS input (bench/peer):
// a LIGGGHTS/LAMMPS data file for atom_style granular (Atoms: id type diameter
// density x y z; Velocities: id vx vy vz wx wy wz), with the simulated time in
// its first (comment) line. Types are our material index + 1.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/simulation.hpp"

namespace wetmix::bench {

struct BenchState {
  double time = 0.0;
  std::uint64_t steps = 0;
  int types = 0;  // material count (walls included)
  Eigen::AlignedBox3d box;
  std::vector<core::Vec3> position, velocity, omega;
  std::vector<double> radius, density;
  std::vector<int> material;
};

// The particles of `sim` (in id order) at its current time.
BenchState capture_state(const core::Simulation& sim, const Eigen::AlignedBox3d& box);

// Written to path.tmp and renamed. Throws std::runtime_error on I/O failure.
void write_state(const BenchState& s, const std::filesystem::path& path);
// Throws std::runtime_error naming file and line for a malformed file.
BenchState read_state(const std::filesystem::path& path);

// Adds the state's particles to an empty `sim` built from the same case and
// puts the clock (and the walls' poses) at the state's time. The first half
// kick then has no forces (the contact history starts empty, as in LIGGGHTS
// reading the same file); benchmarks warm up before they time.
void load_state(const BenchState& s, core::Simulation& sim);

}  // namespace wetmix::bench
