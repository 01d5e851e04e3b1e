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

/// The command shaping between a velocity command and the wheel motors. Per step, for v and
/// likewise for omega:
///   1. clamp the command: |v| <= max_speed_mps, |omega| <= max_yaw_rate_radps;
///   2. first-order lag toward it, the response of the motors' speed loops, discretized exactly
///      for a target held over the step: proposed = y + (1 - exp(-dt / tau)) (u - y), with
///      tau = motor_time_constant_s;
///   3. rate limit the change: |v| grows by at most max_accel_mps2 * dt and shrinks by at most
///      max_decel_mps2 * dt (yaw limits for omega); a sign change stops at zero first.
/// The lag's state is the limited output, so large command changes follow the acceleration ramp
/// and end in the lag's exponential tail, small ones follow the lag alone, and the limits hold
/// exactly on the output (a lag after the limiter would overshoot them on a reversal, a lag
/// before it would wind up and keep accelerating after a stop command).
/// The output goes to wheel_speed_targets_radps() and on to the joint motors, whose torque limit
/// is the last limit of the chain (PhysicsWorld). Copyable state; the limits are read from the
/// parameters on every step.
class CommandShaper {
 public:
  /// Advances the shaping by dt toward `command` and returns the shaped velocity.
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

}  // namespace minav::engine
