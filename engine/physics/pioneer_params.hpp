#pragma once

#include <numbers>

namespace minav::engine {

/// Every parameter of the simulated Pioneer 3-DX and of its physics world, fixed for a run.
///
/// Frames: the robot's base frame B is the midpoint of the drive-wheel axle projected onto the
/// floor, x forward, y left, z up. Offsets below are given in B.
///
/// Sources: "datasheet" is the Adept MobileRobots Pioneer 3-DX datasheet (size 455 x 381 x
/// 237 mm, 9 kg, 195 mm tyres, 1.2 m/s, 300 deg/s, 500-tick encoders); "URDF" is the public
/// pioneer3dx model of the ROS p2os_urdf / Gazebo model database (chassis offset, swivel
/// position, caster trail and radius); "ARIA" is the robot-parameter defaults of MobileRobots'
/// ARIA library (acceleration limits). Values marked "estimate" have no public source and were
/// chosen as stated.
struct PioneerParams {
  // --- Physics world -------------------------------------------------------------------------
  /// Fixed physics step. One Bullet step per call, no interpolation substeps (issue 2: <= 1/240).
  double time_step_s = 1.0 / 240.0;
  /// Standard gravity.
  double gravity_mps2 = 9.80665;
  /// Projected Gauss-Seidel sweeps per step over the matrix of the step's constraints
  /// (estimate: enough for the wheel motors to track their targets within a fraction of a
  /// percent, and for a minute's path to stay within a millimetre of the converged one; Bullet's
  /// default 10 leaves visible error).
  int solver_iterations = 50;

  // --- Chassis (the multibody base) ------------------------------------------------------------
  /// Mass of the body without the wheels and caster: the datasheet's 9 kg robot minus the
  /// 2 x 0.4 kg drive wheels and 2 x 0.1 kg caster parts below.
  double chassis_mass_kg = 8.0;
  /// Collision box of the chassis: the datasheet's overall footprint (it encloses the wheels, so
  /// walls and people meet the box first) and height 237 mm above the floor.
  double chassis_length_m = 0.455;
  double chassis_width_m = 0.381;
  double chassis_top_z_m = 0.237;
  /// Bottom of the box above the floor (estimate: the body's underside clears the floor by about
  /// 6 cm; the caster fork hangs below it).
  double chassis_bottom_z_m = 0.06;
  /// Centre of the box (and centre of mass) behind the axle (URDF: chassis at x = -0.045 m).
  double chassis_center_x_m = -0.045;
  /// Friction of the body against walls, furniture and people (estimate). Bullet multiplies the
  /// coefficients of the two bodies in contact; the floor, the static meshes and the kinematic
  /// bodies have 1, so each robot coefficient here is the coefficient of the pair.
  double chassis_friction = 0.5;

  // --- Drive wheels ---------------------------------------------------------------------------
  /// Tyre radius (datasheet: 195 mm diameter).
  double wheel_radius_m = 0.0975;
  /// Tyre width (datasheet/URDF: 47.5 mm). Informational: contact is a point under the axle.
  double wheel_width_m = 0.0475;
  /// Distance between the two tyre contact points (issue 2 / URDF hubs at y = +-0.165 m).
  double track_m = 0.33;
  /// Mass of one wheel with hub (estimate).
  double wheel_mass_kg = 0.4;
  /// Rubber tyre on a hard floor (estimate, typical tyre-on-floor coefficient).
  double wheel_friction = 0.9;
  /// Torque limit of one drive motor at the wheel (estimate from the datasheet's 25 % grade with
  /// 17 kg payload: (9 + 17) kg * g * sin(14 deg) * r / 2 = 3.0 N m per wheel, plus margin).
  double wheel_max_torque_nm = 4.0;
  /// Coulomb friction of a drive wheel's bearing and gearbox, seen at the wheel (estimate). It
  /// opposes the wheel's rotation only; the velocity motor overrides it while driving.
  double wheel_joint_friction_nm = 0.0;

  // --- Rear swivel caster (free joints, no motor) ---------------------------------------------
  /// Swivel axis position (URDF: x = -0.185 m).
  double caster_swivel_x_m = -0.185;
  /// Height of the swivel bearing above the floor (URDF-like; only geometry, no effect on the
  /// contact point).
  double caster_swivel_z_m = 0.09;
  /// Horizontal trail of the caster wheel axle behind the swivel axis (URDF: 0.026 m).
  double caster_trail_m = 0.026;
  /// Caster wheel radius (URDF: 0.0375 m).
  double caster_wheel_radius_m = 0.0375;
  /// Width of the caster wheel (URDF-like; inertia only, the contact is a point).
  double caster_wheel_width_m = 0.03;
  /// Masses of the swivel fork and of the caster wheel (estimates).
  double caster_swivel_mass_kg = 0.1;
  double caster_wheel_mass_kg = 0.1;
  /// Low friction of the caster wheel on the floor, so that it trails the motion and barely
  /// resists turns (issue 2: "little lateral friction"; estimate).
  double caster_friction = 0.2;
  /// Coulomb friction of the swivel bearing and of the caster wheel axle (estimate: small, so the
  /// caster turns freely but does not shimmy).
  double caster_swivel_friction_nm = 0.002;
  double caster_wheel_friction_nm = 0.001;

  // --- Command limits (applied by the command shaping, like the robot's firmware) ------------
  /// Maximum forward speed (datasheet: 1.2 m/s).
  double max_speed_mps = 1.2;
  /// Maximum yaw rate (datasheet: 300 deg/s).
  double max_yaw_rate_radps = 300.0 * std::numbers::pi / 180.0;
  /// Forward acceleration and deceleration limits (issue 2: 0.3 and 0.6 m/s^2; ARIA default
  /// TransAccel is 300 mm/s^2).
  double max_accel_mps2 = 0.3;
  double max_decel_mps2 = 0.6;
  /// Yaw acceleration and deceleration limits (ARIA default RotAccel/RotDecel, 100 deg/s^2).
  double max_yaw_accel_radps2 = 100.0 * std::numbers::pi / 180.0;
  double max_yaw_decel_radps2 = 100.0 * std::numbers::pi / 180.0;
  /// Maximum rim speed of either wheel; wheel targets above it are scaled down together, keeping
  /// the path's curvature (datasheet top speed 1.2 m/s).
  double max_wheel_rim_speed_mps = 1.2;

  // --- Motor model ----------------------------------------------------------------------------
  /// Time constant of the drive's first-order response to a command change (the speed loops of
  /// geared DC motors; estimate, "a few tenths of a second"). Applied to (v, omega) in
  /// CommandShaper, before the acceleration limits.
  double motor_time_constant_s = 0.2;
  /// The wheel servo (a btMultiBodyJointMotor per wheel) tracks the speed target and its
  /// integral, a PI speed loop: this fraction of the angle error is corrected per step (estimate;
  /// stiff enough to hold a parked robot, soft enough not to ring).
  double wheel_servo_angle_gain = 0.2;
  /// Anti-windup: the servo's reference angle stays within this of the wheel's angle (5 mm of
  /// tyre), so a blocked wheel does not store a jump for later.
  double wheel_servo_window_rad = 0.05;

  // --- Encoders and odometry ------------------------------------------------------------------
  /// Encoder resolution per wheel revolution (issue 2: 500 ticks). The datasheet's 500-tick
  /// encoders count motor-shaft turns ahead of the gearbox, so the real robot resolves a wheel
  /// revolution more finely: 500 per wheel revolution is a conservative choice for odometry.
  int encoder_ticks_per_rev = 500;
  /// Standard deviation of a multiplicative noise on each step's measured wheel rotation
  /// (slip and encoder error, as a fraction of the rotation). 0 = off; when on, the caller's RNG
  /// is drawn from on every step.
  double encoder_noise_fraction = 0.0;
};

/// Throws minav::InputError naming the first parameter that is out of range (non-positive
/// lengths or masses, time step above 1/240 s, and so on).
void validate(const PioneerParams& params);

}  // namespace minav::engine
