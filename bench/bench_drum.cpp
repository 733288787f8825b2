// Benchmark: the cost of mesh contacts. 20 000 sand grains (5 mm, paper Table
// 5–6: Hertz–Mindlin + rolling friction) in a tessellated drum (radius 0.15 m,
// length 0.1 m, axis x, ≥ 50 000 triangles) turning at 10 rpm, against the
// same grains in the same packing on an analytic floor in a box of five planes.
// Prints one line per bed with particle-steps per second.
// Usage: wetmix_bench_drum [particles=20000] [steps=300] [settle_s=0.01]
//                          [facets=400] [rings=50] [threads=all]
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <vector>

#include "core/mesh_wall.hpp"
#include "core/simulation.hpp"
#include "core/time_step.hpp"
#include "geometry/mesh.hpp"
#include "paper_sand.hpp"

using namespace wetmix;
using core::Vec3;

namespace {

constexpr double kRadius = 0.0025, kDrumRadius = 0.15, kHalfLength = 0.05;

struct Options {
  int particles = 20000, steps = 300, facets = 400, rings = 50, threads = 0;
  double settle = 0.01;
};

// Cap at x: rings of quads around a centre fan, `facets` around.
void add_cap(double x, int facets, int rings, std::vector<Vec3>& v,
             std::vector<geometry::Triangle>& t) {
  const auto centre = static_cast<uint32_t>(v.size());
  v.emplace_back(x, 0, 0);
  for (int ring = 1; ring <= rings; ++ring)
    for (int k = 0; k < facets; ++k) {
      const double a = 2 * std::numbers::pi * k / facets, rr = kDrumRadius * ring / rings;
      v.emplace_back(x, rr * std::cos(a), rr * std::sin(a));
    }
  auto id = [&](int ring, int k) {
    return static_cast<uint32_t>(centre + 1 + (ring - 1) * facets + (k % facets));
  };
  for (int k = 0; k < facets; ++k) t.push_back({centre, id(1, k), id(1, k + 1)});
  for (int ring = 1; ring < rings; ++ring)
    for (int k = 0; k < facets; ++k) {
      t.push_back({id(ring, k), id(ring + 1, k), id(ring + 1, k + 1)});
      t.push_back({id(ring, k), id(ring + 1, k + 1), id(ring, k + 1)});
    }
}

// Closed drum: `facets` × `rings` side quads and two caps of rings / 6 rings.
geometry::TriangleMesh make_drum(int facets, int rings) {
  std::vector<Vec3> v;
  std::vector<geometry::Triangle> t;
  for (int i = 0; i <= rings; ++i)
    for (int k = 0; k < facets; ++k) {
      const double a = 2 * std::numbers::pi * k / facets;
      v.emplace_back(-kHalfLength + 2 * kHalfLength * i / rings, kDrumRadius * std::cos(a),
                     kDrumRadius * std::sin(a));
    }
  auto id = [&](int i, int k) { return static_cast<uint32_t>(i * facets + k % facets); };
  for (int i = 0; i < rings; ++i)
    for (int k = 0; k < facets; ++k) {
      t.push_back({id(i, k), id(i + 1, k), id(i + 1, k + 1)});
      t.push_back({id(i, k), id(i + 1, k + 1), id(i, k + 1)});
    }
  add_cap(-kHalfLength, facets, std::max(1, rings / 6), v, t);
  add_cap(kHalfLength, facets, std::max(1, rings / 6), v, t);
  return geometry::make_mesh(std::move(v), std::move(t), nullptr, "<drum>");
}

core::Simulation make_engine(int threads) {
  return bench::paper_sand_engine(kRadius, threads);
}

// A cubic lattice of touching grains (gaps of 0.5 µm; 10 µm from the drum's
// circle, more than the 4.6 µm a 400-facet polygon cuts inside it) filling the
// drum (round) or the box (y within the drum's width) from the bottom up: the
// bed is loaded within the first steps.
void add_lattice(core::Simulation& sim, int count, bool round) {
  const double pitch = 2.0002 * kRadius, gap = kRadius + 1e-5, reach = kDrumRadius - gap;
  int added = 0;
  for (double z = -reach; z < reach && added < count; z += pitch)
    for (int j = 0; j * pitch <= reach && added < count; ++j)
      for (int side : {1, -1}) {
        const double y = side * j * pitch;
        const bool outside = round ? y * y + z * z > reach * reach : std::abs(y) > reach;
        if ((j == 0 && side < 0) || outside) continue;
        for (double x = -kHalfLength + gap; x <= kHalfLength - gap && added < count; x += pitch) {
          sim.add_particle(Vec3(x, y, z), kRadius, 0);
          ++added;
        }
      }
}

std::size_t wall_contacts(core::Simulation& sim) {
  std::size_t n = 0;
  for (const auto& slot : sim.wall_slots()) n += slot.wall >= 0;
  return n;
}

void settle_and_measure(core::Simulation& sim, const Options& o, const char* name,
                        std::size_t triangles) {
  sim.run(static_cast<std::uint64_t>(o.settle / sim.dt()));
  const auto t0 = std::chrono::steady_clock::now();
  sim.run(o.steps);
  const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - t0;
  const double rate = static_cast<double>(sim.particles().size()) * o.steps / wall.count();
  std::printf(
      "bench=%s particles=%zu triangles=%zu threads=%d dt=%.3g steps=%d pair_contacts=%zu "
      "wall_contacts=%zu particle_steps_per_s=%.3e\n",
      name, sim.particles().size(), triangles, sim.config().threads, sim.dt(), o.steps,
      sim.contact_count(), wall_contacts(sim), rate);
  std::fflush(stdout);
}

Options parse(int argc, char** argv) {
  Options o;
  if (argc > 1) o.particles = std::atoi(argv[1]);
  if (argc > 2) o.steps = std::atoi(argv[2]);
  if (argc > 3) o.settle = std::atof(argv[3]);
  if (argc > 4) o.facets = std::atoi(argv[4]);
  if (argc > 5) o.rings = std::atoi(argv[5]);
  o.threads = argc > 6 ? std::atoi(argv[6]) : omp_get_max_threads();
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  if (o.particles < 1 || o.steps < 1 || o.settle < 0 || o.facets < 3 || o.rings < 1 ||
      o.threads < 1) {
    std::fprintf(stderr, "wetmix_bench_drum: arguments must be positive\n");
    return 2;
  }
  {
    auto sim = make_engine(o.threads);
    geometry::MotionTimeline turn;
    turn.add(
        geometry::Rotate{.axis = Vec3::UnitX(), .angular_speed = geometry::rad_per_s_from_rpm(10)});
    geometry::MeshScene scene(make_drum(o.facets, o.rings));
    const std::size_t triangles = scene.mesh().triangles.size();
    sim.add_wall(std::make_unique<core::MeshWall>("drum", 0, std::move(scene), turn));
    add_lattice(sim, o.particles, true);
    settle_and_measure(sim, o, "drum_mesh", triangles);
  }
  {
    // The same grains and packing as a block on a floor at the drum's bottom,
    // walled in x and y (shallower: the box is wider than the drum's bottom).
    auto sim = make_engine(o.threads);
    sim.add_wall(
        std::make_unique<core::PlaneWall>("floor", 0, Vec3(0, 0, -kDrumRadius), Vec3::UnitZ()));
    for (int axis : {0, 1}) {
      const double half = axis == 0 ? kHalfLength : kDrumRadius;
      sim.add_wall(
          std::make_unique<core::PlaneWall>("lo", 0, -half * Vec3::Unit(axis), Vec3::Unit(axis)));
      sim.add_wall(
          std::make_unique<core::PlaneWall>("hi", 0, half * Vec3::Unit(axis), -Vec3::Unit(axis)));
    }
    add_lattice(sim, o.particles, false);
    settle_and_measure(sim, o, "drum_plane", 0);
  }
  return 0;
}
