#pragma once
// Optional camera effects applied to a rendered 8-bit image: motion blur, exposure, vignetting,
// sensor noise and gain. All off by default; the noise draws from the RNG the caller passes, so
// a seeded run stays reproducible.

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

/// The image motion of a camera during its exposure, centred on the instant the image shows: the
/// content moves by `shift_px` pixels to the right (a turn to the left) and is magnified by
/// 1 + `zoom` about (`center_x`, `center_y`) (the focus of expansion of a forward motion) over
/// the exposure.
struct MotionBlur {
  double shift_px = 0.0;
  double zoom = 0.0;
  double center_x = 0.0;
  double center_y = 0.0;

  [[nodiscard]] bool enabled() const { return shift_px != 0.0 || zoom != 0.0; }
};

/// Replaces a CV_8UC1 or CV_8UC3 image by its average over the motion: copies of it moved along
/// the motion from its start to its end, one per pixel of the longest displacement (at least 2,
/// at most 64), bilinear, the border repeated. Does nothing when the motion is zero.
void apply_motion_blur(cv::Mat& image, const MotionBlur& blur);

}  // namespace minav::render
