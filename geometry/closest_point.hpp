// Closest point of a triangle to a point, in double precision, with the
// feature (face interior, edge, corner) it lies on.
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace wetmix::geometry {

enum class Feature : uint8_t { Face, Edge, Vertex };

struct TrianglePoint {
  Eigen::Vector3d point;
  Feature feature;
  // Edge: side k joins corners k and (k+1)%3. Vertex: corner k. Face: 0.
  uint8_t local_index;
};

// Ericson, Real-Time Collision Detection (2005), section 5.1.5,
// ClosestPtPointTriangle: Voronoi regions of the corners, then the sides,
// then the interior, tested with barycentric sign conditions.
TrianglePoint closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                        const Eigen::Vector3d& b, const Eigen::Vector3d& c);

}  // namespace wetmix::geometry
