#include "engine/render/shaders.hpp"

#include <array>
#include <stdexcept>

namespace minav::render::internal {
namespace {

std::string header(const ShaderVariant& v) {
  std::string s = "#version 330 core\n#define MAX_LIGHTS " + std::to_string(kMaxLights) + "\n";
  if (v.per_fragment_lighting)
    s += "#define PER_FRAGMENT_LIGHTING 1\n";
  if (v.emissive)
    s += "#define EMISSIVE 1\n";
  if (v.gray)
    s += "#define GRAY 1\n";
  if (v.base_texture)
    s += "#define BASE_TEXTURE 1\n";
  if (v.emissive_texture)
    s += "#define EMISSIVE_TEXTURE 1\n";
  // Gray with per-vertex lighting: the texture is gray (one channel replicated), so the
  // luminance of albedo * light factors into texture * (luminance of base colour * light),
  // a single interpolated value instead of three.
  if (v.gray && !v.per_fragment_lighting)
    s += "#define GRAY_SCALAR 1\n";
  return s;
}

// Diffuse lighting: ambient + point/spot lights with inverse-square falloff, optional range
// window (glTF's recommendation) and smooth spot cones. Two-sided: normals face the viewer.
constexpr const char* kLighting = R"(
uniform int u_num_lights;
uniform vec3 u_light_pos[MAX_LIGHTS];
uniform vec3 u_light_color[MAX_LIGHTS];
uniform vec3 u_light_dir[MAX_LIGHTS];
uniform vec4 u_light_params[MAX_LIGHTS];  // cos inner, cos outer, range (0: none), unused
uniform float u_ambient;
uniform float u_lighting_scale;
uniform vec3 u_eye;
vec3 lighting(vec3 p, vec3 n) {
  if (dot(n, u_eye - p) < 0.0) n = -n;
  vec3 sum = vec3(u_ambient);
  for (int i = 0; i < u_num_lights; ++i) {
    vec3 d = u_light_pos[i] - p;
    float d2 = max(dot(d, d), 1e-4);
    vec3 l = d * inversesqrt(d2);
    float k = max(dot(n, l), 0.0) / d2;
    vec4 q = u_light_params[i];
    if (q.y > -1.5) {
      float c = dot(-l, u_light_dir[i]);
      k *= smoothstep(q.y, q.x, c);
    }
    if (q.z > 0.0) {
      float r = d2 / (q.z * q.z);
      float w = clamp(1.0 - r * r, 0.0, 1.0);
      k *= w * w;
    }
    sum += k * u_light_color[i];
  }
  return sum * u_lighting_scale;
}
)";

constexpr const char* kVertexBody = R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
#ifdef BAKED_LIGHTING
layout(location = 3) in vec3 a_light_front;
layout(location = 4) in vec3 a_light_back;
uniform vec3 u_eye;
uniform float u_lighting_scale;
#endif
uniform mat4 u_view_proj;
uniform mat4 u_model;
out vec2 v_uv;
#if defined(PER_FRAGMENT_LIGHTING)
out vec3 v_position;
out vec3 v_normal;
#elif defined(GRAY_SCALAR)
uniform vec3 u_base_color;
out float v_gray;
#else
out vec3 v_light;
#endif
void main() {
  vec4 p = u_model * vec4(a_position, 1.0);
  vec3 n = normalize(mat3(u_model) * a_normal);
  v_uv = a_uv;
#if defined(PER_FRAGMENT_LIGHTING)
  v_position = p.xyz;
  v_normal = n;
#else
#if defined(BAKED_LIGHTING)
  vec3 light = (dot(n, u_eye - p.xyz) >= 0.0 ? a_light_front : a_light_back) * u_lighting_scale;
#else
  vec3 light = lighting(p.xyz, n);
#endif
#if defined(GRAY_SCALAR)
  v_gray = dot(u_base_color * light, vec3(0.299, 0.587, 0.114));
#else
  v_light = light;
#endif
#endif
  gl_Position = u_view_proj * p;
}
)";

constexpr const char* kFragmentBody = R"(
in vec2 v_uv;
#if defined(PER_FRAGMENT_LIGHTING)
in vec3 v_position;
in vec3 v_normal;
#elif defined(GRAY_SCALAR)
in float v_gray;
#else
in vec3 v_light;
#endif
uniform sampler2D u_base_texture;
uniform vec3 u_base_color;
#ifdef EMISSIVE
uniform sampler2D u_emissive_texture;
uniform vec3 u_emissive;
#endif
out vec4 o_color;
void main() {
#if defined(GRAY_SCALAR)
#ifdef BASE_TEXTURE
  float g = texture(u_base_texture, v_uv).r * v_gray;
#else
  float g = v_gray;
#endif
#ifdef EMISSIVE
  float e = dot(u_emissive, vec3(0.299, 0.587, 0.114));
#ifdef EMISSIVE_TEXTURE
  e *= texture(u_emissive_texture, v_uv).r;
#endif
  g += e;
#endif
  o_color = vec4(g, g, g, 1.0);
#else
#ifdef PER_FRAGMENT_LIGHTING
  vec3 light = lighting(v_position, normalize(v_normal));
#else
  vec3 light = v_light;
#endif
#ifdef BASE_TEXTURE
  vec3 c = u_base_color * texture(u_base_texture, v_uv).rgb * light;
#else
  vec3 c = u_base_color * light;
#endif
#ifdef EMISSIVE
#ifdef EMISSIVE_TEXTURE
  c += u_emissive * texture(u_emissive_texture, v_uv).rgb;
#else
  c += u_emissive;
#endif
#endif
#ifdef GRAY
  o_color = vec4(vec3(dot(c, vec3(0.299, 0.587, 0.114))), 1.0);
#else
  o_color = vec4(c, 1.0);
#endif
#endif
}
)";

GLuint compile(const GlApi& gl, GLenum type, const std::string& source) {
  const GLuint s = gl.CreateShader(type);
  const char* text = source.c_str();
  gl.ShaderSource(s, 1, &text, nullptr);
  gl.CompileShader(s);
  GLint ok = 0;
  gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    std::array<char, 4096> log{};
    gl.GetShaderInfoLog(s, static_cast<GLsizei>(log.size()), nullptr, log.data());
    throw std::runtime_error(std::string("GLSL compile error: ") + log.data());
  }
  return s;
}

}  // namespace

std::string vertex_shader_source(const ShaderVariant& v) {
  std::string s = header(v);
  if (!v.per_fragment_lighting)
    s += kLighting;
  return s + kVertexBody;
}

std::string fragment_shader_source(const ShaderVariant& v) {
  std::string s = header(v);
  if (v.per_fragment_lighting)
    s += kLighting;
  return s + kFragmentBody;
}

Program link_program(const GlApi& gl, const ShaderVariant& v) {
  Program p;
  p.id = gl.CreateProgram();
  const GLuint vs = compile(gl, GL_VERTEX_SHADER, vertex_shader_source(v));
  const GLuint fs = compile(gl, GL_FRAGMENT_SHADER, fragment_shader_source(v));
  gl.AttachShader(p.id, vs);
  gl.AttachShader(p.id, fs);
  gl.LinkProgram(p.id);
  gl.DeleteShader(vs);
  gl.DeleteShader(fs);
  GLint ok = 0;
  gl.GetProgramiv(p.id, GL_LINK_STATUS, &ok);
  if (!ok) {
    std::array<char, 4096> log{};
    gl.GetProgramInfoLog(p.id, static_cast<GLsizei>(log.size()), nullptr, log.data());
    throw std::runtime_error(std::string("GLSL link error: ") + log.data());
  }
  auto loc = [&](const char* name) { return gl.GetUniformLocation(p.id, name); };
  p.view_proj = loc("u_view_proj");
  p.model = loc("u_model");
  p.eye = loc("u_eye");
  p.num_lights = loc("u_num_lights");
  p.light_pos = loc("u_light_pos");
  p.light_color = loc("u_light_color");
  p.light_dir = loc("u_light_dir");
  p.light_params = loc("u_light_params");
  p.ambient = loc("u_ambient");
  p.lighting_scale = loc("u_lighting_scale");
  p.base_color = loc("u_base_color");
  p.emissive = loc("u_emissive");
  p.base_texture = loc("u_base_texture");
  p.emissive_texture = loc("u_emissive_texture");
  gl.UseProgram(p.id);
  gl.Uniform1i(p.base_texture, 0);
  if (p.emissive_texture >= 0)
    gl.Uniform1i(p.emissive_texture, 1);
  return p;
}

}  // namespace minav::render::internal
