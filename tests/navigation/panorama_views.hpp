#pragma once

// Views cut from a wide photograph, a stand-in for a rendered path: a sideways shift of the crop
// window is a yaw of the camera, a smaller window (zoom) is forward motion.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "navigation/camera_intrinsics.hpp"

namespace minav::navigation::testing {

class PanoramaViews {
 public:
  /// Loads tests/data/navigation/panorama.png scaled by `panorama_scale` (the default halves it
  /// to 800 x 200, so 160 x 120 views are never downsampled; use 1.5 for 640 x 480 views).
  explicit PanoramaViews(int width = 160, int height = 120, double hfov_deg = 60.0,
                         double panorama_scale = 0.5)
      : camera_(CameraIntrinsics::from_hfov(width, height, hfov_deg)) {
    const std::string file = std::string(MINAV_SOURCE_DIR) + "/tests/data/navigation/panorama.png";
    const cv::Mat full = cv::imread(file, cv::IMREAD_GRAYSCALE);
    if (full.empty())
      throw std::runtime_error("cannot read " + file);
    scale_ = panorama_scale;
    cv::resize(full, panorama_, cv::Size(), panorama_scale, panorama_scale,
               panorama_scale < 1.0 ? cv::INTER_AREA : cv::INTER_CUBIC);
  }

  const CameraIntrinsics& camera() const { return camera_; }
  int panorama_width() const { return panorama_.cols; }

  /// The view of a camera looking at panorama column x0 when its heading is 0, turned by
  /// `heading_rad` (positive = left, so the window moves left and the content right) and moved
  /// forward to a zoom of `zoom` (>= 1) about the window centre. The image shift of a heading is
  /// fx * tan(heading) at zoom 1 and grows with the zoom (as if the scene came closer).
  /// x0 is in columns of the half-size panorama whatever the scale, so paths do not depend on it.
  cv::Mat view(double x0, double heading_rad, double zoom) const {
    // Panorama pixels per image pixel: the window is the image at zoom 1 for 160 x 120 views.
    const double s0 = (scale_ / 0.5) * (160.0 / camera_.width);
    const double s = s0 / zoom;
    const double xc = x0 * (scale_ / 0.5) - camera_.fx * std::tan(heading_rad) * s0;
    const double yc = 0.5 * (panorama_.rows - 1);
    cv::Matx23d m(s, 0.0, xc - camera_.cx * s, 0.0, s, yc - camera_.cy * s);
    cv::Mat out;
    cv::warpAffine(panorama_, out, m, cv::Size(camera_.width, camera_.height),
                   cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REFLECT);
    return out;
  }

 private:
  CameraIntrinsics camera_;
  cv::Mat panorama_;
  double scale_ = 0.5;
};

/// A taught path through the panorama: forward all along (zooming in from 1 to 2.2), straight,
/// then a right turn of 1 degree per frame over 43 frames, then straight again. Frame index p may
/// be fractional. The view depends only on the distance travelled (zoom) and the heading, so a
/// robot that does not turn sees the scene ahead of it grow, as it would in a real turn.
struct PanoramaPath {
  static constexpr double kDeg = std::numbers::pi / 180.0;
  static constexpr int kStraight1 = 30;
  static constexpr double kTurnRateDeg = -1.0;
  static constexpr int kTurnFrames = 43;
  static constexpr int kStraight2 = 30;
  static constexpr int kFrames = kStraight1 + kTurnFrames + kStraight2;
  static constexpr double kEndZoom = 2.2;
  double x0 = 200.0;  // panorama column seen at heading 0

  static double heading_rad(double p) {
    const double turn = std::clamp(p - kStraight1, 0.0, static_cast<double>(kTurnFrames));
    return turn * kTurnRateDeg * kDeg;
  }
  static double zoom(double p) {
    // Beyond the last taught frame the robot keeps moving forward.
    return std::pow(kEndZoom, std::max(p, 0.0) / (kFrames - 1.0));
  }
  static bool in_turn(double p) { return p >= kStraight1 && p < kStraight1 + kTurnFrames; }
};

}  // namespace minav::navigation::testing
