#include "engine/physics/drive_model.hpp"

#include <algorithm>
#include <cmath>

namespace minav::engine {
namespace {

// Moves `current` toward `target` by at most accel * dt while |speed| grows and decel * dt while
// it shrinks. A sign change stops at zero first, so it is never treated as acceleration.
double rate_limit(double current, double target, double accel, double decel, double dt) {
  const double delta = target - current;
  if (delta == 0.0)
    return current;
  const bool speeding_up = (current >= 0.0 && delta > 0.0) || (current <= 0.0 && delta < 0.0);
  const double max_step = (speeding_up ? accel : decel) * dt;
  if (std::abs(delta) <= max_step) {
    // Reaching a target of the other sign in one step still passes through zero first.
    if (!speeding_up && current * target < 0.0)
      return 0.0;
    return target;
  }
  double next = current + std::copysign(max_step, delta);
  if (current * next < 0.0)
    next = 0.0;
  return next;
}

}  // namespace

BodyVelocity CommandShaper::step(const PioneerParams& p, BodyVelocity command, double dt_s) {
  const double v_target = std::clamp(command.v_mps, -p.max_speed_mps, p.max_speed_mps);
  const double w_target =
      std::clamp(command.omega_radps, -p.max_yaw_rate_radps, p.max_yaw_rate_radps);
  const double alpha = 1.0 - std::exp(-dt_s / p.motor_time_constant_s);
  const double v_lagged = current_.v_mps + alpha * (v_target - current_.v_mps);
  const double w_lagged = current_.omega_radps + alpha * (w_target - current_.omega_radps);
  current_.v_mps = rate_limit(current_.v_mps, v_lagged, p.max_accel_mps2, p.max_decel_mps2, dt_s);
  current_.omega_radps = rate_limit(current_.omega_radps, w_lagged, p.max_yaw_accel_radps2,
                                    p.max_yaw_decel_radps2, dt_s);
  return current_;
}

WheelPair wheel_speed_targets_radps(const PioneerParams& p, BodyVelocity body) {
  const double half_track = 0.5 * p.track_m;
  double right_mps = body.v_mps + body.omega_radps * half_track;
  double left_mps = body.v_mps - body.omega_radps * half_track;
  const double fastest = std::max(std::abs(right_mps), std::abs(left_mps));
  if (fastest > p.max_wheel_rim_speed_mps) {
    const double scale = p.max_wheel_rim_speed_mps / fastest;
    right_mps *= scale;
    left_mps *= scale;
  }
  return {left_mps / p.wheel_radius_m, right_mps / p.wheel_radius_m};
}

BodyVelocity body_velocity_of_wheels(const PioneerParams& p, WheelPair wheel_radps) {
  const double right_mps = wheel_radps.right * p.wheel_radius_m;
  const double left_mps = wheel_radps.left * p.wheel_radius_m;
  return {0.5 * (right_mps + left_mps), (right_mps - left_mps) / p.track_m};
}

}  // namespace minav::engine
