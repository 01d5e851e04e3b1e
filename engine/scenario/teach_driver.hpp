#pragma once

#include "engine/physics/drive_model.hpp"
#include "engine/physics/odometry.hpp"
#include "engine/scenario/polyline.hpp"
#include "engine/scenario/scenario.hpp"

namespace minav::engine {

/// A unicycle velocity command (what the robot's base is asked to do).
using DriveCommand = BodyVelocity;

/// Immutable parameters of the teach driver (TeachConfig's driver fields).
struct PurePursuitParams {
  double speed_mps = 0.3;
  double corner_speed_mps = 0.08;
  double lookahead_m = 0.4;
  double min_lookahead_m = 0.12;
  double max_angular_speed_radps = 0.8;
  double max_accel_mps2 = 0.3;
  double goal_tolerance_m = 0.03;
  double creep_speed_mps = 0.02;  ///< Lowest speed before the goal (so the robot never stalls).

  [[nodiscard]] static PurePursuitParams from(const TeachConfig& teach);
};

/// The driver's copyable state between steps.
struct PurePursuitState {
  double progress_m = 0.0;  ///< Arc length reached on the path (never decreases).
  double v_mps = 0.0;       ///< Last commanded speed (for the acceleration limit).
  bool finished = false;    ///< The end was reached; every later command is zero.
  bool operator==(const PurePursuitState&) const = default;
};

/// One step of the teach driver, a person with a joystick on ground truth: pure pursuit of a
/// point one lookahead ahead on the path (curvature 2 y / D^2 in the robot frame). The speed is
/// the cruise speed, lowered before each corner to corner_speed_mps * (pi/2) / |turn| (a
/// braking profile at max_accel_mps2 reaches it when the lookahead reaches the corner), and the
/// lookahead shrinks with the speed (to min_lookahead_m) so that corners are cut little. Near
/// the end the robot brakes to creep speed; it stops (finished) within goal_tolerance_m of the
/// last waypoint, once the progress is near the end (a path may end where it starts), or once
/// past it. |omega| never exceeds max_angular_speed_radps (the speed is lowered instead). When
/// the pursued point is behind the robot (a turn of more than 90 degrees) the robot turns on the
/// spot at max_angular_speed_radps until it is in front. `dt_s` is the time until the next step
/// (the acceleration limit).
[[nodiscard]] DriveCommand pure_pursuit_step(const PurePursuitParams& params, const Polyline& path,
                                             PurePursuitState& state, const Pose2D& pose,
                                             double dt_s);

}  // namespace minav::engine
