#include "render/draw_passes.hpp"

#include <vector>

namespace wetmix::render::detail {
namespace {
void set_matrix(const GlApi& gl, GLuint program, const char* name, const Eigen::Matrix4f& m) {
  gl.UniformMatrix4fv(gl.GetUniformLocation(program, name), 1, GL_FALSE, m.data());
}

void set_camera(const GlApi& gl, GLuint program, const FrameUniforms& frame) {
  set_matrix(gl, program, "view", frame.view);
  set_matrix(gl, program, "projection", frame.projection);
}

void float_attribute(const GlApi& gl, GLuint index, int size, int stride_floats,
                     int offset_floats) {
  gl.EnableVertexAttribArray(index);
  gl.VertexAttribPointer(index, size, GL_FLOAT, GL_FALSE,
                         stride_floats * static_cast<GLsizei>(sizeof(float)),
                         reinterpret_cast<const void*>(offset_floats * sizeof(float)));
}
}  // namespace

DrawBuffers::DrawBuffers(const GlApi& gl) : gl_(gl) {
  gl_.GenVertexArrays(1, &sphere_vao_);
  gl_.GenVertexArrays(1, &mesh_vao_);
  gl_.GenVertexArrays(1, &line_vao_);
  GLuint buffers[5];
  gl_.GenBuffers(5, buffers);
  corner_buffer_ = buffers[0], instance_buffer_ = buffers[1], mesh_vertex_buffer_ = buffers[2];
  mesh_index_buffer_ = buffers[3], line_buffer_ = buffers[4];

  gl_.BindVertexArray(sphere_vao_);
  const float corners[] = {-1, -1, 1, -1, -1, 1, 1, 1};  // triangle strip
  gl_.BindBuffer(GL_ARRAY_BUFFER, corner_buffer_);
  gl_.BufferData(GL_ARRAY_BUFFER, sizeof corners, corners, GL_STATIC_DRAW);
  float_attribute(gl_, 0, 2, 2, 0);
  gl_.BindBuffer(GL_ARRAY_BUFFER, instance_buffer_);
  float_attribute(gl_, 1, 4, 7, 0);  // centre, radius
  float_attribute(gl_, 2, 3, 7, 4);  // colour
  gl_.VertexAttribDivisor(1, 1);
  gl_.VertexAttribDivisor(2, 1);

  gl_.BindVertexArray(mesh_vao_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, mesh_vertex_buffer_);
  float_attribute(gl_, 0, 3, 3, 0);
  gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh_index_buffer_);

  gl_.BindVertexArray(line_vao_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, line_buffer_);
  float_attribute(gl_, 0, 3, 3, 0);
  gl_.BindVertexArray(0);
  check_gl(gl_, "creating vertex buffers");
}

void DrawBuffers::delete_gl_objects() {
  const GLuint arrays[] = {sphere_vao_, mesh_vao_, line_vao_};
  const GLuint buffers[] = {corner_buffer_, instance_buffer_, mesh_vertex_buffer_,
                            mesh_index_buffer_, line_buffer_};
  gl_.DeleteVertexArrays(3, arrays);
  gl_.DeleteBuffers(5, buffers);
}

void DrawBuffers::draw_spheres(const Programs& programs, const SphereSet& spheres,
                               const FrameUniforms& frame) {
  if (spheres.centres.empty()) return;
  std::vector<float> instances;
  instances.reserve(7 * spheres.centres.size());
  for (size_t i = 0; i < spheres.centres.size(); ++i) {
    const Eigen::Vector3f& c = spheres.centres[i];
    const Eigen::Vector3f& rgb = spheres.colours[i];
    instances.insert(instances.end(),
                     {c.x(), c.y(), c.z(), spheres.radii[i], rgb.x(), rgb.y(), rgb.z()});
  }
  gl_.UseProgram(programs.sphere);
  set_camera(gl_, programs.sphere, frame);
  gl_.Uniform1f(gl_.GetUniformLocation(programs.sphere, "ambient"), kAmbientLight);
  gl_.BindVertexArray(sphere_vao_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, instance_buffer_);
  gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(instances.size() * sizeof(float)),
                 instances.data(), GL_STREAM_DRAW);
  gl_.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(spheres.centres.size()));
  check_gl(gl_, "drawing spheres");
}

void DrawBuffers::draw_mesh(const Programs& programs, const MeshDraw& mesh,
                            const FrameUniforms& frame) {
  if (mesh.triangles.empty()) return;
  gl_.UseProgram(programs.mesh);
  set_camera(gl_, programs.mesh, frame);
  set_matrix(gl_, programs.mesh, "model", mesh.pose.cast<float>());
  gl_.Uniform4fv(gl_.GetUniformLocation(programs.mesh, "cut_plane"), 1, frame.cut_plane.data());
  gl_.Uniform3fv(gl_.GetUniformLocation(programs.mesh, "colour"), 1, mesh.colour.data());
  gl_.Uniform1f(gl_.GetUniformLocation(programs.mesh, "opacity"), mesh.opacity);
  gl_.Uniform1f(gl_.GetUniformLocation(programs.mesh, "ambient"), kAmbientLight);
  gl_.BindVertexArray(mesh_vao_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, mesh_vertex_buffer_);
  gl_.BufferData(GL_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(Eigen::Vector3f)),
                 mesh.vertices.data(), GL_STREAM_DRAW);
  gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(mesh.triangles.size() * sizeof(mesh.triangles[0])),
                 mesh.triangles.data(), GL_STREAM_DRAW);
  gl_.DrawElements(GL_TRIANGLES, static_cast<GLsizei>(3 * mesh.triangles.size()), GL_UNSIGNED_INT,
                   nullptr);
  check_gl(gl_, "drawing a mesh");
}

void DrawBuffers::draw_lines(const Programs& programs, const Scene& scene,
                             const FrameUniforms& frame) {
  if (scene.lines.empty()) return;
  std::vector<float> points;
  points.reserve(6 * scene.lines.size());
  for (const auto& [a, b] : scene.lines)
    for (const Eigen::Vector3d& p : {a, b})
      points.insert(points.end(), {float(p.x()), float(p.y()), float(p.z())});
  gl_.UseProgram(programs.line);
  set_camera(gl_, programs.line, frame);
  gl_.Uniform2f(gl_.GetUniformLocation(programs.line, "viewport"), frame.viewport.x(),
                frame.viewport.y());
  gl_.Uniform1f(gl_.GetUniformLocation(programs.line, "width_px"), scene.line_width_px);
  gl_.Uniform3fv(gl_.GetUniformLocation(programs.line, "colour"), 1, scene.line_colour.data());
  gl_.BindVertexArray(line_vao_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, line_buffer_);
  gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(points.size() * sizeof(float)),
                 points.data(), GL_STREAM_DRAW);
  gl_.DrawArrays(GL_LINES, 0, static_cast<GLsizei>(2 * scene.lines.size()));
  check_gl(gl_, "drawing lines");
}

}  // namespace wetmix::render::detail
