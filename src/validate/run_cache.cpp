#include "validate/run_cache.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <set>

#include "case/case_spec.hpp"
#include "validate/subprocess.hpp"

namespace wetmix::validate {

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t hash) {
  constexpr std::uint64_t kPrime = 1099511628211ull;  // FNV-1a 64-bit prime
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= kPrime;
  }
  return hash;
}

std::uint64_t file_hash(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw casefile::InputError(file.string(), 0, "", "cannot read the file");
  std::uint64_t hash = kFnvOffset;
  std::string buffer(1 << 16, '\0');
  while (in.read(buffer.data(), static_cast<std::streamsize>(buffer.size())) || in.gcount() > 0)
    hash = fnv1a64(std::string_view(buffer.data(), static_cast<std::size_t>(in.gcount())), hash);
  return hash;
}

std::string hex16(std::uint64_t value) {
  return fmt::format("{:016x}", value);
}

std::filesystem::path find_wetmix() {
  if (const char* env = std::getenv("WETMIX_EXE"); env && *env) {
    if (::access(env, X_OK) != 0)
      throw casefile::InputError(env, 0, "WETMIX_EXE", "not an executable file");
    return env;
  }
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec && self.filename() == "wetmix") return self;
  auto on_path = find_on_path("wetmix");
  if (on_path.empty())
    throw casefile::InputError("wetmix", 0, "WETMIX_EXE",
                               "no wetmix executable: set WETMIX_EXE or put wetmix on PATH");
  return on_path;
}

std::string cache_key(const RunInputs& inputs) {
  std::uint64_t hash = file_hash(inputs.case_file);
  // The spec after the overrides names the mesh and particle files this run reads.
  const casefile::CaseSpec spec = casefile::load_case(inputs.case_file, inputs.overrides);
  // The resolved text: a case that extends another changes with its base.
  hash = fnv1a64(spec.case_text, hash);
  for (const auto& body : spec.bodies) hash = fnv1a64(hex16(file_hash(body.mesh.value)), hash);
  std::set<std::filesystem::path> particle_files;  // many particles share one CSV
  for (const auto& particle : spec.particles)
    if (!particle.file.empty()) particle_files.insert(particle.file);
  for (const auto& file : particle_files) hash = fnv1a64(hex16(file_hash(file)), hash);
  for (const auto& o : inputs.overrides) hash = fnv1a64(o + '\n', hash);
  return hex16(fnv1a64(inputs.executable_hash, hash));
}

}  // namespace wetmix::validate
