// Internal: state of a MeshScene, shared by mesh_scene.cpp, embree_scene.cpp
// and point_in_mesh.cpp.
#pragma once

#include <embree3/rtcore.h>

#include "geometry/mesh_scene.hpp"

namespace wetmix::geometry {

struct MeshScene::Impl {
  TriangleMesh mesh;
  Eigen::AlignedBox3d bounds;
  std::vector<uint8_t> edge_is_smooth;
  double flat_angle_deg = 0.0;
  double cos_flat = 1.0;
  double tolerance = 0.0;      // length below which distances are equal
  double float_padding = 0.0;  // added to Embree's query radius: float round-off of the BVH
  bool has_volume = false;
  bool outward = true;  // normals point out of the enclosed volume
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  ~Impl();
};

// Builds device and scene from impl.mesh (float copy of the vertices) and sets float_padding.
void build_embree_scene(MeshScene::Impl& impl);

}  // namespace wetmix::geometry
