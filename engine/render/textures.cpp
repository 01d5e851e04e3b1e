#include "engine/render/textures.hpp"

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace minav::render::internal {
namespace {

// A copy of the bound R8 texture's mipmap chain as R16, each texel v stored as 257 v (the same
// normalized value v / 255), bound on return. llvmpipe samples 8-bit formats on its packed
// four-channel path, which for one channel costs more than the per-channel float path it takes
// for R16 (about 6 % of a room frame). The levels are the ones OpenGL generated for R8, so the
// sampled values stay those of the 8-bit texture; only the filtering arithmetic is finer.
GLuint widen_to_r16(const GlApi& gl, GLuint r8) {
  GLuint t = 0;
  gl.GenTextures(1, &t);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  std::vector<std::uint8_t> level8;
  std::vector<std::uint16_t> level16;
  for (GLint level = 0;; ++level) {
    gl.BindTexture(GL_TEXTURE_2D, r8);
    GLint w = 0, h = 0;
    gl.GetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_WIDTH, &w);
    gl.GetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_HEIGHT, &h);
    if (w == 0 || h == 0)
      break;
    level8.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    gl.GetTexImage(GL_TEXTURE_2D, level, GL_RED, GL_UNSIGNED_BYTE, level8.data());
    level16.assign(level8.begin(), level8.end());
    for (std::uint16_t& v : level16)
      v = static_cast<std::uint16_t>(v * 257);
    gl.BindTexture(GL_TEXTURE_2D, t);
    gl.TexImage2D(GL_TEXTURE_2D, level, GL_R16, w, h, 0, GL_RED, GL_UNSIGNED_SHORT, level16.data());
    if (w == 1 && h == 1)
      break;
  }
  gl.BindTexture(GL_TEXTURE_2D, t);
  return t;
}

}  // namespace

// R16 for gray (widen_to_r16) and RGBA8 for colour are llvmpipe's fast sampling formats, unlike
// RGB8 and, for one channel, R8.
GLuint upload_texture(const GlApi& gl, const cv::Mat& rgb, bool gray, GLint min_filter) {
  GLuint t = 0;
  gl.GenTextures(1, &t);
  gl.BindTexture(GL_TEXTURE_2D, t);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // Image row 0 is the top; OpenGL's t = 0 is the bottom row (assimp flips glTF's v to match).
  cv::Mat flipped;
  cv::flip(rgb, flipped, 0);

  cv::Mat data;
  if (gray) {
    cv::cvtColor(flipped, data, cv::COLOR_RGB2GRAY);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, data.cols, data.rows, 0, GL_RED, GL_UNSIGNED_BYTE,
                  data.data);
    gl.GenerateMipmap(GL_TEXTURE_2D);
    const GLuint r8 = t;
    t = widen_to_r16(gl, r8);
    gl.DeleteTextures(1, &r8);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_G, GL_RED);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_B, GL_RED);
  } else {
    cv::cvtColor(flipped, data, cv::COLOR_RGB2RGBA);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, data.cols, data.rows, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                  data.data);
    gl.GenerateMipmap(GL_TEXTURE_2D);
  }
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min_filter);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  return t;
}

}  // namespace minav::render::internal
