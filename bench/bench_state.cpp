#include "bench_state.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace wetmix::bench {
namespace {

std::string fmt_double(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

[[noreturn]] void bad(const std::filesystem::path& path, int line, const std::string& what) {
  throw std::runtime_error(path.string() + ":" + std::to_string(line) + ": " + what);
}

// The next non-empty line; false at the end of the file.
bool next_line(std::istream& in, std::string& line, int& number) {
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") != std::string::npos) return true;
  }
  return false;
}

}  // namespace

BenchState capture_state(const core::Simulation& sim, const Eigen::AlignedBox3d& box) {
  const auto& p = sim.particles();
  std::vector<std::size_t> by_id(p.size());
  std::iota(by_id.begin(), by_id.end(), 0);
  std::sort(by_id.begin(), by_id.end(), [&](auto a, auto b) { return p.id[a] < p.id[b]; });
  BenchState s;
  s.time = sim.time();
  s.steps = sim.step_count();
  s.types = static_cast<int>(sim.materials().size());
  s.box = box;
  for (std::size_t i : by_id) {
    s.position.push_back(p.position[i]);
    s.velocity.push_back(p.velocity[i]);
    s.omega.push_back(p.omega[i]);
    s.radius.push_back(p.radius[i]);
    // m = ρ 4/3 π R³ (particles.hpp).
    s.density.push_back(p.mass[i] / (4.0 / 3.0 * std::numbers::pi * std::pow(p.radius[i], 3)));
    s.material.push_back(p.material[i]);
  }
  return s;
}

void write_state(const BenchState& s, const std::filesystem::path& path) {
  const auto tmp = std::filesystem::path(path.string() + ".tmp");
  // A fresh build has no bench_states/ yet: make it rather than lose the run's state.
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  {
    std::ofstream out(tmp);
    char line[512];
    out << "wetmix bench state: time " << fmt_double(s.time) << " steps " << s.steps << "\n\n";
    out << s.position.size() << " atoms\n" << s.types << " atom types\n\n";
    for (int d = 0; d < 3; ++d)
      out << fmt_double(s.box.min()[d]) << " " << fmt_double(s.box.max()[d]) << " "
          << "xyz"[d] << "lo "
          << "xyz"[d] << "hi\n";
    out << "\nAtoms\n\n";
    for (std::size_t i = 0; i < s.position.size(); ++i) {
      const auto& x = s.position[i];
      std::snprintf(line, sizeof line, "%zu %d %.17g %.17g %.17g %.17g %.17g\n", i + 1,
                    s.material[i] + 1, 2.0 * s.radius[i], s.density[i], x.x(), x.y(), x.z());
      out << line;
    }
    out << "\nVelocities\n\n";
    for (std::size_t i = 0; i < s.position.size(); ++i) {
      const auto &v = s.velocity[i], &w = s.omega[i];
      std::snprintf(line, sizeof line, "%zu %.17g %.17g %.17g %.17g %.17g %.17g\n", i + 1, v.x(),
                    v.y(), v.z(), w.x(), w.y(), w.z());
      out << line;
    }
    if (!out) throw std::runtime_error(tmp.string() + ": cannot write");
  }
  std::filesystem::rename(tmp, path);
}

BenchState read_state(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open");
  BenchState s;
  std::string line, word;
  int number = 0;
  unsigned long long steps = 0;
  if (!next_line(in, line, number) ||
      std::sscanf(line.c_str(), "wetmix bench state: time %lf steps %llu", &s.time, &steps) != 2)
    bad(path, number, "first line is not 'wetmix bench state: time T steps N'");
  s.steps = steps;
  std::size_t atoms = 0;
  if (!next_line(in, line, number) || std::sscanf(line.c_str(), "%zu atoms", &atoms) != 1)
    bad(path, number, "expected 'N atoms'");
  if (!next_line(in, line, number) || std::sscanf(line.c_str(), "%d atom types", &s.types) != 1)
    bad(path, number, "expected 'N atom types'");
  Eigen::Vector3d lo, hi;
  for (int d = 0; d < 3; ++d)
    if (!next_line(in, line, number) || std::sscanf(line.c_str(), "%lf %lf", &lo[d], &hi[d]) != 2)
      bad(path, number, "expected 'lo hi' of the box");
  s.box = Eigen::AlignedBox3d(lo, hi);
  if (!next_line(in, line, number) || line.rfind("Atoms", 0) != 0)
    bad(path, number, "expected Atoms");
  s.position.resize(atoms);
  s.velocity.resize(atoms);
  s.omega.resize(atoms);
  s.radius.resize(atoms);
  s.density.resize(atoms);
  s.material.resize(atoms);
  for (std::size_t k = 0; k < atoms; ++k) {
    std::size_t id = 0;
    int type = 0;
    double d = 0, rho = 0, x = 0, y = 0, z = 0;
    if (!next_line(in, line, number) ||
        std::sscanf(line.c_str(), "%zu %d %lf %lf %lf %lf %lf", &id, &type, &d, &rho, &x, &y, &z) !=
            7 ||
        id < 1 || id > atoms || type < 1 || type > s.types)
      bad(path, number, "expected 'id type diameter density x y z'");
    s.material[id - 1] = type - 1;
    s.radius[id - 1] = 0.5 * d;
    s.density[id - 1] = rho;
    s.position[id - 1] = core::Vec3(x, y, z);
  }
  if (!next_line(in, line, number) || line.rfind("Velocities", 0) != 0)
    bad(path, number, "expected Velocities");
  for (std::size_t k = 0; k < atoms; ++k) {
    std::size_t id = 0;
    double v[6];
    if (!next_line(in, line, number) ||
        std::sscanf(line.c_str(), "%zu %lf %lf %lf %lf %lf %lf", &id, v, v + 1, v + 2, v + 3, v + 4,
                    v + 5) != 7 ||
        id < 1 || id > atoms)
      bad(path, number, "expected 'id vx vy vz wx wy wz'");
    s.velocity[id - 1] = core::Vec3(v[0], v[1], v[2]);
    s.omega[id - 1] = core::Vec3(v[3], v[4], v[5]);
  }
  return s;
}

void load_state(const BenchState& s, core::Simulation& sim) {
  for (std::size_t i = 0; i < s.position.size(); ++i)
    sim.add_particle(s.position[i], s.radius[i], s.material[i], s.velocity[i], s.omega[i]);
  sim.resume_at(s.time, s.steps);
}

}  // namespace wetmix::bench
