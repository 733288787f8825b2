#include "render/osmesa_context.hpp"

#include <GL/osmesa.h>

#include "render/error.hpp"

namespace wetmix::render::detail {

struct OsmesaContext::Handle {
  OSMesaContext context = nullptr;
};

OsmesaContext::OsmesaContext(int width, int height)
    : handle_(std::make_unique<Handle>()),
      default_buffer_(4 * static_cast<size_t>(width) * static_cast<size_t>(height)),
      width_(width),
      height_(height) {
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            4,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            5,
                            0};
  handle_->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (handle_->context == nullptr)
    throw RenderError("osmesa", "cannot create an OpenGL 4.5 core context");
  make_current();
  gl_ = load_gl_api(OSMesaGetProcAddress);
}

OsmesaContext::~OsmesaContext() {
  if (handle_->context == nullptr) return;
  // Unbind first: a context still current keeps a reference to its framebuffer.
  if (OSMesaGetCurrentContext() == handle_->context)
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  OSMesaDestroyContext(handle_->context);
}

void OsmesaContext::make_current() {
  if (!OSMesaMakeCurrent(handle_->context, default_buffer_.data(), GL_UNSIGNED_BYTE, width_,
                         height_))
    throw RenderError("osmesa", "cannot make the context current");
}

}  // namespace wetmix::render::detail
