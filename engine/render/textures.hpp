#pragma once

#include <opencv2/core/mat.hpp>
#include <vector>

#include "engine/render/gl_api.hpp"

namespace minav::render::internal {

/// Uploads an 8-bit RGB image as a mipmapped, repeating 2-D texture and returns it (bound):
/// single-channel luminance for gray renders (0.299 R + 0.587 G + 0.114 B, the weights of the
/// output conversion; exact for white lights), mipmapped as R8 and stored as R16; RGBA8 for
/// colour renders. `min_filter` is the minification filter (a GL_*_MIPMAP_* value). With
/// compute_mipmaps, the gray levels come from computed_mipmaps() where it covers the size,
/// else from glGenerateMipmap: pass computed_mipmaps_match().
GLuint upload_texture(const GlApi& gl, const cv::Mat& rgb, bool gray, GLint min_filter,
                      bool compute_mipmaps);

/// The mipmap levels of an 8-bit single-channel image (level 0 first, down to 1 x 1) as
/// llvmpipe's glGenerateMipmap builds them: each texel of a level is the bilinear sample of the
/// level above at its centre, along x then y, each step rounded to 8 bits. Covers the sizes
/// whose every level halves, stays 1 or goes from 3 to 1 (powers of two, and three times
/// them), where those samples fall halfway between texels or on one; false, with `levels`
/// empty, for the others.
[[nodiscard]] bool computed_mipmaps(const cv::Mat& level0, std::vector<cv::Mat>& levels);

/// The mipmap levels that glGenerateMipmap builds for an 8-bit single-channel image, read back
/// (needs a current context).
[[nodiscard]] std::vector<cv::Mat> generated_mipmaps(const GlApi& gl, const cv::Mat& level0);

/// Whether computed_mipmaps() gives this OpenGL implementation's bytes, on two small noise
/// images that go through every reduction it covers.
[[nodiscard]] bool computed_mipmaps_match(const GlApi& gl);

}  // namespace minav::render::internal
