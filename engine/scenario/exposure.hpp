#pragma once

#include <opencv2/core/mat.hpp>

#include "engine/scenario/scenario.hpp"

namespace minav::engine {

/// A camera's exposure through one phase (scenario.camera.exposure): `auto` meters each frame's
/// mean gray level and moves the exposure of the next frame toward the one that would have given
/// the target, by the fraction 1 - exp(-period / time constant) in log exposure; `fixed` keeps
/// its value.
class ExposureControl {
 public:
  ExposureControl(const ExposureConfig& config, double frame_period_s);

  /// The exposure of the next frame.
  [[nodiscard]] double exposure() const { return exposure_; }
  /// Meters a frame taken at exposure(); `converge` moves all the way (the camera settling
  /// before a phase starts).
  void meter(const cv::Mat& gray, bool converge = false);
  /// Whether the exposure changes with what the camera sees.
  [[nodiscard]] bool automatic() const { return config_.mode == ExposureMode::kAuto; }

 private:
  ExposureConfig config_;
  double step_fraction_;
  double exposure_;
};

/// The mean gray level of an 8-bit gray image (every second row and column).
[[nodiscard]] double mean_gray(const cv::Mat& gray);

}  // namespace minav::engine
