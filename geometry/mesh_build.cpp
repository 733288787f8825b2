// make_mesh: validation, vertex welding, removal of degenerate and duplicate
// triangles. Adjacency is built in mesh_topology.cpp.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "geometry/errors.hpp"
#include "geometry/mesh.hpp"
#include "geometry/mesh_topology.hpp"

namespace wetmix::geometry {
namespace {

// A triangle whose height is below this fraction of its longest edge has no
// usable normal (needle or cap); it is dropped like a zero-area one.
constexpr double kDegenerateRelativeHeight = 1e-10;

void check_input(const std::vector<Eigen::Vector3d>& vertices,
                 const std::vector<Triangle>& triangles, const std::string& source) {
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    if (!vertices[i].allFinite()) {
      throw MeshError(source, "vertex " + std::to_string(i) + " has a non-finite coordinate");
    }
  }
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (uint32_t v : triangles[t]) {
      if (v >= vertices.size()) {
        throw MeshError(source, "triangle " + std::to_string(t) + " uses vertex " +
                                    std::to_string(v) + " of " + std::to_string(vertices.size()));
      }
    }
  }
}

struct CellKey {
  int64_t x, y, z;
  bool operator==(const CellKey&) const = default;
};
struct CellHash {
  std::size_t operator()(const CellKey& k) const {
    // Teschner et al. (2003), "Optimized spatial hashing for collision
    // detection", eq. 1; unsigned so the products wrap instead of overflowing.
    return static_cast<std::size_t>(static_cast<uint64_t>(k.x) * 73856093u ^
                                    static_cast<uint64_t>(k.y) * 19349663u ^
                                    static_cast<uint64_t>(k.z) * 83492791u);
  }
};

// Uniform grid of welding cells. Keys are taken relative to the lower corner
// of the bounding box, so they stay below diagonal / cell = 1e7 whatever the
// coordinates.
class WeldGrid {
 public:
  WeldGrid(const std::vector<Eigen::Vector3d>& vertices, double tolerance)
      : vertices_(vertices), tolerance_(tolerance), cell_(tolerance > 0 ? tolerance : 1.0) {
    for (const auto& p : vertices) box_.extend(p);
    cells_.reserve(vertices.size());
  }

  // The first earlier vertex within the tolerance of vertex i, or i itself
  // (which then becomes a representative).
  uint32_t representative_of(uint32_t i) {
    const CellKey k = key_of(vertices_[i]);
    for (int64_t dx = -1; dx <= 1; ++dx) {
      for (int64_t dy = -1; dy <= 1; ++dy) {
        for (int64_t dz = -1; dz <= 1; ++dz) {
          const uint32_t found = find_in(CellKey{k.x + dx, k.y + dy, k.z + dz}, vertices_[i]);
          if (found != UINT32_MAX) return found;
        }
      }
    }
    cells_[k].push_back(i);
    return i;
  }

 private:
  CellKey key_of(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d q = (p - box_.min()) / cell_;
    return CellKey{static_cast<int64_t>(q.x()), static_cast<int64_t>(q.y()),
                   static_cast<int64_t>(q.z())};
  }
  uint32_t find_in(const CellKey& key, const Eigen::Vector3d& p) const {
    const auto it = cells_.find(key);
    if (it == cells_.end()) return UINT32_MAX;
    for (uint32_t j : it->second) {
      if ((vertices_[j] - p).norm() <= tolerance_) return j;
    }
    return UINT32_MAX;
  }

  const std::vector<Eigen::Vector3d>& vertices_;
  double tolerance_, cell_;
  Eigen::AlignedBox3d box_;
  std::unordered_map<CellKey, std::vector<uint32_t>, CellHash> cells_;
};

// Maps every vertex to the first earlier vertex within `tolerance` (or itself).
std::vector<uint32_t> weld_map(const std::vector<Eigen::Vector3d>& vertices, double tolerance) {
  WeldGrid grid(vertices, tolerance);
  std::vector<uint32_t> representative(vertices.size());
  for (uint32_t i = 0; i < vertices.size(); ++i) representative[i] = grid.representative_of(i);
  return representative;
}

bool is_degenerate(const std::vector<Eigen::Vector3d>& v, const Triangle& t) {
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return true;
  const Eigen::Vector3d ab = v[t[1]] - v[t[0]], bc = v[t[2]] - v[t[1]], ca = v[t[0]] - v[t[2]];
  const double longest = std::max({ab.norm(), bc.norm(), ca.norm()});
  // height over the longest edge = 2 area / longest^2
  return ab.cross(-ca).norm() <= kDegenerateRelativeHeight * longest * longest;
}

void warn(std::vector<std::string>* warnings, const std::string& source, std::size_t count,
          std::size_t first, const char* what) {
  if (warnings == nullptr || count == 0) return;
  warnings->push_back(source + ": dropped " + std::to_string(count) + " " + what +
                      " triangle(s), first is input triangle " + std::to_string(first));
}

// Removes degenerate, then duplicate (same three vertices, any order or orientation) triangles.
std::vector<Triangle> clean_triangles(const std::vector<Eigen::Vector3d>& vertices,
                                      const std::vector<Triangle>& input,
                                      std::vector<std::string>* warnings,
                                      const std::string& source) {
  std::vector<Triangle> kept;
  kept.reserve(input.size());
  std::vector<std::pair<Triangle, std::size_t>> sorted;  // sorted corners, input index
  std::size_t degenerate = 0, first_degenerate = 0;
  for (std::size_t t = 0; t < input.size(); ++t) {
    if (is_degenerate(vertices, input[t])) {
      if (degenerate++ == 0) first_degenerate = t;
      continue;
    }
    Triangle s = input[t];
    std::sort(s.begin(), s.end());
    sorted.emplace_back(s, t);
  }
  std::sort(sorted.begin(), sorted.end());
  std::vector<bool> dropped(input.size(), true);
  for (const auto& entry : sorted) dropped[entry.second] = false;
  std::size_t duplicates = 0, first_duplicate = input.size();
  for (std::size_t i = 1; i < sorted.size(); ++i) {
    if (sorted[i].first == sorted[i - 1].first) {
      dropped[sorted[i].second] = true;
      ++duplicates;
      first_duplicate = std::min(first_duplicate, sorted[i].second);
    }
  }
  for (std::size_t t = 0; t < input.size(); ++t) {
    if (!dropped[t]) kept.push_back(input[t]);
  }
  warn(warnings, source, degenerate, first_degenerate, "degenerate");
  warn(warnings, source, duplicates, first_duplicate, "duplicate");
  return kept;
}

double bounding_diagonal(const std::vector<Eigen::Vector3d>& vertices) {
  Eigen::AlignedBox3d box;
  for (const auto& p : vertices) box.extend(p);
  return vertices.empty() ? 0.0 : box.diagonal().norm();
}

}  // namespace

TriangleMesh make_mesh(std::vector<Eigen::Vector3d> vertices, std::vector<Triangle> triangles,
                       std::vector<std::string>* warnings, std::string source) {
  check_input(vertices, triangles, source);
  const std::vector<uint32_t> rep =
      weld_map(vertices, kWeldRelativeTolerance * bounding_diagonal(vertices));
  for (Triangle& t : triangles) {
    for (uint32_t& v : t) v = rep[v];
  }
  std::vector<Triangle> kept = clean_triangles(vertices, triangles, warnings, source);
  if (kept.empty()) throw MeshError(source, "mesh has no non-degenerate triangle");

  // Renumber vertices in order of first use, so the result depends only on the
  // triangle order and not on how a file format stores its vertex list.
  constexpr uint32_t kUnused = UINT32_MAX;
  std::vector<uint32_t> new_id(vertices.size(), kUnused);
  TriangleMesh mesh;
  mesh.source = std::move(source);
  for (Triangle& t : kept) {
    for (uint32_t& v : t) {
      if (new_id[v] == kUnused) {
        new_id[v] = static_cast<uint32_t>(mesh.vertices.size());
        mesh.vertices.push_back(vertices[v]);
      }
      v = new_id[v];
    }
  }
  mesh.triangles = std::move(kept);
  build_topology(mesh);
  return mesh;
}

}  // namespace wetmix::geometry
