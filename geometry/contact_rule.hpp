// Internal: the one-surface-one-contact rule applied to the closest points of
// the triangles near a sphere centre (docs/geometry.md, "Contact rule").
#pragma once

#include <utility>
#include <vector>

#include "geometry/mesh_scene.hpp"

namespace wetmix::geometry {

// The closest point of one triangle within the search radius.
struct Candidate {
  SurfaceContact contact;
  uint32_t feature_id;  // triangle, edge or vertex id in the mesh, by contact.feature
  uint32_t parent;      // union-find link (index into the candidate list)
  bool alive;
};

struct SurfaceRule {
  const TriangleMesh& mesh;
  const std::vector<uint8_t>& edge_is_smooth;  // per mesh edge
  double cos_flat_angle;
  double tolerance;
};

// Scratch reused between queries of one thread.
struct RuleScratch {
  std::vector<Candidate> candidates;
  std::vector<std::pair<uint32_t, uint32_t>> by_triangle;  // (triangle, candidate index)
  std::vector<uint32_t> order;
};

// Reduces scratch.candidates (one per triangle) to one contact per surface in `out`.
void reduce_to_surface_contacts(const SurfaceRule& rule, RuleScratch& scratch,
                                std::vector<SurfaceContact>& out);

}  // namespace wetmix::geometry
