#pragma once
// The camera's sensor between the renderer and the image a phase hands on (scenario.camera):
// motion blur from the robot's velocity during the exposure, then vignetting, noise and gain.

#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>
#include <random>

#include "engine/physics/drive_model.hpp"
#include "engine/render/camera.hpp"
#include "engine/render/camera_effects.hpp"
#include "engine/scenario/scenario.hpp"

namespace minav::engine {

/// The scene depth the motion blur of a forward motion is computed for: a point at depth Z and r
/// pixels from the focus of expansion moves r v t / Z pixels during an exposure t, and the
/// renderer gives no depth, so every point is taken at this depth (a room's walls; nearer ones
/// blur more, farther ones less).
inline constexpr double kMotionBlurDepthM = 2.0;

/// The sensor effects of a scenario's camera. With every effect off (the default) the image is
/// the renderer's, byte for byte, and nothing is drawn from the RNG.
class CameraSensor {
 public:
  /// `camera`: the intrinsics; `X_RC`: the camera's optical frame in the robot frame.
  CameraSensor(const CameraConfig& config, const render::PinholeCamera& camera,
               const Eigen::Isometry3d& X_RC);

  /// Whether any effect is on.
  [[nodiscard]] bool enabled() const { return blur_strength_ > 0.0 || effects_.enabled(); }
  /// Whether apply_sensor() draws from its RNG (sensor noise is on).
  [[nodiscard]] bool draws_random() const { return effects_.noise_sigma > 0.0; }

  /// The motion blur of a frame taken while the robot base moves at `velocity` (forward speed,
  /// yaw rate): rotation gives a horizontal image motion of f * omega * t_exp pixels, forward
  /// motion a radial one about the focus of expansion (kMotionBlurDepthM), both times the
  /// strength.
  [[nodiscard]] render::MotionBlur motion_blur(const BodyVelocity& velocity) const;
  /// Blurs `image` (8-bit) by motion_blur(velocity); nothing when the blur is off.
  void apply_blur(cv::Mat& image, const BodyVelocity& velocity) const;
  /// Vignetting, noise (from `rng`) and gain on `image`, in that order; nothing when all are off.
  void apply_sensor(cv::Mat& image, std::mt19937_64& rng) const;

 private:
  render::CameraEffects effects_;
  double blur_strength_ = 0.0;
  double exposure_time_s_ = 0.0;
  double fx_ = 0.0;
  Eigen::Vector3d yaw_axis_C_;  // the robot's z axis in the camera frame
  double foe_x_ = 0.0;          // focus of expansion of a forward motion, pixels
  double foe_y_ = 0.0;
  bool forward_visible_ = false;  // the forward direction is in front of the camera
};

}  // namespace minav::engine
