// Internal: normals and adjacency of a welded mesh.
#pragma once

#include "geometry/mesh.hpp"

namespace wetmix::geometry {

// Fills face_normals, edges, triangle_edges, edge_triangles and vertex_triangles
// from vertices and triangles (which must be welded and non-degenerate).
void build_topology(TriangleMesh& mesh);

// +1 when triangle t runs along edge (a, b) from a to b, -1 from b to a, 0 if
// the edge is not a side of t.
int direction_along(const Triangle& t, uint32_t a, uint32_t b);

}  // namespace wetmix::geometry
