#pragma once

#include <opencv2/core/mat.hpp>

#include "engine/render/gl_api.hpp"

namespace minav::render::internal {

/// Uploads an 8-bit RGB image as a mipmapped, repeating 2-D texture and returns it (bound):
/// single-channel luminance for gray renders (0.299 R + 0.587 G + 0.114 B, the weights of the
/// output conversion; exact for white lights), mipmapped as R8 and stored as R16; RGBA8 for
/// colour renders. `min_filter` is the minification filter (a GL_*_MIPMAP_* value).
GLuint upload_texture(const GlApi& gl, const cv::Mat& rgb, bool gray, GLint min_filter);

}  // namespace minav::render::internal
