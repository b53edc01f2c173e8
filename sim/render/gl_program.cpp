#include "sim/render/gl_program.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>

#include <string>

#include "sim/render/render_error.h"

namespace handover::sim::detail {
namespace {

// Lighting per vertex (Gouraud): on llvmpipe every per-pixel instruction costs ~0.1 ms per
// frame, per-pixel Lambert+Blinn-Phong cost ~3 ms. Boxes (flat faces, directional light) shade
// exactly the same; spheres and cylinders are tessellated finely enough. Per-instance
// attributes instead of uniforms allow one draw call per (shape, textured, depth) group.
constexpr const char* kVertexShader = R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in float a_texture_weight;
layout(location = 4) in mat4 i_model_view;
layout(location = 8) in mat3 i_normal_matrix;
layout(location = 11) in vec4 i_albedo_specular;
layout(location = 12) in float i_layer;
uniform mat4 u_projection;
uniform vec3 u_ambient;
uniform vec3 u_key;
uniform vec3 u_to_light;
#ifdef TEXTURED
noperspective out vec3 v_base;      // Untextured part of the colour: lit·(1 − w) + specular.
noperspective out vec3 v_textured;  // lit·w, multiplied with the texel.
out vec2 v_uv;
flat out float v_layer;
#else
noperspective out vec3 v_colour;
#endif
void main() {
  vec4 p = i_model_view * vec4(a_position, 1.0);
  vec3 n = normalize(i_normal_matrix * a_normal);
  float lambert = dot(n, u_to_light);
  vec3 h = normalize(u_to_light - normalize(p.xyz));
  float s = max(dot(n, h), 0.0);
  s *= s; s *= s; s *= s; s *= s; s *= s;  // Blinn-Phong exponent 32 without pow().
  vec3 lit = i_albedo_specular.rgb * (u_ambient + u_key * max(lambert, 0.0));
  vec3 specular = lambert > 0.0 ? u_key * (s * i_albedo_specular.a) : vec3(0.0);
#ifdef TEXTURED
  v_base = lit * (1.0 - a_texture_weight) + specular;
  v_textured = lit * a_texture_weight;
  v_uv = a_uv;
  v_layer = i_layer;
#else
  v_colour = lit + specular;
#endif
  gl_Position = u_projection * p;
}
)";

// Two programs rather than a branch on a uniform: llvmpipe pays for the texture fetch code even
// when the branch is never taken (~4 ms per frame measured). Every varying is interpolated per
// pixel, so the lighting arrives pre-combined (3 floats untextured, 6 + uv textured), without
// perspective correction (Gouraud colour; measurably cheaper, invisible at these triangle
// sizes); depth comes from the depth buffer.
constexpr const char* kFragmentShader = R"(
#ifdef TEXTURED
noperspective in vec3 v_base;
noperspective in vec3 v_textured;
in vec2 v_uv;
flat in float v_layer;
uniform sampler2DArray u_texture;
#else
noperspective in vec3 v_colour;
#endif
layout(location = 0) out vec4 o_colour;
void main() {
#ifdef TEXTURED
  o_colour = vec4(v_base + v_textured * texture(u_texture, vec3(v_uv, v_layer)).rgb, 1.0);
#else
  o_colour = vec4(v_colour, 1.0);
#endif
}
)";

GLuint compile(GLenum type, bool textured, const char* body) {
  const std::string source =
      std::string("#version 450 core\n") + (textured ? "#define TEXTURED\n" : "") + body;
  const char* text = source.c_str();
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[2048] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    glDeleteShader(shader);
    throw RenderError(std::string("GL: shader compile failed: ") + log);
  }
  return shader;
}

}  // namespace

GlProgram buildProgram(bool textured) {
  const GLuint vs = compile(GL_VERTEX_SHADER, textured, kVertexShader);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, textured, kFragmentShader);
  GlProgram p;
  p.id = glCreateProgram();
  glAttachShader(p.id, vs);
  glAttachShader(p.id, fs);
  glLinkProgram(p.id);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(p.id, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[2048] = {};
    glGetProgramInfoLog(p.id, sizeof log, nullptr, log);
    glDeleteProgram(p.id);
    throw RenderError(std::string("GL: program link failed: ") + log);
  }
  p.u_projection = glGetUniformLocation(p.id, "u_projection");
  p.u_ambient = glGetUniformLocation(p.id, "u_ambient");
  p.u_key = glGetUniformLocation(p.id, "u_key");
  p.u_to_light = glGetUniformLocation(p.id, "u_to_light");
  p.u_texture = glGetUniformLocation(p.id, "u_texture");
  return p;
}

}  // namespace handover::sim::detail
