#pragma once
// Uploads scene data to GL buffers and issues the draw calls of one frame.
#include <Eigen/Core>

#include "render/gl_api.hpp"
#include "render/scene.hpp"
#include "render/shaders.hpp"

namespace wetmix::render::detail {

struct FrameUniforms {
  Eigen::Matrix4f view, projection;
  Eigen::Vector4f cut_plane;  // (0, 0, 0, −1) when there is none
  Eigen::Vector2f viewport;   // pixels
};

// Vertex arrays and buffers reused from frame to frame. The owner calls
// delete_gl_objects() while the context is current (a destructor cannot know).
class DrawBuffers {
 public:
  explicit DrawBuffers(const GlApi& gl);
  void delete_gl_objects();
  DrawBuffers(const DrawBuffers&) = delete;
  DrawBuffers& operator=(const DrawBuffers&) = delete;

  void draw_spheres(const Programs& programs, const SphereSet& spheres, const FrameUniforms& frame);
  void draw_mesh(const Programs& programs, const MeshDraw& mesh, const FrameUniforms& frame);
  void draw_lines(const Programs& programs, const Scene& scene, const FrameUniforms& frame);

 private:
  const GlApi& gl_;
  GLuint sphere_vao_ = 0, corner_buffer_ = 0, instance_buffer_ = 0;
  GLuint mesh_vao_ = 0, mesh_vertex_buffer_ = 0, mesh_index_buffer_ = 0;
  GLuint line_vao_ = 0, line_buffer_ = 0;
};

}  // namespace wetmix::render::detail
