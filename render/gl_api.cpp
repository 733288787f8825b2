#include "render/gl_api.hpp"

#include <cstdio>
#include <string>

#include "render/error.hpp"

namespace wetmix::render::detail {

GlApi load_gl_api(ProcLookup lookup) {
  GlApi gl;
#define WETMIX_GL_LOAD(type, member, name)          \
  gl.member = reinterpret_cast<type>(lookup(name)); \
  if (gl.member == nullptr)                         \
    throw RenderError("opengl", std::string("entry point ") + name + " not found");
  WETMIX_GL_FUNCTIONS(WETMIX_GL_LOAD)
#undef WETMIX_GL_LOAD
  return gl;
}

void check_gl(const GlApi& gl, const char* stage) {
  const GLenum error = gl.GetError();
  if (error == GL_NO_ERROR) return;
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", error);
  throw RenderError("opengl", std::string("error ") + code + " after " + stage);
}

}  // namespace wetmix::render::detail
