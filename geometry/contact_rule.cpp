// One surface, one contact. Steps (docs/geometry.md):
//  (c) an edge/vertex candidate is dropped when a triangle at that edge/vertex,
//      or a face the point lies on, has a strictly closer point: the centre is
//      then not in the feature's Voronoi region and the contact is that face's;
//  (b) surviving candidates at the same point (same edge/vertex, or within the
//      tolerance) are one contact;
//  (d) triangles joined through smooth edges form one surface; per surface the
//      deepest candidate is kept, together with any whose normal differs from
//      every kept one by at least the flat angle.
#include "geometry/contact_rule.hpp"

#include <algorithm>

namespace wetmix::geometry {
namespace {

uint32_t find_root(std::vector<Candidate>& c, uint32_t i) {
  while (c[i].parent != i) {
    c[i].parent = c[c[i].parent].parent;  // path halving
    i = c[i].parent;
  }
  return i;
}

void unite(std::vector<Candidate>& c, uint32_t i, uint32_t j) {
  const uint32_t a = find_root(c, i), b = find_root(c, j);
  if (a != b) c[std::max(a, b)].parent = std::min(a, b);
}

// Candidate index of triangle t, or UINT32_MAX when t is not near the centre.
uint32_t candidate_of(const RuleScratch& s, uint32_t t) {
  auto it =
      std::lower_bound(s.by_triangle.begin(), s.by_triangle.end(), std::make_pair(t, uint32_t{0}));
  return (it != s.by_triangle.end() && it->first == t) ? it->second : UINT32_MAX;
}

void index_by_triangle(RuleScratch& s) {
  s.by_triangle.clear();
  for (uint32_t i = 0; i < s.candidates.size(); ++i) {
    s.by_triangle.emplace_back(s.candidates[i].contact.triangle, i);
  }
  std::sort(s.by_triangle.begin(), s.by_triangle.end());
}

bool closer_than(const Candidate& a, const Candidate& b, double tolerance) {
  return a.contact.distance < b.contact.distance - tolerance;
}

// Rule (c) through the adjacency: a triangle at the edge/vertex is closer.
bool hidden_by_neighbour(const SurfaceRule& rule, const RuleScratch& s, const Candidate& cand) {
  const IncidenceLists& around =
      cand.contact.feature == Feature::Edge ? rule.mesh.edge_triangles : rule.mesh.vertex_triangles;
  for (const uint32_t* t = around.begin(cand.feature_id); t != around.end(cand.feature_id); ++t) {
    const uint32_t j = candidate_of(s, *t);
    if (j != UINT32_MAX && closer_than(s.candidates[j], cand, rule.tolerance)) return true;
  }
  return false;
}

// Rule (c) by position, for meshes whose pieces meet without sharing edges
// (T-junctions, separately meshed parts): the point lies on a closer face.
bool hidden_by_face(const SurfaceRule& rule, const RuleScratch& s, const Candidate& cand) {
  for (const Candidate& face : s.candidates) {
    if (face.contact.feature != Feature::Face || !closer_than(face, cand, rule.tolerance)) continue;
    const Triangle& t = rule.mesh.triangles[face.contact.triangle];
    const Eigen::Vector3d& p = cand.contact.point;
    const TrianglePoint on = closest_point_on_triangle(
        p, rule.mesh.vertices[t[0]], rule.mesh.vertices[t[1]], rule.mesh.vertices[t[2]]);
    if ((on.point - p).norm() <= rule.tolerance) return true;
  }
  return false;
}

// Rule (c).
void drop_hidden_features(const SurfaceRule& rule, RuleScratch& s) {
  for (Candidate& cand : s.candidates) {
    if (cand.contact.feature == Feature::Face) continue;
    cand.alive = !hidden_by_neighbour(rule, s, cand) && !hidden_by_face(rule, s, cand);
  }
}

bool same_point(const Candidate& a, const Candidate& b, double tolerance) {
  if (a.contact.feature == b.contact.feature && a.contact.feature != Feature::Face &&
      a.feature_id == b.feature_id) {
    return true;
  }
  return (a.contact.point - b.contact.point).norm() <= tolerance;
}

// Rules (b) and the connectivity part of (d).
void join_surfaces(const SurfaceRule& rule, RuleScratch& s) {
  std::vector<Candidate>& c = s.candidates;
  for (uint32_t i = 0; i < c.size(); ++i) {
    for (uint32_t e : rule.mesh.triangle_edges[c[i].contact.triangle]) {
      if (!rule.edge_is_smooth[e]) continue;
      for (const uint32_t* t = rule.mesh.edge_triangles.begin(e);
           t != rule.mesh.edge_triangles.end(e); ++t) {
        const uint32_t j = candidate_of(s, *t);
        if (j != UINT32_MAX) unite(c, i, j);
      }
    }
  }
  for (uint32_t i = 0; i < c.size(); ++i) {
    if (!c[i].alive) continue;
    for (uint32_t j = i + 1; j < c.size(); ++j) {
      if (c[j].alive && same_point(c[i], c[j], rule.tolerance)) unite(c, i, j);
    }
  }
}

bool absorbed_by(const SurfaceRule& rule, std::vector<Candidate>& c, uint32_t i, uint32_t kept) {
  if (find_root(c, i) != find_root(c, kept)) return false;
  return same_point(c[i], c[kept], rule.tolerance) ||
         c[i].contact.normal.dot(c[kept].contact.normal) > rule.cos_flat_angle;
}

}  // namespace

void reduce_to_surface_contacts(const SurfaceRule& rule, RuleScratch& s,
                                std::vector<SurfaceContact>& out) {
  out.clear();
  // One candidate, the usual grain at a wall: no other candidate can hide it
  // (c), share its point (b) or its surface (d), so it is the contact; the steps
  // below would reach the same answer at ~40 ns.
  if (s.candidates.size() == 1) {
    out.push_back(s.candidates[0].contact);
    return;
  }
  index_by_triangle(s);
  drop_hidden_features(rule, s);
  join_surfaces(rule, s);
  std::vector<Candidate>& c = s.candidates;
  s.order.clear();
  for (uint32_t i = 0; i < c.size(); ++i) {
    if (c[i].alive) s.order.push_back(i);
  }
  // Deepest first; ties by triangle index so the answer is independent of
  // the order Embree visits triangles in.
  std::sort(s.order.begin(), s.order.end(), [&c](uint32_t a, uint32_t b) {
    if (c[a].contact.distance != c[b].contact.distance) {
      return c[a].contact.distance < c[b].contact.distance;
    }
    return c[a].contact.triangle < c[b].contact.triangle;
  });
  std::size_t kept_end = 0;  // s.order[0, kept_end) are the kept candidates
  for (std::size_t k = 0; k < s.order.size(); ++k) {
    const uint32_t i = s.order[k];
    bool absorbed = false;
    for (std::size_t m = 0; m < kept_end && !absorbed; ++m) {
      absorbed = absorbed_by(rule, c, i, s.order[m]);
    }
    if (!absorbed) {
      s.order[kept_end++] = i;
      out.push_back(c[i].contact);
    }
  }
}

}  // namespace wetmix::geometry
