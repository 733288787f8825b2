#include "render/renderer.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "render/draw_passes.hpp"
#include "render/osmesa_context.hpp"
#include "render/overlay.hpp"
#include "render/scene_check.hpp"

namespace wetmix::render {

struct OffscreenRenderer::State {
  State(int width_px, int height_px, int requested_samples);
  ~State();
  void create_framebuffers();
  void draw(const Scene& scene, const detail::FrameUniforms& frame, const Eigen::Vector3d& eye);
  void draw_transparent_meshes(const Scene& scene, const detail::FrameUniforms& frame,
                               const Eigen::Vector3d& eye);
  Image read_back();

  int width, height, samples = 1;
  detail::OsmesaContext context;
  const detail::GlApi& gl;
  detail::Programs programs;
  std::unique_ptr<detail::DrawBuffers> buffers;
  GLuint draw_framebuffer = 0, resolve_framebuffer = 0;
  GLuint renderbuffers[3] = {0, 0, 0};  // draw colour, draw depth, resolve colour
};

OffscreenRenderer::State::State(int width_px, int height_px, int requested_samples)
    : width(width_px), height(height_px), context(width_px, height_px), gl(context.gl()) {
  GLint max_samples = 1;
  gl.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples = std::clamp(requested_samples, 1, std::max(1, max_samples));
  programs = detail::build_programs(gl);
  buffers = std::make_unique<detail::DrawBuffers>(gl);
  create_framebuffers();
}

OffscreenRenderer::State::~State() {
  try {
    context.make_current();  // another renderer may be current on this thread
  } catch (const RenderError&) {
    return;  // cannot bind the context: its objects go with it when it is destroyed
  }
  buffers->delete_gl_objects();
  gl.DeleteFramebuffers(1, &draw_framebuffer);
  gl.DeleteFramebuffers(1, &resolve_framebuffer);
  gl.DeleteRenderbuffers(3, renderbuffers);
  detail::delete_programs(gl, programs);
}

void OffscreenRenderer::State::create_framebuffers() {
  gl.GenFramebuffers(1, &draw_framebuffer);
  gl.GenFramebuffers(1, &resolve_framebuffer);
  gl.GenRenderbuffers(3, renderbuffers);
  const GLsizei draw_samples = samples > 1 ? samples : 0;
  const GLenum formats[3] = {GL_RGBA8, GL_DEPTH_COMPONENT32F, GL_RGBA8};
  const GLenum attachments[3] = {GL_COLOR_ATTACHMENT0, GL_DEPTH_ATTACHMENT, GL_COLOR_ATTACHMENT0};
  for (int i = 0; i < 3; ++i) {
    gl.BindRenderbuffer(GL_RENDERBUFFER, renderbuffers[i]);
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, i < 2 ? draw_samples : 0, formats[i], width,
                                      height);
    gl.BindFramebuffer(GL_FRAMEBUFFER, i < 2 ? draw_framebuffer : resolve_framebuffer);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, attachments[i], GL_RENDERBUFFER, renderbuffers[i]);
  }
  for (GLuint framebuffer : {draw_framebuffer, resolve_framebuffer}) {
    gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw RenderError("opengl", "framebuffer of " + std::to_string(width) + "x" +
                                      std::to_string(height) + " with " + std::to_string(samples) +
                                      " samples is incomplete");
  }
  detail::check_gl(gl, "creating framebuffers");
}

void OffscreenRenderer::State::draw(const Scene& scene, const detail::FrameUniforms& frame,
                                    const Eigen::Vector3d& eye) {
  gl.BindFramebuffer(GL_FRAMEBUFFER, draw_framebuffer);
  gl.Viewport(0, 0, width, height);
  gl.ClearColor(scene.background.x(), scene.background.y(), scene.background.z(), 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LESS);
  gl.DepthMask(GL_TRUE);
  gl.Disable(GL_BLEND);
  gl.Enable(GL_CLIP_DISTANCE0);
  for (const MeshDraw& mesh : scene.meshes)
    if (mesh.opacity >= 1.0f) buffers->draw_mesh(programs, mesh, frame);
  buffers->draw_spheres(programs, scene.spheres, frame);
  if (!scene.lines_on_top) buffers->draw_lines(programs, scene, frame);
  draw_transparent_meshes(scene, frame, eye);
  if (scene.lines_on_top) {
    gl.Disable(GL_DEPTH_TEST);
    buffers->draw_lines(programs, scene, frame);
  }
}

// Farthest first by the centre of each mesh's bounds, without writing depth;
// blending is Porter & Duff (1984) "over": shown = α·source + (1 − α)·destination.
void OffscreenRenderer::State::draw_transparent_meshes(const Scene& scene,
                                                       const detail::FrameUniforms& frame,
                                                       const Eigen::Vector3d& eye) {
  std::vector<std::pair<double, const MeshDraw*>> by_distance;
  for (const MeshDraw& mesh : scene.meshes) {
    if (mesh.opacity >= 1.0f || mesh.vertices.empty()) continue;
    Eigen::AlignedBox3f body_box;
    for (const Eigen::Vector3f& vertex : mesh.vertices) body_box.extend(vertex);
    const Eigen::Vector3d centre =
        (mesh.pose * body_box.center().cast<double>().homogeneous()).head<3>();
    by_distance.emplace_back((centre - eye).squaredNorm(), &mesh);
  }
  std::stable_sort(by_distance.begin(), by_distance.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  gl.Enable(GL_BLEND);
  gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl.DepthMask(GL_FALSE);
  for (const auto& [distance, mesh] : by_distance) buffers->draw_mesh(programs, *mesh, frame);
  gl.Disable(GL_BLEND);
  gl.DepthMask(GL_TRUE);
}

Image OffscreenRenderer::State::read_back() {
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, draw_framebuffer);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_framebuffer);
  gl.BlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, resolve_framebuffer);
  Image bottom_up{width, height, std::vector<uint8_t>(4 * size_t(width) * size_t(height))};
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.rgba.data());
  detail::check_gl(gl, "reading pixels");
  Image image{width, height, std::vector<uint8_t>(bottom_up.rgba.size())};
  const size_t row_bytes = 4 * size_t(width);
  for (int y = 0; y < height; ++y)  // GL rows start at the bottom
    std::memcpy(image.pixel(0, y), bottom_up.pixel(0, height - 1 - y), row_bytes);
  for (size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  return image;
}

OffscreenRenderer::OffscreenRenderer(int width, int height, int msaa_samples) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
    throw RenderError("image.size", "width and height must be in 1…16384, got " +
                                        std::to_string(width) + "x" + std::to_string(height));
  state_ = std::make_unique<State>(width, height, msaa_samples);
}

OffscreenRenderer::~OffscreenRenderer() = default;
OffscreenRenderer::OffscreenRenderer(OffscreenRenderer&&) noexcept = default;
OffscreenRenderer& OffscreenRenderer::operator=(OffscreenRenderer&&) noexcept = default;

int OffscreenRenderer::width() const {
  return state_->width;
}
int OffscreenRenderer::height() const {
  return state_->height;
}
int OffscreenRenderer::msaa_samples() const {
  return state_->samples;
}

Image OffscreenRenderer::render(const Scene& scene, const Camera& camera) {
  check_scene(scene);
  state_->context.make_current();
  const double aspect = double(state_->width) / state_->height;
  const auto [near_m, far_m] = depth_range(scene, camera);
  detail::FrameUniforms frame;
  frame.view = view_matrix(camera).cast<float>();
  frame.projection = projection_matrix(camera, aspect, near_m, far_m).cast<float>();
  frame.cut_plane = scene.cut_plane ? scene.cut_plane->cast<float>() : Eigen::Vector4f(0, 0, 0, -1);
  frame.viewport = {float(state_->width), float(state_->height)};
  state_->draw(scene, frame, camera.eye);
  Image image = state_->read_back();
  for (const TextLabel& label : scene.labels)
    if (const auto at = project_to_pixel(camera, image.width, image.height, label.at))
      draw_label(image, label.text, at->x(), at->y());
  if (scene.legend) draw_legend(image, *scene.legend);
  draw_caption(image, scene.caption);
  if (scene.scale_bar_m > 0)
    draw_scale_bar(image, scene.scale_bar_m, pixels_per_metre_at_target(camera, image.height));
  return image;
}

}  // namespace wetmix::render
