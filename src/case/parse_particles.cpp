// [[particles]]: explicit particles, inline or from a CSV file
// (columns material,diameter,x,y,z[,vx,vy,vz,wx,wy,wz]).
#include <fmt/format.h>

#include <charconv>
#include <fstream>
#include <optional>

#include "case/sections.hpp"

namespace wetmix::casefile {
namespace {

std::string trim(std::string_view s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string_view::npos) return {};
  const auto end = s.find_last_not_of(" \t\r");
  return std::string(s.substr(begin, end - begin + 1));
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t begin = 0;
  while (true) {
    const auto comma = line.find(',', begin);
    fields.push_back(trim(std::string_view(line).substr(begin, comma - begin)));
    if (comma == std::string::npos) return fields;
    begin = comma + 1;
  }
}

// Why a particle may not start at `x`: outside the domain (leaving it ends the run) or behind a
// wall (a wall is an infinite plane whose normal points to the particles' side).
std::optional<std::string> position_fault(const CaseSpec& spec, const Vec3& x) {
  const std::string where = fmt::format("[{}, {}, {}]", x.x(), x.y(), x.z());
  if (spec.simulation.domain) {
    const Box& box = spec.simulation.domain->value;
    if (!((x.array() >= box.min.array()).all() && (x.array() <= box.max.array()).all())) {
      return where + " is outside simulation.domain";
    }
  }
  for (const WallSpec& w : spec.walls) {
    if ((x - w.point.value).dot(w.normal.value) <= 0.0) {
      return fmt::format("{} is behind wall {}", where, w.name.value);
    }
  }
  return std::nullopt;
}

class CsvParticleReader {
 public:
  CsvParticleReader(const std::filesystem::path& file, const CaseSpec& spec)
      : file_(file), spec_(spec) {}

  void read_into(std::vector<ParticleSpec>& out) const {
    std::ifstream in(file_);
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
      const std::string content = trim(line);
      if (content.empty() || content.front() == '#') continue;
      const std::vector<std::string> fields = split_csv_line(content);
      if (fields.front() == "material") continue;  // header row
      out.push_back(parse_row(fields, number));
    }
  }

 private:
  [[noreturn]] void fail(int line, const std::string& column, const std::string& message) const {
    throw InputError(file_.string(), line, column, message);
  }

  double number(const std::string& field, int line, const char* column) const {
    double x = 0.0;
    const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), x);
    if (ec != std::errc() || end != field.data() + field.size() || !std::isfinite(x)) {
      fail(line, column, fmt::format("expected a number, got \"{}\"", field));
    }
    return x;
  }

  ParticleSpec parse_row(const std::vector<std::string>& f, int line) const {
    static const char* const kColumns[] = {"material", "diameter", "x",  "y",  "z", "vx",
                                           "vy",       "vz",       "wx", "wy", "wz"};
    if (f.size() != 5 && f.size() != 11) {
      fail(line, "row",
           fmt::format("expected 5 or 11 columns ({}), got {}",
                       "material,diameter,x,y,z[,vx,vy,vz,wx,wy,wz]", f.size()));
    }
    ParticleSpec p;
    p.line = line;
    p.file = file_;
    p.material = f[0];
    p.material_index = spec_.material_index(p.material);
    if (p.material_index < 0) fail(line, "material", fmt::format("unknown material \"{}\"", f[0]));
    p.diameter = number(f[1], line, kColumns[1]);
    if (!(p.diameter > 0.0)) fail(line, "diameter", fmt::format("must be > 0 (got {})", f[1]));
    std::array<double, 11> v{};
    for (std::size_t i = 2; i < f.size(); ++i) v[i] = number(f[i], line, kColumns[i]);
    p.position = Vec3(v[2], v[3], v[4]);
    p.velocity = Vec3(v[5], v[6], v[7]);
    p.angular_velocity = Vec3(v[8], v[9], v[10]);
    if (auto fault = position_fault(spec_, p.position)) fail(line, "position", *fault);
    return p;
  }

  std::filesystem::path file_;
  const CaseSpec& spec_;
};

void read_particle_file(TableReader& entry, CaseSpec& spec) {
  const Sourced<std::string> name = entry.text("file");
  const std::filesystem::path path = entry.context().dir / name.value;
  if (!std::filesystem::is_regular_file(path)) {
    entry.fail("file", fmt::format("particle file not found: {}", path.string()));
  }
  entry.normal().insert_or_assign("file_content_fnv1a", file_hash(path));
  entry.reject_unknown();
  CsvParticleReader(path, spec).read_into(spec.particles);
}

ParticleSpec read_particle(TableReader& entry, const CaseSpec& spec) {
  ParticleSpec p;
  p.line = entry.line();
  p.material = entry.text("material").value;
  p.material_index = resolve_material(entry, spec, "material", p.material);
  p.diameter = entry.number("diameter", positive()).value;
  p.position = entry.vec3("position").value;
  if (auto fault = position_fault(spec, p.position)) entry.fail("position", *fault);
  p.velocity = entry.vec3("velocity", Vec3::Zero()).value;
  p.angular_velocity = entry.vec3("angular_velocity", Vec3::Zero()).value;
  entry.reject_unknown();
  return p;
}

}  // namespace

void read_particles(TableReader& root, CaseSpec& spec) {
  for (TableReader& entry : root.entries("particles")) {
    if (entry.has("file")) {
      read_particle_file(entry, spec);
    } else {
      spec.particles.push_back(read_particle(entry, spec));
    }
  }
}

}  // namespace wetmix::casefile
