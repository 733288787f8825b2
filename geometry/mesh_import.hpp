// Mesh files through assimp (STL ASCII/binary, OBJ, PLY and every other
// format assimp reads), scaled to metres, transformed, welded and cleaned.
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "geometry/mesh.hpp"

namespace wetmix::geometry {

struct ImportOptions {
  std::string unit = "m";  // length unit of the file: m, mm, cm or in
  // Applied after the unit scaling, in metres: x = transform * (scale * x_file).
  Eigen::Affine3d transform = Eigen::Affine3d::Identity();
};

// Metres per unit; throws MeshError(file, ...) naming the unit if unknown.
double metres_per_unit(const std::string& unit, const std::string& file);

// Throws MeshError for a missing or unreadable file, a file without triangles
// and non-finite coordinates. Warnings (dropped triangles) go to `warnings`
// when it is not null.
TriangleMesh load_mesh(const std::filesystem::path& path, const ImportOptions& options = {},
                       std::vector<std::string>* warnings = nullptr);

}  // namespace wetmix::geometry
