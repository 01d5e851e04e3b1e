#pragma once

#include <opencv2/core/mat.hpp>

namespace minav::render {

/// Shannon entropy of an 8-bit gray image's histogram, in bits (0 for a uniform image, 8 at most).
[[nodiscard]] double image_entropy_bits(const cv::Mat& gray);

}  // namespace minav::render
