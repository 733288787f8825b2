// Inside/outside of a closed mesh by the sign of the angle-weighted pseudo-normal
// at the closest point: Baerentzen & Aanaes (2005), "Signed distance
// computation using the angle weighted pseudonormal", IEEE TVCG 11(3), theorem 1.
#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/errors.hpp"
#include "geometry/scene_impl.hpp"

namespace wetmix::geometry {
namespace {

struct NearestState {
  const MeshScene::Impl* impl;
  Eigen::Vector3d p;
  double best_distance = std::numeric_limits<double>::infinity();
  uint32_t triangle = 0;
  TrianglePoint closest{};
};

bool keep_nearest(RTCPointQueryFunctionArguments* args) {
  auto* state = static_cast<NearestState*>(args->userPtr);
  const TriangleMesh& mesh = state->impl->mesh;
  const Triangle& t = mesh.triangles[args->primID];
  const TrianglePoint tp = closest_point_on_triangle(state->p, mesh.vertices[t[0]],
                                                     mesh.vertices[t[1]], mesh.vertices[t[2]]);
  const double d = (state->p - tp.point).norm();
  if (d >= state->best_distance) return false;
  state->best_distance = d;
  state->triangle = args->primID;
  state->closest = tp;
  args->query->radius = static_cast<float>(d + state->impl->float_padding);
  return true;  // the radius shrank
}

// Angle at corner k of triangle t.
double corner_angle(const TriangleMesh& mesh, uint32_t t, int k) {
  const Triangle& tri = mesh.triangles[t];
  const Eigen::Vector3d u = mesh.vertices[tri[(k + 1) % 3]] - mesh.vertices[tri[k]];
  const Eigen::Vector3d w = mesh.vertices[tri[(k + 2) % 3]] - mesh.vertices[tri[k]];
  return std::atan2(u.cross(w).norm(), u.dot(w));
}

Eigen::Vector3d pseudo_normal(const TriangleMesh& mesh, uint32_t t, const TrianglePoint& tp) {
  if (tp.feature == Feature::Face) return mesh.face_normals[t];
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  if (tp.feature == Feature::Edge) {
    const uint32_t e = mesh.triangle_edges[t][tp.local_index];
    for (const uint32_t* u = mesh.edge_triangles.begin(e); u != mesh.edge_triangles.end(e); ++u) {
      sum += mesh.face_normals[*u];
    }
    return sum;
  }
  const uint32_t v = mesh.triangles[t][tp.local_index];
  for (const uint32_t* u = mesh.vertex_triangles.begin(v); u != mesh.vertex_triangles.end(v); ++u) {
    const Triangle& tri = mesh.triangles[*u];
    const int k = static_cast<int>(std::find(tri.begin(), tri.end(), v) - tri.begin());
    sum += corner_angle(mesh, *u, k) * mesh.face_normals[*u];
  }
  return sum;
}

}  // namespace

bool MeshScene::contains(const Eigen::Vector3d& p) const {
  const Impl& s = *impl_;
  if (!s.has_volume) {
    throw MeshError(s.mesh.source,
                    "inside test needs a closed, manifold, consistently oriented mesh");
  }
  NearestState state{&s, p};
  const double reach = s.bounds.exteriorDistance(p) + s.bounds.diagonal().norm();
  RTCPointQuery q;
  q.x = static_cast<float>(p.x());
  q.y = static_cast<float>(p.y());
  q.z = static_cast<float>(p.z());
  q.time = 0.0f;
  q.radius = static_cast<float>(reach + s.float_padding);
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(s.scene, &q, &context, keep_nearest, &state);
  if (state.best_distance <= s.tolerance) return true;  // on the surface
  const double side =
      (p - state.closest.point).dot(pseudo_normal(s.mesh, state.triangle, state.closest));
  return s.outward ? side < 0.0 : side > 0.0;
}

}  // namespace wetmix::geometry
