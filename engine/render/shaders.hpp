#pragma once
// GLSL 3.30 sources of the renderer, assembled with #defines per variant.
#include <string>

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

}  // namespace minav::render::internal
