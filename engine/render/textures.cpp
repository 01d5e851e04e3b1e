#include "engine/render/textures.hpp"

#include <algorithm>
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

// How one axis of a level of n texels reduces to the next (max(1, n / 2) texels) where the
// bilinear sample that glGenerateMipmap's blit takes at each texel's centre falls exactly
// halfway between two texels or on one: destination texel i mixes texels first + step * i and
// the next one with the weight w (in 1/256). False for the other sizes, whose weights depend on
// the implementation's coordinate arithmetic.
struct AxisReduction {
  int first = 0, step = 0, w256 = 0;
};
bool axis_reduction(int n, AxisReduction& r) {
  if (n % 2 == 0) {
    r = {0, 2, 128};  // texel pairs, sampled halfway
  } else if (n == 1) {
    r = {0, 0, 0};  // the texel itself
  } else if (n == 3) {
    r = {1, 0, 0};  // one texel: the centre one
  } else {
    return false;
  }
  return true;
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

bool computed_mipmaps(const cv::Mat& level0, std::vector<cv::Mat>& levels) {
  CV_Assert(level0.type() == CV_8UC1 && level0.isContinuous());
  levels.assign(1, level0);
  while (levels.back().cols > 1 || levels.back().rows > 1) {
    const cv::Mat& src = levels.back();
    AxisReduction rx, ry;
    if (!axis_reduction(src.cols, rx) || !axis_reduction(src.rows, ry)) {
      levels.clear();
      return false;
    }
    cv::Mat dst(std::max(1, src.rows / 2), std::max(1, src.cols / 2), CV_8UC1);
    // Along x first, then along y, each rounded to 8 bits like the blit's filter.
    for (int y = 0; y < dst.rows; ++y) {
      const int y0 = ry.first + ry.step * y;
      const std::uint8_t* r0 = src.ptr<std::uint8_t>(y0);
      const std::uint8_t* r1 = src.ptr<std::uint8_t>(std::min(y0 + 1, src.rows - 1));
      std::uint8_t* out = dst.ptr<std::uint8_t>(y);
      for (int x = 0; x < dst.cols; ++x) {
        const int x0 = rx.first + rx.step * x;
        const int x1 = std::min(x0 + 1, src.cols - 1);
        const int top = lerp8(r0[x0], r0[x1], rx.w256);
        const int bottom = lerp8(r1[x0], r1[x1], rx.w256);
        out[x] = static_cast<std::uint8_t>(lerp8(top, bottom, ry.w256));
      }
    }
    levels.push_back(dst);
  }
  return true;
}

bool computed_mipmaps_match(const GlApi& gl) {
  // Noise whose levels go through every reduction computed_mipmaps() covers.
  std::uint32_t state = 12345;
  for (const cv::Size size : {cv::Size(96, 64), cv::Size(2, 12)}) {
    cv::Mat noise(size, CV_8UC1);
    for (std::size_t i = 0; i < noise.total(); ++i) {
      state = state * 1664525u + 1013904223u;
      noise.data[i] = static_cast<std::uint8_t>(state >> 24);
    }
    std::vector<cv::Mat> computed;
    if (!computed_mipmaps(noise, computed))
      return false;
    const std::vector<cv::Mat> generated = generated_mipmaps(gl, noise);
    if (computed.size() != generated.size())
      return false;
    for (std::size_t l = 0; l < computed.size(); ++l) {
      if (computed[l].size() != generated[l].size() ||
          cv::norm(computed[l], generated[l], cv::NORM_INF) != 0.0)
        return false;
    }
  }
  return true;
}

std::vector<cv::Mat> generated_mipmaps(const GlApi& gl, const cv::Mat& level0) {
  CV_Assert(level0.type() == CV_8UC1 && level0.isContinuous());
  GLuint t = 0;
  gl.GenTextures(1, &t);
  gl.BindTexture(GL_TEXTURE_2D, t);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, level0.cols, level0.rows, 0, GL_RED, GL_UNSIGNED_BYTE,
                level0.data);
  gl.GenerateMipmap(GL_TEXTURE_2D);
  std::vector<cv::Mat> levels;
  for (GLint level = 0;; ++level) {
    GLint w = 0, h = 0;
    gl.GetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_WIDTH, &w);
    gl.GetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_HEIGHT, &h);
    if (w == 0 || h == 0)
      break;
    cv::Mat l8(h, w, CV_8UC1);
    gl.GetTexImage(GL_TEXTURE_2D, level, GL_RED, GL_UNSIGNED_BYTE, l8.data);
    levels.push_back(l8);
    if (w == 1 && h == 1)
      break;
  }
  gl.DeleteTextures(1, &t);
  return levels;
}

// R16 for gray (upload_r16) and RGBA8 for colour are llvmpipe's fast sampling formats, unlike
// RGB8 and, for one channel, R8.
GLuint upload_texture(const GlApi& gl, const cv::Mat& rgb, bool gray, GLint min_filter,
                      bool compute_mipmaps) {
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // Image row 0 is the top; OpenGL's t = 0 is the bottom row (assimp flips glTF's v to match).
  cv::Mat flipped;
  cv::flip(rgb, flipped, 0);

  GLuint t = 0;
  cv::Mat data;
  if (gray) {
    cv::cvtColor(flipped, data, cv::COLOR_RGB2GRAY);
    // The levels glGenerateMipmap builds, computed here where they are the same bytes (about
    // 10 ms less per texture on llvmpipe).
    std::vector<cv::Mat> levels;
    if (!compute_mipmaps || !computed_mipmaps(data, levels))
      levels = generated_mipmaps(gl, data);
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
