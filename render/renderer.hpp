#pragma once
// Headless renderer: OSMesa context, multisampled framebuffer, sphere
// impostors, lit meshes with a cut plane, 3-D lines, 2-D overlays.
#include <memory>

#include "render/camera.hpp"
#include "render/colormap.hpp"
#include "render/error.hpp"
#include "render/figure_overlays.hpp"
#include "render/image.hpp"
#include "render/overlay.hpp"
#include "render/scene.hpp"
#include "render/sphere_set.hpp"

namespace wetmix::render {

class OffscreenRenderer {
 public:
  // msaa_samples ≤ 1 disables multisampling; larger values are clamped to
  // GL_MAX_SAMPLES. Throws RenderError when OSMesa or OpenGL fails.
  OffscreenRenderer(int width, int height, int msaa_samples = 4);
  ~OffscreenRenderer();
  OffscreenRenderer(OffscreenRenderer&&) noexcept;
  OffscreenRenderer& operator=(OffscreenRenderer&&) noexcept;

  // Draws the scene; throws RenderError on inconsistent input (e.g. sphere
  // arrays of different lengths, a triangle index past the vertices).
  Image render(const Scene& scene, const Camera& camera);

  int width() const;
  int height() const;
  int msaa_samples() const;  // the number actually used (1 = none)

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Axis-aligned bounds of everything drawn in the scene (for camera_preset).
Eigen::AlignedBox3d scene_bounds(const Scene& scene);

}  // namespace wetmix::render
