#include "engine/scenario/camera_sensor.hpp"

namespace minav::engine {

CameraSensor::CameraSensor(const CameraConfig& config, const render::PinholeCamera& camera,
                           const Eigen::Isometry3d& X_RC)
    : blur_strength_(config.motion_blur.strength),
      exposure_time_s_(config.exposure_time_s),
      fx_(camera.fx) {
  effects_.vignetting = config.vignetting;
  effects_.noise_sigma = config.noise_sigma;
  effects_.gain = config.gain;
  const Eigen::Matrix3d R_CR = X_RC.rotation().transpose();
  yaw_axis_C_ = R_CR * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d forward_C = R_CR * Eigen::Vector3d::UnitX();
  forward_visible_ = forward_C.z() > 1e-9;
  foe_x_ = camera.cx;
  foe_y_ = camera.cy;
  if (forward_visible_) {
    foe_x_ = camera.fx * forward_C.x() / forward_C.z() + camera.cx;
    foe_y_ = camera.fy * forward_C.y() / forward_C.z() + camera.cy;
  }
}

render::MotionBlur CameraSensor::motion_blur(const BodyVelocity& velocity) const {
  render::MotionBlur blur;
  if (blur_strength_ <= 0.0)
    return blur;
  const double t = blur_strength_ * exposure_time_s_;
  // A yaw rate omega turns the camera about the robot's z axis: at the principal point the image
  // moves by -fx * Omega_C.y per second (Omega_C = omega * z_R in the camera frame), to the right
  // for a left turn.
  blur.shift_px = -fx_ * velocity.omega_radps * yaw_axis_C_.y() * t;
  if (forward_visible_)
    blur.zoom = velocity.v_mps * t / kMotionBlurDepthM;
  blur.center_x = foe_x_;
  blur.center_y = foe_y_;
  return blur;
}

void CameraSensor::apply_blur(cv::Mat& image, const BodyVelocity& velocity) const {
  if (blur_strength_ > 0.0)
    render::apply_motion_blur(image, motion_blur(velocity));
}

void CameraSensor::apply_sensor(cv::Mat& image, std::mt19937_64& rng) const {
  render::apply_camera_effects(image, effects_, rng);
}

}  // namespace minav::engine
