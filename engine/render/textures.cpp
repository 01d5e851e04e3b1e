#include "engine/render/textures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace minav::render::internal {
namespace {

// llvmpipe's linear filter on 8-bit texels: a + (b - a) * w, the weight w in 1/256, rounded.
int lerp8(int a, int b, int w256) {
  return a + (((b - a) * w256 + 128) >> 8);
}

// Where each texel of the next level (max(1, n / 2) texels) samples an axis of a level of n
// texels: at its centre, mapped onto the level above, between texels i0 and i1 with the weight
// w of i1 (in 1/256, rounded), clamped to the edge. Where the level halves, stays 1 or goes from
// 3 to 1, the samples fall halfway between two texels or on one.
struct Tap {
  int i0 = 0, i1 = 0, w256 = 0;
};
std::vector<Tap> axis_taps(int n) {
  const int m = std::max(1, n / 2);
  std::vector<Tap> taps(static_cast<std::size_t>(m));
  for (int i = 0; i < m; ++i) {
    const double s = (i + 0.5) * n / m - 0.5;
    const double i0 = std::floor(s);
    const int first = static_cast<int>(i0);
    taps[static_cast<std::size_t>(i)] = {std::clamp(first, 0, n - 1),
                                         std::clamp(first + 1, 0, n - 1),
                                         static_cast<int>(std::lround((s - i0) * 256.0))};
  }
  return taps;
}

// Copies the 8-bit mipmap levels into a new R16 texture, each texel v stored as 257 v (the same
// normalized value v / 255), and leaves it bound. llvmpipe samples 8-bit formats on its packed
// four-channel path, which for one channel costs more than the per-channel float path it takes
// for R16 (about 6 % of a room frame). The values are those of the 8-bit levels; only the
// filtering arithmetic is finer.
GLuint upload_r16(const GlApi& gl, const std::vector<cv::Mat>& levels) {
  GLuint t = 0;
  gl.GenTextures(1, &t);
  gl.BindTexture(GL_TEXTURE_2D, t);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  std::vector<std::uint16_t> level16;
  for (std::size_t level = 0; level < levels.size(); ++level) {
    const cv::Mat& l8 = levels[level];
    level16.assign(l8.datastart, l8.dataend);
    for (std::uint16_t& v : level16)
      v = static_cast<std::uint16_t>(v * 257);
    gl.TexImage2D(GL_TEXTURE_2D, static_cast<GLint>(level), GL_R16, l8.cols, l8.rows, 0, GL_RED,
                  GL_UNSIGNED_SHORT, level16.data());
  }
  return t;
}

}  // namespace

std::vector<cv::Mat> computed_mipmaps(const cv::Mat& level0) {
  CV_Assert(level0.type() == CV_8UC1 && level0.isContinuous());
  std::vector<cv::Mat> levels{level0};
  cv::Mat across;  // a level filtered along x only
  while (levels.back().cols > 1 || levels.back().rows > 1) {
    const cv::Mat& src = levels.back();
    const std::vector<Tap> tx = axis_taps(src.cols);
    const std::vector<Tap> ty = axis_taps(src.rows);
    // Along x first, then along y, each rounded to 8 bits.
    across.create(src.rows, static_cast<int>(tx.size()), CV_8UC1);
    for (int y = 0; y < src.rows; ++y) {
      const std::uint8_t* in = src.ptr<std::uint8_t>(y);
      std::uint8_t* out = across.ptr<std::uint8_t>(y);
      for (std::size_t x = 0; x < tx.size(); ++x)
        out[x] = static_cast<std::uint8_t>(lerp8(in[tx[x].i0], in[tx[x].i1], tx[x].w256));
    }
    cv::Mat dst(static_cast<int>(ty.size()), across.cols, CV_8UC1);
    for (std::size_t y = 0; y < ty.size(); ++y) {
      const std::uint8_t* r0 = across.ptr<std::uint8_t>(ty[y].i0);
      const std::uint8_t* r1 = across.ptr<std::uint8_t>(ty[y].i1);
      std::uint8_t* out = dst.ptr<std::uint8_t>(static_cast<int>(y));
      for (int x = 0; x < dst.cols; ++x)
        out[x] = static_cast<std::uint8_t>(lerp8(r0[x], r1[x], ty[y].w256));
    }
    levels.push_back(dst);
  }
  return levels;
}

// R16 for gray (upload_r16) and RGBA8 for colour are llvmpipe's fast sampling formats, unlike
// RGB8 and, for one channel, R8.
GLuint upload_texture(const GlApi& gl, const cv::Mat& rgb, bool gray, GLint min_filter) {
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // Image row 0 is the top; OpenGL's t = 0 is the bottom row (assimp flips glTF's v to match).
  cv::Mat flipped;
  cv::flip(rgb, flipped, 0);

  GLuint t = 0;
  cv::Mat data;
  if (gray) {
    cv::cvtColor(flipped, data, cv::COLOR_RGB2GRAY);
    // Computed, not glGenerateMipmap: no blit shaders to compile (about 0.15 s on llvmpipe), no
    // per-level draws, and the same levels whatever the OpenGL implementation.
    const std::vector<cv::Mat> levels = computed_mipmaps(data);
    t = upload_r16(gl, levels);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_G, GL_RED);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_B, GL_RED);
  } else {
    gl.GenTextures(1, &t);
    gl.BindTexture(GL_TEXTURE_2D, t);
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
