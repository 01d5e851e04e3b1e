#include "engine/render/image_stats.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

namespace minav::render {

double image_entropy_bits(const cv::Mat& gray) {
  if (gray.type() != CV_8UC1)
    throw std::invalid_argument("image_entropy_bits: CV_8UC1 expected");
  std::array<double, 256> hist{};
  for (int y = 0; y < gray.rows; ++y) {
    const unsigned char* row = gray.ptr<unsigned char>(y);
    for (int x = 0; x < gray.cols; ++x)
      hist[row[x]] += 1.0;
  }
  const double n = static_cast<double>(gray.total());
  double h = 0.0;
  for (double c : hist) {
    if (c > 0.0)
      h -= (c / n) * std::log2(c / n);
  }
  return h;
}

}  // namespace minav::render
