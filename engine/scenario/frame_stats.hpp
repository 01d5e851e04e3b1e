#pragma once

#include <opencv2/core.hpp>

namespace minav::engine {

/// What a phase's camera images were like, for spotting a scene that cannot be navigated by
/// appearance (a floor rendered as a wall, no light, a camera inside geometry) and for exposure.
struct FrameStats {
  int frames = 0;
  double saturated_sum = 0.0;  ///< Sum over frames of the fraction of pixels at 255.
  double black_sum = 0.0;      ///< Sum over frames of the fraction of pixels at 0.
  int flat_frames = 0;         ///< Frames whose two most common gray levels hold >= 90 %.
  double exposure_sum = 0.0;   ///< The camera's exposure of each frame, summed.
  double exposure_min = 0.0;
  double exposure_max = 0.0;

  /// Adds one 8-bit gray frame (a sample of its pixels: every second row and column) taken at
  /// `exposure`.
  void add(const cv::Mat& gray, double exposure);
  [[nodiscard]] double exposure_mean() const { return frames > 0 ? exposure_sum / frames : 0; }
  [[nodiscard]] double saturated_fraction() const {
    return frames > 0 ? saturated_sum / frames : 0;
  }
  [[nodiscard]] double black_fraction() const { return frames > 0 ? black_sum / frames : 0; }
  [[nodiscard]] double flat_fraction() const {
    return frames > 0 ? static_cast<double>(flat_frames) / frames : 0.0;
  }
};

}  // namespace minav::engine
