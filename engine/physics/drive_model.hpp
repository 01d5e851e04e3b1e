#pragma once

#include "engine/physics/pioneer_params.hpp"

namespace minav::engine {

/// A robot velocity: forward speed along the base x axis and yaw rate about z.
struct BodyVelocity {
  double v_mps = 0.0;
  double omega_radps = 0.0;
};

/// Rim speeds or rotation speeds of the two drive wheels.
struct WheelPair {
  double left = 0.0;
  double right = 0.0;
};

/// The command shaping of the robot's firmware, applied first in the drive chain:
///   command (v, omega) -> clamp to |v| <= max_speed, |omega| <= max_yaw_rate
///                      -> rate limit (acceleration when |speed| grows, deceleration when it
///                         shrinks; a sign change decelerates to zero first)
///                      -> shaped (v, omega), the velocity profile the motors are asked to follow.
/// Copyable state; the limits are read from the parameters on every step.
class CommandShaper {
 public:
  /// Advances the profile by dt toward `command` and returns the shaped velocity.
  BodyVelocity step(const PioneerParams& params, BodyVelocity command, double dt_s);

  /// The last shaped velocity.
  [[nodiscard]] BodyVelocity current() const { return current_; }

 private:
  BodyVelocity current_{};
};

/// Wheel speed targets (rad/s) of a body velocity for a differential drive:
/// right = (v + omega * track / 2) / r, left = (v - omega * track / 2) / r. When either rim speed
/// exceeds max_wheel_rim_speed_mps both are scaled down by the same factor (the motors'
/// saturation keeps the path's curvature).
[[nodiscard]] WheelPair wheel_speed_targets_radps(const PioneerParams& params, BodyVelocity body);

/// The body velocity of two wheel rotation speeds (rad/s); the inverse of the mapping above
/// without saturation.
[[nodiscard]] BodyVelocity body_velocity_of_wheels(const PioneerParams& params,
                                                   WheelPair wheel_radps);

/// The motor model's speed loop: a first-order lag with time constant tau, discretized exactly
/// for a target held constant over each step: y += (1 - exp(-dt / tau)) * (u - y). Its output is
/// the velocity target of the Bullet joint motor, which follows it within the torque limit. A
/// lag never steepens a ramp, so the shaped acceleration limits still hold after it.
class FirstOrderLag {
 public:
  /// Advances the lag by dt toward `target` and returns the new output.
  double step(double target, double time_constant_s, double dt_s);

  [[nodiscard]] double value() const { return value_; }

 private:
  double value_ = 0.0;
};

}  // namespace minav::engine
