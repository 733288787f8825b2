#pragma once
// GLSL programs: ray-cast sphere impostors, lit triangle meshes with a cut
// plane, and screen-space-wide line segments.
#include "render/gl_api.hpp"

namespace wetmix::render::detail {

struct Programs {
  GLuint sphere = 0, mesh = 0, line = 0;
};

// Compiles and links all programs; throws RenderError with the GLSL log.
Programs build_programs(const GlApi& gl);
void delete_programs(const GlApi& gl, const Programs& programs);

}  // namespace wetmix::render::detail
