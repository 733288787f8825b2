#pragma once
// Readers of the case file's top-level sections (internal to the case library). They run in
// the order declared here: later sections refer to names read by earlier ones.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "case/case_spec.hpp"
#include "case/table_reader.hpp"

namespace wetmix::casefile {

void read_simulation(TableReader& root, CaseSpec& spec);
void read_materials(TableReader& root, CaseSpec& spec);
void read_interactions(TableReader& root, CaseSpec& spec);
void read_model(TableReader& root, CaseSpec& spec);
void read_walls(TableReader& root, CaseSpec& spec);
void read_bodies(TableReader& root, CaseSpec& spec);
void read_fills(TableReader& root, CaseSpec& spec);
void read_particles(TableReader& root, CaseSpec& spec);
void read_output(TableReader& root, CaseSpec& spec);
void read_render(TableReader& root, CaseSpec& spec);
void read_analyses(TableReader& root, CaseSpec& spec);
// Duplicate names, missing interaction pairs and the defaults derived from other sections.
void cross_check(TableReader& root, CaseSpec& spec);

// A `name` usable in a --set path: non-empty, without '.', '=', '[', ']' or white space.
Sourced<std::string> read_name(TableReader& entry, std::optional<std::string> fallback = {});
// Index of the material named by `key` of `entry`; an error naming the known ones otherwise.
int resolve_material(TableReader& entry, const CaseSpec& spec, std::string_view key,
                     const std::string& material);

// FNV-1a 64-bit hash (Fowler, Noll, Vo; IETF draft-eastlake-fnv), for the fingerprint.
std::uint64_t fnv1a64(std::string_view bytes) noexcept;
std::string hex16(std::uint64_t hash);
// The hash of a file's bytes as 16 hex digits.
std::string file_hash(const std::filesystem::path& file);

}  // namespace wetmix::casefile
