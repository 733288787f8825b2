#include "render/shaders.hpp"

#include <string>

#include "render/error.hpp"

namespace wetmix::render::detail {
namespace {
// Ray-cast sphere impostors after Gumhold (2003) and Sigg et al. (2006), "GPU-based
// ray-casting of quadratic surfaces". Here: a square in the plane tangent to the sphere at its
// point nearest the eye, just large enough to hold the silhouette cone (half-angle asin(r/D)): half
// side = (D − r)·r / sqrt(D² − r²).
const char* kSphereVertex = R"(#version 450 core
layout(location = 0) in vec2 corner;
layout(location = 1) in vec4 centre_radius;
layout(location = 2) in vec3 colour;
uniform mat4 view;
uniform mat4 projection;
sample out vec3 v_quad_point;
flat out vec3 v_centre;
flat out float v_radius;
flat out vec3 v_colour;
void main() {
  vec3 c = (view * vec4(centre_radius.xyz, 1.0)).xyz;
  float r = centre_radius.w;
  float d2 = dot(c, c);
  v_centre = c; v_radius = r; v_colour = colour; v_quad_point = vec3(0.0);
  if (d2 <= r * r * 1.0001) { gl_Position = vec4(2.0, 2.0, 2.0, 1.0); return; }
  float d = sqrt(d2);
  vec3 w = c / d;
  vec3 helper = abs(w.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
  vec3 u = normalize(cross(helper, w));
  vec3 v = cross(w, u);
  float half_side = (d - r) * r / sqrt(d2 - r * r);
  vec3 p = c - r * w + half_side * (corner.x * u + corner.y * v);
  v_quad_point = p;
  gl_Position = projection * vec4(p, 1.0);
}
)";

// Ray from the eye (origin of view space) through the sample: hit where the
// distance of the centre from the ray equals r; depth from the hit point.
const char* kSphereFragment = R"(#version 450 core
sample in vec3 v_quad_point;
flat in vec3 v_centre;
flat in float v_radius;
flat in vec3 v_colour;
uniform mat4 projection;
uniform float ambient;
layout(depth_greater) out float gl_FragDepth;
out vec4 frag_colour;
void main() {
  vec3 ray = normalize(v_quad_point);
  float along = dot(ray, v_centre);
  vec3 offset = v_centre - along * ray;
  float half_chord2 = v_radius * v_radius - dot(offset, offset);
  if (half_chord2 < 0.0) discard;
  vec3 hit = (along - sqrt(half_chord2)) * ray;
  vec3 normal = (hit - v_centre) / v_radius;
  float lambert = max(dot(normal, -ray), 0.0);  // Lambert cosine law, light at the eye
  frag_colour = vec4(v_colour * (ambient + (1.0 - ambient) * lambert), 1.0);
  vec4 clip = projection * vec4(hit, 1.0);
  gl_FragDepth = 0.5 * clip.z / clip.w + 0.5;
}
)";

const char* kMeshVertex = R"(#version 450 core
layout(location = 0) in vec3 position;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform vec4 cut_plane;
out vec3 v_view_point;
void main() {
  vec4 world = model * vec4(position, 1.0);
  gl_ClipDistance[0] = -(dot(cut_plane.xyz, world.xyz) + cut_plane.w);
  vec4 eye_space = view * world;
  v_view_point = eye_space.xyz;
  gl_Position = projection * eye_space;
}
)";

// Flat face normal from screen derivatives; Lambert cosine law, two-sided so that
// the inside of a drum is lit as well as the outside.
const char* kMeshFragment = R"(#version 450 core
in vec3 v_view_point;
uniform vec3 colour;
uniform float opacity;
uniform float ambient;
out vec4 frag_colour;
void main() {
  vec3 normal = normalize(cross(dFdx(v_view_point), dFdy(v_view_point)));
  float lambert = abs(dot(normal, normalize(-v_view_point)));
  frag_colour = vec4(colour * (ambient + (1.0 - ambient) * lambert), opacity);
}
)";

const char* kLineVertex = R"(#version 450 core
layout(location = 0) in vec3 position;
uniform mat4 view;
uniform mat4 projection;
void main() { gl_Position = projection * view * vec4(position, 1.0); }
)";

// Each segment becomes a quad `width_px` wide in screen space.
const char* kLineGeometry = R"(#version 450 core
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
uniform vec2 viewport;
uniform float width_px;
void main() {
  vec4 a = gl_in[0].gl_Position, b = gl_in[1].gl_Position;
  if (a.w <= 0.0 || b.w <= 0.0) return;
  vec2 along = (b.xy / b.w - a.xy / a.w) * viewport;
  along = length(along) > 1e-6 ? normalize(along) : vec2(1.0, 0.0);
  vec2 offset = vec2(-along.y, along.x) * width_px / viewport;
  gl_Position = vec4(a.xy + offset * a.w, a.zw); EmitVertex();
  gl_Position = vec4(a.xy - offset * a.w, a.zw); EmitVertex();
  gl_Position = vec4(b.xy + offset * b.w, b.zw); EmitVertex();
  gl_Position = vec4(b.xy - offset * b.w, b.zw); EmitVertex();
  EndPrimitive();
}
)";

const char* kLineFragment = R"(#version 450 core
uniform vec3 colour;
out vec4 frag_colour;
void main() { frag_colour = vec4(colour, 1.0); }
)";

GLuint compile(const GlApi& gl, GLenum stage, const char* source, const char* name) {
  const GLuint shader = gl.CreateShader(stage);
  gl.ShaderSource(shader, 1, &source, nullptr);
  gl.CompileShader(shader);
  GLint ok = GL_FALSE;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return shader;
  char log[2048] = {};
  gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
  gl.DeleteShader(shader);
  throw RenderError("glsl", std::string(name) + " does not compile: " + log);
}

GLuint link(const GlApi& gl, const char* name, const char* vertex, const char* fragment,
            const char* geometry = nullptr) {
  const GLuint program = gl.CreateProgram();
  GLuint shaders[3] = {compile(gl, GL_VERTEX_SHADER, vertex, name),
                       compile(gl, GL_FRAGMENT_SHADER, fragment, name),
                       geometry ? compile(gl, GL_GEOMETRY_SHADER, geometry, name) : 0};
  for (GLuint shader : shaders)
    if (shader != 0) gl.AttachShader(program, shader);
  gl.LinkProgram(program);
  for (GLuint shader : shaders)
    if (shader != 0) gl.DeleteShader(shader);
  GLint ok = GL_FALSE;
  gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok == GL_TRUE) return program;
  char log[2048] = {};
  gl.GetProgramInfoLog(program, sizeof log, nullptr, log);
  gl.DeleteProgram(program);
  throw RenderError("glsl", std::string(name) + " does not link: " + log);
}
}  // namespace

Programs build_programs(const GlApi& gl) {
  Programs programs;
  programs.sphere = link(gl, "sphere program", kSphereVertex, kSphereFragment);
  programs.mesh = link(gl, "mesh program", kMeshVertex, kMeshFragment);
  programs.line = link(gl, "line program", kLineVertex, kLineFragment, kLineGeometry);
  return programs;
}

void delete_programs(const GlApi& gl, const Programs& programs) {
  for (GLuint program : {programs.sphere, programs.mesh, programs.line})
    if (program != 0) gl.DeleteProgram(program);
}

}  // namespace wetmix::render::detail
