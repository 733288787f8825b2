#pragma once
// The run cache of a study: a key per run from everything that decides its result.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace wetmix::validate {

// FNV-1a, 64 bit (Fowler, Noll, Vo; IETF draft-eastlake-fnv), continued from `hash`.
inline constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t hash = kFnvOffset);
// The hash of a file's bytes; throws casefile::InputError when it cannot be read.
std::uint64_t file_hash(const std::filesystem::path& file);
std::string hex16(std::uint64_t value);

// The wetmix executable for subprocesses: $WETMIX_EXE, else this program when it is wetmix
// (/proc/self/exe), else `wetmix` on PATH. Throws casefile::InputError when none exists.
std::filesystem::path find_wetmix();

// The inputs of one run. The key hashes the case file text and the resolved case (a base it
// extends included), the contents of the mesh and particle files it uses (after the
// overrides), the overrides in order and the executable's content hash, so any change to one
// of them gives a new key.
struct RunInputs {
  std::filesystem::path case_file;
  std::vector<std::string> overrides;  // PATH=VALUE, in the order they are applied
  std::string executable_hash;         // hex16(file_hash(wetmix)), computed once per compare
};
std::string cache_key(const RunInputs& inputs);

}  // namespace wetmix::validate
