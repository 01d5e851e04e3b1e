#pragma once
// Optional camera effects applied to a rendered 8-bit image: exposure, vignetting, sensor
// noise and gain. All off by default; the noise draws from the RNG the caller passes, so a
// seeded run stays reproducible.

#include <opencv2/core/mat.hpp>
#include <random>

namespace minav::render {

struct CameraEffects {
  double exposure = 1.0;     ///< Multiplies the scene brightness before noise.
  double vignetting = 0.0;   ///< Brightness falls as 1 - vignetting * r^2 (r = 1 at a corner).
  double noise_sigma = 0.0;  ///< Gaussian sensor noise, gray levels (before gain).
  double gain = 1.0;         ///< Multiplies signal and noise.

  [[nodiscard]] bool enabled() const {
    return exposure != 1.0 || vignetting != 0.0 || noise_sigma != 0.0 || gain != 1.0;
  }
};

/// Applies the effects in place to a CV_8UC1 or CV_8UC3 image; does nothing when all are off
/// (and then draws nothing from rng).
void apply_camera_effects(cv::Mat& image, const CameraEffects& effects, std::mt19937_64& rng);

}  // namespace minav::render
