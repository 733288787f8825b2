// Embree scene of one body and the contact query. Embree culls in single
// precision; every distance is recomputed here in double.
#include "geometry/mesh_scene.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "geometry/contact_rule.hpp"
#include "geometry/errors.hpp"
#include "geometry/mesh_topology.hpp"
#include "geometry/scene_impl.hpp"

namespace wetmix::geometry {
namespace {

// Distances within this fraction of the mesh diagonal count as equal: far
// above double round-off of a closest point, far below any real feature size.
constexpr double kRelativeLengthTolerance = 1e-9;

struct QueryState {
  const TriangleMesh* mesh;
  Eigen::Vector3d centre;
  double radius;
  std::vector<Candidate>* candidates;
};

// The candidate of triangle t from its closest point tp to c.
Candidate make_candidate(const TriangleMesh& mesh, uint32_t t, const Eigen::Vector3d& c,
                         const TrianglePoint& tp) {
  const Triangle& tri = mesh.triangles[t];
  Candidate cand{};
  cand.alive = true;
  cand.contact.triangle = t;
  cand.contact.feature = tp.feature;
  const Eigen::Vector3d& n = mesh.face_normals[t];
  if (tp.feature == Feature::Face) {
    // Plane distance is exact to round-off, unlike |c - p| of a projected point.
    const double height = n.dot(c - mesh.vertices[tri[0]]);
    cand.feature_id = t;
    cand.contact.point = c - height * n;
    cand.contact.distance = std::abs(height);
    cand.contact.normal = height >= 0.0 ? n : Eigen::Vector3d(-n);
    return cand;
  }
  cand.feature_id =
      tp.feature == Feature::Edge ? mesh.triangle_edges[t][tp.local_index] : tri[tp.local_index];
  cand.contact.point = tp.point;
  const Eigen::Vector3d offset = c - tp.point;
  cand.contact.distance = offset.norm();
  const bool on_surface = cand.contact.distance == 0.0;
  cand.contact.normal = on_surface ? n : Eigen::Vector3d(offset / cand.contact.distance);
  return cand;
}

Candidate make_candidate(const TriangleMesh& mesh, uint32_t t, const Eigen::Vector3d& c) {
  const Triangle& tri = mesh.triangles[t];
  return make_candidate(mesh, t, c,
                        closest_point_on_triangle(c, mesh.vertices[tri[0]], mesh.vertices[tri[1]],
                                                  mesh.vertices[tri[2]]));
}

struct TriangleQueryState {
  const TriangleMesh* mesh;
  Eigen::Vector3d centre;
  double radius;
  std::vector<uint32_t>* triangles;
};

bool collect_triangle(RTCPointQueryFunctionArguments* args) {
  auto* state = static_cast<TriangleQueryState*>(args->userPtr);
  // The distance query() computes, so its test and this one agree.
  const Candidate cand = make_candidate(*state->mesh, args->primID, state->centre);
  if (cand.contact.distance <= state->radius) state->triangles->push_back(args->primID);
  return false;
}

RTCPointQuery point_query(const Eigen::Vector3d& c, double radius) {
  RTCPointQuery q;
  q.x = static_cast<float>(c.x());
  q.y = static_cast<float>(c.y());
  q.z = static_cast<float>(c.z());
  q.time = 0.0f;
  q.radius = static_cast<float>(radius);
  return q;
}

bool collect_candidate(RTCPointQueryFunctionArguments* args) {
  auto* state = static_cast<QueryState*>(args->userPtr);
  Candidate cand = make_candidate(*state->mesh, args->primID, state->centre);
  if (cand.contact.distance <= state->radius) {
    cand.parent = static_cast<uint32_t>(state->candidates->size());
    state->candidates->push_back(cand);
  }
  return false;  // the query radius is unchanged
}

// Orientation-independent dihedral test: a flipped neighbour is compared with
// its normal turned back.
std::vector<uint8_t> classify_smooth_edges(const TriangleMesh& mesh, double cos_flat) {
  std::vector<uint8_t> smooth(mesh.edges.size(), 0);
  for (std::size_t e = 0; e < mesh.edges.size(); ++e) {
    if (mesh.edge_triangles.count(e) != 2) continue;
    const uint32_t* t = mesh.edge_triangles.begin(e);
    const auto [a, b] = mesh.edges[e];
    const bool consistent =
        direction_along(mesh.triangles[t[0]], a, b) != direction_along(mesh.triangles[t[1]], a, b);
    const double cos_angle =
        (consistent ? 1.0 : -1.0) * mesh.face_normals[t[0]].dot(mesh.face_normals[t[1]]);
    smooth[e] = cos_angle > cos_flat ? 1 : 0;
  }
  return smooth;
}

// A TriangleMesh assembled by hand may lack the adjacency the rule needs.
void check_built_by_make_mesh(const TriangleMesh& mesh) {
  const std::size_t n = mesh.triangles.size();
  const bool consistent = n > 0 && mesh.face_normals.size() == n &&
                          mesh.triangle_edges.size() == n &&
                          mesh.edge_triangles.offsets.size() == mesh.edges.size() + 1 &&
                          mesh.vertex_triangles.offsets.size() == mesh.vertices.size() + 1;
  if (!consistent) {
    throw MeshError(mesh.source, "mesh has no triangles or no adjacency (build it with make_mesh)");
  }
}

}  // namespace

MeshScene::MeshScene(TriangleMesh mesh, double flat_angle_deg) {
  if (!(flat_angle_deg >= 0.0 && flat_angle_deg < 90.0)) {
    throw MeshError(mesh.source,
                    "flat_angle_deg must be in [0, 90), got " + std::to_string(flat_angle_deg));
  }
  check_built_by_make_mesh(mesh);
  impl_ = std::make_unique<Impl>();
  Impl& s = *impl_;
  s.flat_angle_deg = flat_angle_deg;
  s.cos_flat = std::cos(flat_angle_deg * std::numbers::pi / 180.0);
  s.mesh = std::move(mesh);
  s.bounds = s.mesh.bounds();
  s.tolerance = kRelativeLengthTolerance * s.bounds.diagonal().norm();
  s.edge_is_smooth = classify_smooth_edges(s.mesh, s.cos_flat);
  s.has_volume = s.mesh.is_closed() && s.mesh.is_consistently_oriented();
  s.outward = s.mesh.signed_volume() > 0.0;
  build_embree_scene(s);
}

MeshScene::~MeshScene() = default;
MeshScene::MeshScene(MeshScene&&) noexcept = default;
MeshScene& MeshScene::operator=(MeshScene&&) noexcept = default;

void MeshScene::query(const Eigen::Vector3d& c, double search_radius,
                      std::vector<SurfaceContact>& out) const {
  thread_local RuleScratch scratch;
  scratch.candidates.clear();
  out.clear();
  if (!(search_radius >= 0.0)) return;
  const Impl& s = *impl_;
  QueryState state{&s.mesh, c, search_radius, &scratch.candidates};
  RTCPointQuery q = point_query(c, search_radius + s.float_padding);
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(s.scene, &q, &context, collect_candidate, &state);
  if (scratch.candidates.empty()) return;
  const SurfaceRule rule{s.mesh, s.edge_is_smooth, s.cos_flat, s.tolerance};
  reduce_to_surface_contacts(rule, scratch, out);
}

void MeshScene::triangles_near(const Eigen::Vector3d& c, double search_radius,
                               std::vector<uint32_t>& out) const {
  out.clear();
  if (!(search_radius >= 0.0)) return;
  const Impl& s = *impl_;
  // The distance test in double keeps a superset of query()'s candidates: the
  // same closest point, compared with a radius at least as large.
  TriangleQueryState state{&s.mesh, c, search_radius, &out};
  RTCPointQuery q = point_query(c, search_radius + s.float_padding);
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(s.scene, &q, &context, collect_triangle, &state);
  // A BVH built with spatial splits may visit a triangle from two leaves.
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

void MeshScene::query_among(const Eigen::Vector3d& c, double search_radius,
                            const uint32_t* triangles, std::size_t count,
                            std::vector<SurfaceContact>& out, double* nearest) const {
  thread_local RuleScratch scratch;
  scratch.candidates.clear();
  out.clear();
  double closest = std::numeric_limits<double>::infinity(), closest2 = closest;
  if (nearest) *nearest = closest;
  if (!(search_radius >= 0.0)) return;
  const Impl& s = *impl_;
  const double beyond2 = search_radius * search_radius * (1.0 + 1e-12);
  for (std::size_t k = 0; k < count; ++k) {
    // No point of a triangle is nearer than its plane, |n·(c − v₀)| ≤ |c − p|: a
    // third of the cached triangles lie beyond `search` by their plane alone. Past
    // search + tolerance the exact distance cannot round to within `search` (the
    // candidates stay those of the exact test), and the plane distance still bounds
    // `nearest` from below, all find_for's bound needs.
    const uint32_t t = triangles[k];
    const double height =
        std::abs(s.mesh.face_normals[t].dot(c - s.mesh.vertices[s.mesh.triangles[t][0]]));
    if (height > search_radius + s.tolerance) {
      closest = std::min(closest, height);
      continue;
    }
    // A side or corner clearly beyond the search needs neither its square root
    // nor its normal: its squared distance bounds `nearest` (√ is monotonic, so
    // one root of the least is the least root). Clearly: d² > s²(1 + 10⁻¹²)
    // rounds to a distance above s; the band below goes the exact way.
    const Triangle& tri = s.mesh.triangles[t];
    const TrianglePoint tp = closest_point_on_triangle(
        c, s.mesh.vertices[tri[0]], s.mesh.vertices[tri[1]], s.mesh.vertices[tri[2]]);
    if (tp.feature != Feature::Face) {
      const double d2 = (c - tp.point).squaredNorm();
      if (d2 > beyond2) {
        closest2 = std::min(closest2, d2);
        continue;
      }
    }
    Candidate cand = make_candidate(s.mesh, t, c, tp);
    closest = std::min(closest, cand.contact.distance);
    if (cand.contact.distance > search_radius) continue;
    cand.parent = static_cast<uint32_t>(scratch.candidates.size());
    scratch.candidates.push_back(cand);
  }
  if (nearest) *nearest = std::min(closest, std::sqrt(closest2));
  if (scratch.candidates.empty()) return;
  const SurfaceRule rule{s.mesh, s.edge_is_smooth, s.cos_flat, s.tolerance};
  reduce_to_surface_contacts(rule, scratch, out);
}

const TriangleMesh& MeshScene::mesh() const {
  return impl_->mesh;
}
Eigen::AlignedBox3d MeshScene::bounds() const {
  return impl_->bounds;
}
double MeshScene::flat_angle_deg() const {
  return impl_->flat_angle_deg;
}
double MeshScene::length_tolerance() const {
  return impl_->tolerance;
}
bool MeshScene::has_volume() const {
  return impl_->has_volume;
}

}  // namespace wetmix::geometry
