#include "engine/physics/odometry.hpp"

#include <cmath>
#include <numbers>

namespace minav::engine {

std::int64_t WheelEncoder::ticks(int ticks_per_rev) const {
  const double tick_rad = 2.0 * std::numbers::pi / ticks_per_rev;
  return static_cast<std::int64_t>(std::floor(measured_angle_rad_ / tick_rad + 0.5));
}

void DeadReckoning::reset(const Pose2D& start, std::int64_t ticks_left, std::int64_t ticks_right) {
  pose_ = start;
  last_left_ = ticks_left;
  last_right_ = ticks_right;
}

void DeadReckoning::update(const PioneerParams& p, std::int64_t ticks_left,
                           std::int64_t ticks_right) {
  const double metres_per_tick =
      2.0 * std::numbers::pi * p.wheel_radius_m / p.encoder_ticks_per_rev;
  const double d_left = static_cast<double>(ticks_left - last_left_) * metres_per_tick;
  const double d_right = static_cast<double>(ticks_right - last_right_) * metres_per_tick;
  last_left_ = ticks_left;
  last_right_ = ticks_right;
  if (d_left == 0.0 && d_right == 0.0)
    return;
  const double ds = 0.5 * (d_right + d_left);
  const double dyaw = (d_right - d_left) / p.track_m;
  const double mid_yaw = pose_.yaw_rad + 0.5 * dyaw;
  pose_.x_m += ds * std::cos(mid_yaw);
  pose_.y_m += ds * std::sin(mid_yaw);
  pose_.yaw_rad += dyaw;
}

}  // namespace minav::engine
