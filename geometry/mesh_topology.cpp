// Adjacency of a welded mesh and the closed / manifold / orientation predicates.
#include "geometry/mesh_topology.hpp"

#include <algorithm>
#include <numeric>
#include <tuple>

namespace wetmix::geometry {
namespace {

IncidenceLists make_incidence(std::size_t entries,
                              const std::vector<std::pair<uint32_t, uint32_t>>& pairs) {
  IncidenceLists lists;
  lists.offsets.assign(entries + 1, 0);
  for (const auto& [entry, id] : pairs) ++lists.offsets[entry + 1];
  std::partial_sum(lists.offsets.begin(), lists.offsets.end(), lists.offsets.begin());
  lists.ids.resize(pairs.size());
  std::vector<uint32_t> fill(lists.offsets.begin(), lists.offsets.end() - 1);
  for (const auto& [entry, id] : pairs) lists.ids[fill[entry]++] = id;
  return lists;
}

void build_edges(TriangleMesh& mesh) {
  // (smaller vertex, larger vertex, triangle, corner) for every triangle side
  std::vector<std::tuple<uint32_t, uint32_t, uint32_t, uint32_t>> sides;
  sides.reserve(3 * mesh.triangles.size());
  for (uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    for (uint32_t k = 0; k < 3; ++k) {
      const uint32_t a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
      sides.emplace_back(std::min(a, b), std::max(a, b), t, k);
    }
  }
  std::sort(sides.begin(), sides.end());
  mesh.edges.clear();
  mesh.triangle_edges.assign(mesh.triangles.size(), {0, 0, 0});
  std::vector<std::pair<uint32_t, uint32_t>> edge_triangle;
  for (std::size_t i = 0; i < sides.size(); ++i) {
    const auto& [a, b, t, k] = sides[i];
    if (i == 0 || a != std::get<0>(sides[i - 1]) || b != std::get<1>(sides[i - 1])) {
      mesh.edges.push_back({a, b});
    }
    const uint32_t e = static_cast<uint32_t>(mesh.edges.size() - 1);
    mesh.triangle_edges[t][k] = e;
    edge_triangle.emplace_back(e, t);
  }
  mesh.edge_triangles = make_incidence(mesh.edges.size(), edge_triangle);
}

// True when the triangles around vertex v are connected through edges at v.
bool is_single_fan(const TriangleMesh& mesh, uint32_t v) {
  const uint32_t* first = mesh.vertex_triangles.begin(v);
  const std::size_t n = mesh.vertex_triangles.count(v);
  std::vector<bool> reached(n, false);
  std::vector<std::size_t> stack{0};
  reached[0] = true;
  std::size_t reached_count = 1;
  while (!stack.empty()) {
    const uint32_t t = first[stack.back()];
    stack.pop_back();
    for (uint32_t e : mesh.triangle_edges[t]) {
      if (mesh.edges[e][0] != v && mesh.edges[e][1] != v) continue;
      for (const uint32_t* u = mesh.edge_triangles.begin(e); u != mesh.edge_triangles.end(e); ++u) {
        const std::size_t j = static_cast<std::size_t>(std::find(first, first + n, *u) - first);
        if (!reached[j]) {
          reached[j] = true;
          ++reached_count;
          stack.push_back(j);
        }
      }
    }
  }
  return reached_count == n;
}

}  // namespace

int direction_along(const Triangle& t, uint32_t a, uint32_t b) {
  for (int k = 0; k < 3; ++k) {
    if (t[k] == a && t[(k + 1) % 3] == b) return 1;
    if (t[k] == b && t[(k + 1) % 3] == a) return -1;
  }
  return 0;
}

void build_topology(TriangleMesh& mesh) {
  mesh.face_normals.resize(mesh.triangles.size());
  std::vector<std::pair<uint32_t, uint32_t>> vertex_triangle;
  vertex_triangle.reserve(3 * mesh.triangles.size());
  for (uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& [a, b, c] = mesh.triangles[t];
    const Eigen::Vector3d& p = mesh.vertices[a];
    mesh.face_normals[t] = (mesh.vertices[b] - p).cross(mesh.vertices[c] - p).normalized();
    for (uint32_t v : mesh.triangles[t]) vertex_triangle.emplace_back(v, t);
  }
  mesh.vertex_triangles = make_incidence(mesh.vertices.size(), vertex_triangle);
  build_edges(mesh);
}

bool TriangleMesh::is_manifold() const {
  for (std::size_t e = 0; e < edges.size(); ++e) {
    if (edge_triangles.count(e) > 2) return false;
  }
  for (uint32_t v = 0; v < vertices.size(); ++v) {
    if (!is_single_fan(*this, v)) return false;
  }
  return true;
}

bool TriangleMesh::is_closed() const {
  for (std::size_t e = 0; e < edges.size(); ++e) {
    if (edge_triangles.count(e) != 2) return false;
  }
  return is_manifold();
}

bool TriangleMesh::is_consistently_oriented() const {
  for (std::size_t e = 0; e < edges.size(); ++e) {
    if (edge_triangles.count(e) != 2) continue;
    const uint32_t* t = edge_triangles.begin(e);
    const auto [a, b] = edges[e];
    if (direction_along(triangles[t[0]], a, b) == direction_along(triangles[t[1]], a, b)) {
      return false;
    }
  }
  return true;
}

double TriangleMesh::signed_volume() const {
  // Divergence theorem: V = (1/6) sum over triangles of a . (b x c).
  double six_volume = 0.0;
  for (const auto& [a, b, c] : triangles) {
    six_volume += vertices[a].dot(vertices[b].cross(vertices[c]));
  }
  return six_volume / 6.0;
}

Eigen::AlignedBox3d TriangleMesh::bounds() const {
  Eigen::AlignedBox3d box;
  for (const auto& p : vertices) box.extend(p);
  return box;
}

}  // namespace wetmix::geometry
