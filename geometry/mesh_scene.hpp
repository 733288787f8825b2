// A rigid body's mesh in its body frame with an Embree BVH for closest-point
// queries. Built once; queries are const and safe from many threads at once.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <vector>

#include "geometry/closest_point.hpp"
#include "geometry/mesh.hpp"

namespace wetmix::geometry {

// One contact of a sphere centre with one surface of the mesh (docs/geometry.md).
struct SurfaceContact {
  Eigen::Vector3d point;   // closest surface point, body frame
  Eigen::Vector3d normal;  // unit, from the surface towards the sphere centre
  double distance;         // centre-to-surface distance (overlap = radius - distance)
  Feature feature;         // where on the triangle the closest point lies
  uint32_t triangle;       // a triangle the closest point lies on
};

class MeshScene {
 public:
  inline static constexpr double kDefaultFlatAngleDeg = 15.0;

  // Triangles joined by an edge whose normals differ by less than
  // flat_angle_deg (in [0, 90)) count as one smooth surface.
  explicit MeshScene(TriangleMesh mesh, double flat_angle_deg = kDefaultFlatAngleDeg);
  ~MeshScene();
  MeshScene(MeshScene&&) noexcept;
  MeshScene& operator=(MeshScene&&) noexcept;
  MeshScene(const MeshScene&) = delete;
  MeshScene& operator=(const MeshScene&) = delete;

  // Replaces `out` with the contacts of centre `c` (body frame) with every
  // surface that comes within `search_radius`, one per surface. Reusing `out`
  // makes the call allocation-free once per-thread scratch has grown.
  void query(const Eigen::Vector3d& c, double search_radius,
             std::vector<SurfaceContact>& out) const;

  // Replaces `out` with the triangles within `search_radius` of `c` (body
  // frame), each once, in increasing order: the candidates of every query() of
  // a centre c' with search radius s' as long as |c' - c| + s' <= search_radius.
  void triangles_near(const Eigen::Vector3d& c, double search_radius,
                      std::vector<uint32_t>& out) const;
  // query() restricted to the `count` triangles at `triangles`: the same
  // contacts as query(c, search_radius) whenever they include every triangle
  // within search_radius of c (a list from triangles_near), without Embree.
  // `nearest`, when given, receives a lower bound on the distance from c to each
  // of them (+inf for none): the nearest one's distance when that is within
  // search_radius, otherwise a value in (search_radius, that distance] (a plane's
  // distance stands for a triangle beyond the search): a bound a caller may
  // reuse while c moves less than it.
  void query_among(const Eigen::Vector3d& c, double search_radius, const uint32_t* triangles,
                   std::size_t count, std::vector<SurfaceContact>& out, double* nearest) const;

  // Whether p lies inside (or on) the volume the mesh encloses, whatever the
  // orientation of its normals. Throws MeshError unless has_volume().
  bool contains(const Eigen::Vector3d& p) const;
  // Closed, manifold and consistently oriented: contains() works.
  bool has_volume() const;

  const TriangleMesh& mesh() const;
  Eigen::AlignedBox3d bounds() const;
  double flat_angle_deg() const;
  // Distances below this count as equal (a fixed fraction of the mesh size).
  double length_tolerance() const;

  struct Impl;  // defined in scene_impl.hpp, internal to the library

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace wetmix::geometry
