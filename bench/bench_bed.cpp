// Benchmark: a settled bed of 20 000 sand spheres (5 mm, paper Table 5–6:
// Hertz–Mindlin + rolling friction) in a box, on 1 thread and on all threads.
// Prints one line per run with particle-steps per second.
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "core/simulation.hpp"
#include "core/time_step.hpp"
#include "paper_sand.hpp"

using namespace wetmix;
using core::Vec3;

namespace {

core::Simulation make_bed(int count, int threads, double& box) {
  const double r = 0.0025;
  core::Simulation sim = bench::paper_sand_engine(r, threads);
  const int per_layer = 40;
  box = per_layer * 2.2 * r;
  sim.add_wall(std::make_unique<core::PlaneWall>("floor", 0, Vec3::Zero(), Vec3::UnitZ()));
  sim.add_wall(std::make_unique<core::PlaneWall>("x0", 0, Vec3::Zero(), Vec3::UnitX()));
  sim.add_wall(std::make_unique<core::PlaneWall>("x1", 0, Vec3(box, 0, 0), -Vec3::UnitX()));
  sim.add_wall(std::make_unique<core::PlaneWall>("y0", 0, Vec3::Zero(), Vec3::UnitY()));
  sim.add_wall(std::make_unique<core::PlaneWall>("y1", 0, Vec3(0, box, 0), -Vec3::UnitY()));
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> jitter(-0.09 * r, 0.09 * r);
  // Loose lattice, odd layers shifted by half a pitch so grains fall into the
  // hollows below and the bed packs randomly rather than in columns.
  const double pitch = 2.2 * r;
  for (int k = 0; k < count; ++k) {
    const int x = k % (per_layer - 1), y = (k / (per_layer - 1)) % (per_layer - 1);
    const int z = k / ((per_layer - 1) * (per_layer - 1));
    const double shift = (z % 2) * 0.5 * pitch;
    sim.add_particle(
        Vec3((x + 0.5) * pitch + shift + jitter(rng), (y + 0.5) * pitch + shift + jitter(rng),
             (z + 0.5) * pitch + r + jitter(rng)),
        r, 0);
  }
  return sim;
}

double measure(core::Simulation& sim, int steps) {
  const auto t0 = std::chrono::steady_clock::now();
  sim.run(steps);
  const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - t0;
  return static_cast<double>(sim.particles().size()) * steps / wall.count();
}

}  // namespace

int main(int argc, char** argv) {
  const int count = argc > 1 ? std::atoi(argv[1]) : 20000;
  const int steps = argc > 2 ? std::atoi(argv[2]) : 2000;
  double box = 0;
  auto sim = make_bed(count, 1, box);
  // Settle: 0.25 s of falling and packing (the bed is ~12 layers deep).
  sim.run(static_cast<std::uint64_t>(0.25 / sim.dt()));
  const double ke = sim.kinetic_energy() / count;
  for (int threads : {1, omp_get_max_threads()}) {
    core::SimulationConfig cfg = sim.config();
    cfg.threads = threads;
    core::Simulation run(sim.materials(), sim.pair_table(), cfg);
    // Same bed, fresh engine with the chosen thread count.
    const auto& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i)
      run.add_particle(p.position[i], p.radius[i], p.material[i], p.velocity[i], p.omega[i]);
    run.add_wall(std::make_unique<core::PlaneWall>("floor", 0, Vec3::Zero(), Vec3::UnitZ()));
    run.add_wall(std::make_unique<core::PlaneWall>("x0", 0, Vec3::Zero(), Vec3::UnitX()));
    run.add_wall(std::make_unique<core::PlaneWall>("x1", 0, Vec3(box, 0, 0), -Vec3::UnitX()));
    run.add_wall(std::make_unique<core::PlaneWall>("y0", 0, Vec3::Zero(), Vec3::UnitY()));
    run.add_wall(std::make_unique<core::PlaneWall>("y1", 0, Vec3(0, box, 0), -Vec3::UnitY()));
    run.run(200);  // warm up: contact history re-forms
    const double rate = measure(run, steps);
    std::printf(
        "bench=settled_bed particles=%zu threads=%d dt=%.3g steps=%d contacts=%zu "
        "ke_per_particle=%.2e particle_steps_per_s=%.3e\n",
        run.particles().size(), threads, run.dt(), steps, run.contact_count(), ke, rate);
  }
  return 0;
}
