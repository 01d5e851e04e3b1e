#include "engine/scenario/exposure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace minav::engine {

double mean_gray(const cv::Mat& gray) {
  if (gray.empty() || gray.type() != CV_8UC1)
    return 0.0;
  std::uint64_t sum = 0;
  std::uint64_t n = 0;
  for (int r = 0; r < gray.rows; r += 2) {
    const std::uint8_t* row = gray.ptr<std::uint8_t>(r);
    for (int c = 0; c < gray.cols; c += 2) {
      sum += row[c];
      ++n;
    }
  }
  return n > 0 ? static_cast<double>(sum) / static_cast<double>(n) : 0.0;
}

ExposureControl::ExposureControl(const ExposureConfig& config, double frame_period_s)
    : config_(config),
      step_fraction_(1.0 - std::exp(-frame_period_s / config.time_constant_s)),
      exposure_(config.mode == ExposureMode::kFixed ? config.value : 1.0) {}

void ExposureControl::meter(const cv::Mat& gray, bool converge) {
  if (config_.mode != ExposureMode::kAuto)
    return;
  // A black frame (no light at all) says nothing of the exposure that would fit: one gray level
  // keeps the step finite and the range bounds it.
  const double measured = std::max(1.0, mean_gray(gray));
  const double step = converge ? 1.0 : step_fraction_;
  exposure_ = std::clamp(exposure_ * std::pow(config_.target_gray / measured, step), config_.min,
                         config_.max);
}

}  // namespace minav::engine
