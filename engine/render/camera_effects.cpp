#include "engine/render/camera_effects.hpp"

#include <algorithm>
#include <cmath>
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

}  // namespace minav::render
