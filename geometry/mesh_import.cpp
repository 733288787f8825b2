#include "geometry/mesh_import.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>

#include "geometry/errors.hpp"

namespace wetmix::geometry {
namespace {

// Appends the triangles of every assimp mesh; points and lines are skipped
// (SortByPType separates them out, Triangulate splits polygons).
void append_meshes(const aiScene& scene, const std::string& file, const Eigen::Affine3d& to_metres,
                   std::vector<Eigen::Vector3d>& vertices, std::vector<Triangle>& triangles) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[m];
    const auto offset = static_cast<uint32_t>(vertices.size());
    for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
      const aiVector3D& v = mesh.mVertices[i];
      const Eigen::Vector3d file_point(v.x, v.y, v.z);
      if (!file_point.allFinite()) {
        throw MeshError(file, "mesh " + std::to_string(m) + " vertex " + std::to_string(i) +
                                  " has a non-finite coordinate");
      }
      vertices.push_back(to_metres * file_point);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;
      triangles.push_back(
          {offset + face.mIndices[0], offset + face.mIndices[1], offset + face.mIndices[2]});
    }
  }
}

}  // namespace

double metres_per_unit(const std::string& unit, const std::string& file) {
  if (unit == "m") return 1.0;
  if (unit == "cm") return 1e-2;
  if (unit == "mm") return 1e-3;
  if (unit == "in") return 0.0254;  // international inch (1959), exact
  throw MeshError(file, "unit '" + unit + "' is not one of m, cm, mm, in");
}

TriangleMesh load_mesh(const std::filesystem::path& path, const ImportOptions& options,
                       std::vector<std::string>* warnings) {
  const std::string file = path.string();
  const double scale = metres_per_unit(options.unit, file);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw MeshError(file, "no such file");
  Assimp::Importer importer;
  // No vertex joining or cleaning by assimp: make_mesh does both with its own
  // tolerance, the same for every format.
  const aiScene* scene = importer.ReadFile(
      file, aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_PreTransformVertices);
  if (scene == nullptr) {
    std::string reason = importer.GetErrorString();
    std::replace(reason.begin(), reason.end(), '\n', ' ');  // messages are one line
    throw MeshError(file, "cannot read mesh: " + reason);
  }
  const Eigen::Affine3d to_metres = options.transform * Eigen::Scaling(scale);
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Triangle> triangles;
  append_meshes(*scene, file, to_metres, vertices, triangles);
  if (triangles.empty()) throw MeshError(file, "file contains no triangles");
  if (options.transform.linear().determinant() < 0.0) {
    // A mirroring transform would turn outward normals inward; keep them outward.
    for (Triangle& t : triangles) std::swap(t[1], t[2]);
  }
  return make_mesh(std::move(vertices), std::move(triangles), warnings, file);
}

}  // namespace wetmix::geometry
