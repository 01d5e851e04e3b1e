#pragma once

#include <opencv2/core/mat.hpp>
#include <vector>

#include "engine/render/gl_api.hpp"

namespace minav::render::internal {

/// Uploads an 8-bit RGB image as a mipmapped, repeating 2-D texture and returns it (bound):
/// single-channel luminance for gray renders (0.299 R + 0.587 G + 0.114 B, the weights of the
/// output conversion; exact for white lights), its levels from computed_mipmaps(), stored as
/// R16; RGBA8 with glGenerateMipmap for colour renders. `min_filter` is the minification filter
/// (a GL_*_MIPMAP_* value).
GLuint upload_texture(const GlApi& gl, const cv::Mat& rgb, bool gray, GLint min_filter);

/// The mipmap levels of an 8-bit single-channel image, level 0 first, down to 1 x 1 (each level
/// max(1, size / 2) of the one above): each texel is the bilinear sample of the level above at
/// its centre, along x then y, with weights in 1/256 and each step rounded to 8 bits. Where
/// every level halves, stays 1 or goes from 3 to 1 (powers of two, and three times them), these
/// are the bytes of llvmpipe's glGenerateMipmap. For other sizes some texels differ from them by
/// one gray level (its blit's coordinates are single-precision): 2 in 100 000 at most in the
/// shipped worlds' textures.
[[nodiscard]] std::vector<cv::Mat> computed_mipmaps(const cv::Mat& level0);

}  // namespace minav::render::internal
