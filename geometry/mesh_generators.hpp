// Simple meshes with known geometry, for tests and case generators.
#pragma once

#include <Eigen/Core>

#include "geometry/mesh.hpp"

namespace wetmix::geometry {

enum class NormalDirection { Outward, Inward };

// Parallelogram origin + s*u + r*v (s, r in [0, 1]) cut into nu x nv cells of
// two triangles each; normals along u x v.
TriangleMesh make_rectangle(const Eigen::Vector3d& origin, const Eigen::Vector3d& u,
                            const Eigen::Vector3d& v, int nu, int nv);

// `count` triangles around `centre` in the plane z = centre.z, outer corners on
// a circle of `radius`; normals +z. The centre vertex is shared by all.
TriangleMesh make_fan(const Eigen::Vector3d& centre, double radius, int count);

// Closed axis-aligned box, 12 triangles.
TriangleMesh make_box(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper,
                      NormalDirection normals = NormalDirection::Outward);

// Cylinder around the z axis from z0 to z1 with `facets` side rectangles whose
// corners lie on the circle of `radius`. Closed adds the two end caps (fans).
TriangleMesh make_cylinder(double radius, double z0, double z1, int facets, bool closed,
                           NormalDirection normals = NormalDirection::Outward);

}  // namespace wetmix::geometry
