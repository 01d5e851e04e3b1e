#include "engine/scenario/frame_stats.hpp"

#include <algorithm>
#include <array>
#include <cstdint>

namespace minav::engine {

void FrameStats::add(const cv::Mat& gray, double exposure) {
  if (gray.empty() || gray.type() != CV_8UC1)
    return;
  std::array<std::uint32_t, 256> counts{};
  std::uint32_t n = 0;
  for (int r = 0; r < gray.rows; r += 2) {
    const std::uint8_t* row = gray.ptr<std::uint8_t>(r);
    for (int c = 0; c < gray.cols; c += 2) {
      ++counts[row[c]];
      ++n;
    }
  }
  if (n == 0)
    return;
  std::array<std::uint32_t, 256> sorted = counts;
  std::partial_sort(sorted.begin(), sorted.begin() + 2, sorted.end(), std::greater<>());
  exposure_min = frames == 0 ? exposure : std::min(exposure_min, exposure);
  exposure_max = frames == 0 ? exposure : std::max(exposure_max, exposure);
  exposure_sum += exposure;
  ++frames;
  saturated_sum += static_cast<double>(counts[255]) / n;
  black_sum += static_cast<double>(counts[0]) / n;
  if (sorted[0] + sorted[1] >= 0.9 * n)
    ++flat_frames;
}

}  // namespace minav::engine
