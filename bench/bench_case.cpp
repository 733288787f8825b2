// Benchmark of a shipped case as `wetmix run` builds it (cases/<name>/case.toml,
// its meshes and motions, `--set` overrides): the case is run from t = 0 to
// --until once and that state is kept in --state (a LIGGGHTS data file, see
// bench_state.hpp); every later call starts from it (a state older than --until
// is first advanced to it, its contact history starting empty). Then, per thread count,
// --warmup steps re-form the contacts and --steps steps are timed.
// Prints one line per thread count with particle-steps per second.
//
// wetmix_bench_case CASE --until T --state FILE [--set PATH=VALUE]... [--time-set PATH=VALUE]...
//                   [--label NAME] [--steps 1000] [--warmup 200] [--threads 1,2]
//                   [--export-meshes DIR] [--no-triangle-cache] [--scalar-contacts]
//                   [--dump-positions PREFIX]
// --set applies to the preparation and the timing, --time-set to the timing only
// (so runs with other contact models start from one state).
// --export-meshes writes every body at its pose at the state's time as ASCII
// STL (DIR/<body>.stl), for the LIGGGHTS input of bench/peer. --no-triangle-cache
// makes the mesh walls ask Embree for every particle every step (the former cost).
// --scalar-contacts computes the particle pairs one at a time instead of in the
// SIMD batch (models/contact_batch.hpp), for A/B runs of one binary.
// --dump-positions writes the final positions in id order to PREFIX.<threads>
// ("x y z" per line, 17 digits), so two builds can be compared number by number
// (scripts/compare_positions.py) where the checksum only says equal or not.
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/build_run.hpp"
#include "app/effect_schema.hpp"
#include "bench_state.hpp"
#include "case/effect_schema.hpp"
#include "core/mesh_wall.hpp"
#include "geometry/mesh_export.hpp"

using namespace wetmix;

namespace {

struct Options {
  std::filesystem::path case_file, state, export_meshes;
  std::vector<std::string> overrides;       // --set: preparation and timing
  std::vector<std::string> time_overrides;  // --time-set: timing only (e.g. another model)
  std::string label = "case";
  double until = -1.0;
  int steps = 1000, warmup = 200;
  std::vector<int> threads{1, 2};
  bool triangle_cache = true;
  bool batched_contacts = true;
  std::string dump_positions;  // prefix; empty: none
};

[[noreturn]] void usage(const std::string& what) {
  std::fprintf(stderr,
               "wetmix_bench_case: %s\nusage: wetmix_bench_case CASE --until T --state FILE "
               "[--set PATH=VALUE]... [--time-set PATH=VALUE]... [--label NAME] [--steps N] "
               "[--warmup N] [--threads 1,2] "
               "[--export-meshes DIR] [--no-triangle-cache] [--scalar-contacts] "
               "[--dump-positions PREFIX]\n",
               what.c_str());
  std::exit(2);
}

std::vector<int> parse_threads(const std::string& text) {
  std::vector<int> out;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t comma = std::min(text.find(',', pos), text.size());
    const int t = std::atoi(text.substr(pos, comma - pos).c_str());
    if (t < 1) usage("--threads: expected a comma-separated list of counts >= 1");
    out.push_back(t);
    pos = comma + 1;
  }
  return out;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(a + ": missing value");
      return argv[++i];
    };
    if (a == "--set")
      o.overrides.push_back(value());
    else if (a == "--time-set")
      o.time_overrides.push_back(value());
    else if (a == "--until")
      o.until = std::atof(value().c_str());
    else if (a == "--state")
      o.state = value();
    else if (a == "--label")
      o.label = value();
    else if (a == "--steps")
      o.steps = std::atoi(value().c_str());
    else if (a == "--warmup")
      o.warmup = std::atoi(value().c_str());
    else if (a == "--threads")
      o.threads = parse_threads(value());
    else if (a == "--export-meshes")
      o.export_meshes = value();
    else if (a == "--no-triangle-cache")
      o.triangle_cache = false;
    else if (a == "--scalar-contacts")
      o.batched_contacts = false;
    else if (a == "--dump-positions")
      o.dump_positions = value();
    else if (a.rfind("--", 0) == 0)
      usage("unknown option " + a);
    else if (o.case_file.empty())
      o.case_file = a;
    else
      usage("more than one case file");
  }
  if (o.case_file.empty() || o.state.empty()) usage("CASE and --state are required");
  if (o.steps < 1 || o.warmup < 0) usage("--steps must be >= 1 and --warmup >= 0");
  return o;
}

// FNV-1a over the positions in id order: equal runs print equal sums.
std::uint64_t position_checksum(const core::Simulation& sim) {
  const auto& p = sim.particles();
  std::vector<std::size_t> by_id(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) by_id[p.id[i]] = i;
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t i : by_id) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(p.position[i].data());
    for (std::size_t k = 0; k < 3 * sizeof(double); ++k) h = (h ^ bytes[k]) * 1099511628211ull;
  }
  return h;
}

// The positions in id order, one "x y z" line each, with every digit a double holds.
void dump_positions(const core::Simulation& sim, const std::string& file) {
  const auto& p = sim.particles();
  std::vector<std::size_t> by_id(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) by_id[p.id[i]] = i;
  std::FILE* out = std::fopen(file.c_str(), "w");
  if (!out) throw std::runtime_error("cannot write " + file);
  for (std::size_t i : by_id)
    std::fprintf(out, "%.17g %.17g %.17g\n", p.position[i].x(), p.position[i].y(),
                 p.position[i].z());
  std::fclose(out);
}

// CPU time of the process (all threads): on a shared machine it shows how much
// of the wall time the run actually had the cores.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double load_average() {
  std::ifstream in("/proc/loadavg");
  double one = -1.0;
  in >> one;
  return one;
}

// The case from t = 0 to `until` with its fills, as wetmix run steps it.
// From `from` when given (it must hold every fill; its contact history starts empty).
bench::BenchState prepare(const casefile::CaseSpec& spec, double until,
                          const bench::BenchState* from) {
  app::RunSetup setup = app::build_run(spec, omp_get_max_threads(), from == nullptr);
  auto& sim = *setup.sim;
  if (from) bench::load_state(*from, sim);
  const auto start = std::chrono::steady_clock::now();
  auto last = start;
  while (sim.time() < until - 0.5 * sim.dt()) {
    if (!from && !setup.fills->done()) setup.fills->insert_due(sim, sim.time(), spec);
    sim.step();
    const auto now = std::chrono::steady_clock::now();
    if (now - last > std::chrono::seconds(30)) {
      std::fprintf(stderr, "prepare: t = %.4f / %.4f s, %zu particles, %zu contacts\n", sim.time(),
                   until, sim.particles().size(), sim.contact_count());
      last = now;
    }
  }
  const Eigen::AlignedBox3d box =
      spec.simulation.domain
          ? Eigen::AlignedBox3d(spec.simulation.domain->value.min,
                                spec.simulation.domain->value.max)
          : Eigen::AlignedBox3d(core::Vec3::Constant(-1), core::Vec3::Constant(1));
  return bench::capture_state(sim, box);
}

void export_meshes(const core::Simulation& sim, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  for (const auto& w : sim.walls()) {
    const auto* mesh_wall = dynamic_cast<const core::MeshWall*>(w.get());
    if (!mesh_wall) continue;
    geometry::TriangleMesh mesh = mesh_wall->scene().mesh();
    for (auto& v : mesh.vertices) v = mesh_wall->pose().apply(v);
    geometry::write_stl_ascii(mesh, dir / (w->name() + ".stl"));
  }
}

void time_steps(const Options& o, const casefile::CaseSpec& spec, const bench::BenchState& state,
                int threads) {
  app::RunSetup setup = app::build_run(spec, threads, false);
  auto& sim = *setup.sim;
  bench::load_state(state, sim);
  sim.set_batched_contacts(o.batched_contacts);
  if (!o.export_meshes.empty()) export_meshes(sim, o.export_meshes);
  for (const auto& w : sim.walls())
    if (auto* mesh_wall = dynamic_cast<core::MeshWall*>(w.get()))
      mesh_wall->use_triangle_cache(o.triangle_cache);
  sim.run(static_cast<std::uint64_t>(o.warmup));
  const double load = load_average();
  const auto rebuilds = sim.rebuild_count();
  const double cpu0 = cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  sim.run(static_cast<std::uint64_t>(o.steps));
  const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - t0;
  const double cpu = cpu_seconds() - cpu0;
  const double n = static_cast<double>(sim.particles().size());
  std::printf(
      "bench=%s case=%s particles=%zu threads=%d dt=%.6g t0=%.4g steps=%d pairs=%zu contacts=%zu "
      "rebuilds=%llu load=%.2f wall_s=%.3f cpu_s=%.3f particle_steps_per_s=%.3e "
      "checksum=%016llx\n",
      o.label.c_str(), o.case_file.c_str(), sim.particles().size(), threads, sim.dt(), state.time,
      o.steps, sim.pair_count(), sim.contact_count(),
      static_cast<unsigned long long>(sim.rebuild_count() - rebuilds), load, wall.count(), cpu,
      n * o.steps / wall.count(), static_cast<unsigned long long>(position_checksum(sim)));
  std::fflush(stdout);
  if (!o.dump_positions.empty())
    dump_positions(sim, o.dump_positions + "." + std::to_string(threads));
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  try {
    const bool exists = std::filesystem::exists(o.state);
    if (!exists && o.until < 0.0)
      usage(o.state.string() + " does not exist and --until is not given");
    // A state earlier than --until is advanced to it (and rewritten).
    std::optional<bench::BenchState> earlier;
    if (exists) earlier = bench::read_state(o.state);
    if (!exists || earlier->time < o.until - 1e-9) {
      const auto prep = casefile::load_case(o.case_file, o.overrides, app::effect_schema());
      bench::write_state(prepare(prep, o.until, earlier ? &*earlier : nullptr), o.state);
    }
    std::vector<std::string> all = o.overrides;
    all.insert(all.end(), o.time_overrides.begin(), o.time_overrides.end());
    const casefile::CaseSpec spec = casefile::load_case(o.case_file, all, app::effect_schema());
    const bench::BenchState state = bench::read_state(o.state);
    for (int t : o.threads) time_steps(o, spec, state, t);
  } catch (const casefile::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wetmix_bench_case: %s\n", e.what());
    return 1;
  }
  return 0;
}
