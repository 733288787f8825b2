// Triangle meshes in double precision, welded and cleaned, with the edge and
// vertex adjacency that the contact rule needs.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace wetmix::geometry {

using Triangle = std::array<uint32_t, 3>;

// Compressed lists: the items of entry i are ids[offsets[i] .. offsets[i+1]).
struct IncidenceLists {
  std::vector<uint32_t> offsets;
  std::vector<uint32_t> ids;
  std::size_t count(std::size_t i) const { return offsets[i + 1] - offsets[i]; }
  const uint32_t* begin(std::size_t i) const { return ids.data() + offsets[i]; }
  const uint32_t* end(std::size_t i) const { return ids.data() + offsets[i + 1]; }
};

// Built by make_mesh (or load_mesh); the adjacency matches vertices/triangles
// only as long as neither is edited afterwards.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Triangle> triangles;
  std::vector<Eigen::Vector3d> face_normals;            // unit, right-hand rule on (v0, v1, v2)
  std::vector<std::array<uint32_t, 2>> edges;           // vertex pairs, smaller id first
  std::vector<std::array<uint32_t, 3>> triangle_edges;  // edge k joins corners k and k+1
  IncidenceLists edge_triangles;                        // triangles sharing each edge
  IncidenceLists vertex_triangles;                      // triangles around each vertex
  std::string source = "<memory>";                      // file path or label for messages

  // Every edge has exactly two triangles and the mesh is manifold.
  bool is_closed() const;
  // Every edge has one or two triangles and the triangles around every vertex
  // form a single fan (connected through edges at that vertex).
  bool is_manifold() const;
  // Every two-triangle edge is traversed in opposite directions by its triangles.
  bool is_consistently_oriented() const;
  // Signed enclosed volume (divergence theorem); > 0 for outward normals.
  double signed_volume() const;
  Eigen::AlignedBox3d bounds() const;
};

// Relative weld tolerance: vertices closer than this times the bounding-box
// diagonal become one. CAD exports store float coordinates (7 digits), so a
// shared corner written twice may differ in its last float digit.
inline constexpr double kWeldRelativeTolerance = 1e-7;

// Welds duplicate vertices, drops degenerate and duplicate triangles (one
// warning line per kind), removes unused vertices, builds normals and
// adjacency. Throws MeshError (file = source) for out-of-range indices,
// non-finite coordinates, or when no triangle is left.
TriangleMesh make_mesh(std::vector<Eigen::Vector3d> vertices, std::vector<Triangle> triangles,
                       std::vector<std::string>* warnings = nullptr,
                       std::string source = "<memory>");

}  // namespace wetmix::geometry
