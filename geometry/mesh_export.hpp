// Writers for the formats the import round-trip test reads back. Each writes
// to `path.tmp` and renames, so a crash never leaves a half-written file.
#pragma once

#include <filesystem>

#include "geometry/mesh.hpp"

namespace wetmix::geometry {

void write_stl_ascii(const TriangleMesh& mesh, const std::filesystem::path& path);
void write_stl_binary(const TriangleMesh& mesh, const std::filesystem::path& path);
void write_obj(const TriangleMesh& mesh, const std::filesystem::path& path);
void write_ply_ascii(const TriangleMesh& mesh, const std::filesystem::path& path);

}  // namespace wetmix::geometry
