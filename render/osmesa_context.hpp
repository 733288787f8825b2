#pragma once
// A headless OpenGL 4.5 core context from OSMesa (llvmpipe); no X, no EGL.
#include <memory>
#include <vector>

#include "render/gl_api.hpp"

namespace wetmix::render::detail {

class OsmesaContext {
 public:
  // Throws RenderError when OSMesa cannot create or bind a core context.
  OsmesaContext(int width, int height);
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  // Binds the context to the calling thread (needed before any GL call).
  void make_current();
  const GlApi& gl() const { return gl_; }

 private:
  struct Handle;
  std::unique_ptr<Handle> handle_;
  std::vector<unsigned char> default_buffer_;  // OSMesa's window-system buffer
  int width_, height_;
  GlApi gl_;
};

}  // namespace wetmix::render::detail
