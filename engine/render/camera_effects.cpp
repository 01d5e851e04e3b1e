#include "engine/render/camera_effects.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace minav::render {

void apply_camera_effects(cv::Mat& image, const CameraEffects& e, std::mt19937_64& rng) {
  if (!e.enabled())
    return;
  if (image.depth() != CV_8U)
    throw std::invalid_argument("apply_camera_effects: 8-bit image");
  const int channels = image.channels();
  const double cx = 0.5 * (image.cols - 1);
  const double cy = 0.5 * (image.rows - 1);
  const double r2_corner = cx * cx + cy * cy;
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int y = 0; y < image.rows; ++y) {
    unsigned char* row = image.ptr<unsigned char>(y);
    for (int x = 0; x < image.cols; ++x) {
      const double r2 =
          r2_corner > 0.0 ? ((x - cx) * (x - cx) + (y - cy) * (y - cy)) / r2_corner : 0.0;
      const double scale = e.exposure * std::max(0.0, 1.0 - e.vignetting * r2);
      for (int c = 0; c < channels; ++c) {
        double v = row[x * channels + c] * scale;
        if (e.noise_sigma > 0.0)
          v += e.noise_sigma * noise(rng);
        v *= e.gain;
        row[x * channels + c] = static_cast<unsigned char>(std::clamp(std::lround(v), 0L, 255L));
      }
    }
  }
}

void apply_motion_blur(cv::Mat& image, const MotionBlur& b) {
  if (!b.enabled() || image.empty())
    return;
  if (image.depth() != CV_8U)
    throw std::invalid_argument("apply_motion_blur: 8-bit image");
  // The longest displacement of a pixel over the exposure: the shift plus the zoom at the corner
  // farthest from the centre.
  const double far_x = std::max(b.center_x, image.cols - 1 - b.center_x);
  const double far_y = std::max(b.center_y, image.rows - 1 - b.center_y);
  const double extent = std::abs(b.shift_px) + std::abs(b.zoom) * std::hypot(far_x, far_y);
  constexpr double kMaxSamples = 64.0;
  const int samples = static_cast<int>(std::clamp(std::ceil(extent) + 1.0, 2.0, kMaxSamples));
  cv::Mat sum = cv::Mat::zeros(image.size(), CV_32FC(image.channels()));
  cv::Mat source;
  image.convertTo(source, CV_32F);
  cv::Mat moved;
  for (int i = 0; i < samples; ++i) {
    // tau in [-1/2, 1/2]: the fraction of the exposure from its middle.
    const double tau = static_cast<double>(i) / (samples - 1) - 0.5;
    const double scale = 1.0 + b.zoom * tau;
    // Output pixel p shows the source at centre + (p - centre) / scale - shift tau.
    const double inverse = 1.0 / scale;
    const cv::Matx23d to_source(inverse, 0.0, b.center_x * (1.0 - inverse) - b.shift_px * tau, 0.0,
                                inverse, b.center_y * (1.0 - inverse));
    cv::warpAffine(source, moved, to_source, image.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                   cv::BORDER_REPLICATE);
    sum += moved;
  }
  sum.convertTo(image, image.type(), 1.0 / samples);
}

}  // namespace minav::render
