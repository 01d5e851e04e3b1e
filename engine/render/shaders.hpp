#pragma once
// GLSL 3.30 sources of the renderer, assembled with #defines per variant, and their programs.
#include <cstdint>
#include <string>

#include "engine/render/gl_api.hpp"

namespace minav::render::internal {

inline constexpr int kMaxLights = 32;

/// Vertex and fragment sources for one variant.
struct ShaderVariant {
  bool per_fragment_lighting = false;
  /// Static geometry whose lighting was computed at load (attributes 3 and 4: the light on
  /// the front and on the back face); only the lighting scale is applied per frame.
  bool baked_lighting = false;
  bool emissive = false;
  /// The base colour has a texture (else the constant factor alone, no sampling).
  bool base_texture = true;
  /// Emissive materials: the emissive colour has a texture.
  bool emissive_texture = true;
  bool gray = true;
};

[[nodiscard]] std::string vertex_shader_source(const ShaderVariant& v);
[[nodiscard]] std::string fragment_shader_source(const ShaderVariant& v);

/// A linked program and its uniform locations (-1: not used by the variant).
struct Program {
  GLuint id = 0;
  GLint view_proj = -1, model = -1, eye = -1, num_lights = -1, light_pos = -1, light_color = -1,
        light_dir = -1, light_params = -1, ambient = -1, lighting_scale = -1, base_color = -1,
        emissive = -1, base_texture = -1, emissive_texture = -1;
  std::uint64_t frame = 0;  ///< The frame whose per-frame uniforms it holds (set by the renderer).
};

/// Compiles and links a variant in the current context, its samplers on texture units 0 (base)
/// and 1 (emissive); throws std::runtime_error with the compiler's log on failure.
[[nodiscard]] Program link_program(const GlApi& gl, const ShaderVariant& v);

}  // namespace minav::render::internal
