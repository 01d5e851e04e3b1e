#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <random>
#include <span>
#include <string_view>

#include "engine/io/tum.hpp"
#include "engine/physics/drive_model.hpp"
#include "engine/physics/odometry.hpp"
#include "engine/physics/pioneer_params.hpp"

namespace minav::engine {

/// Handle of a kinematic body (a walking person, a moving door) of one PhysicsWorld.
struct KinematicBodyId {
  int value = -1;
};

/// A copyable snapshot of the robot after a step: what a controller, a logger or a test reads.
struct RobotState {
  double t_s = 0.0;
  /// Ground truth: the base frame (axle midpoint on the floor, z up) in the world, full 3-D.
  StampedPose ground_truth;
  /// Ground truth projected on the floor (yaw in (-pi, pi]).
  Pose2D ground_truth_2d;
  /// Dead-reckoning estimate from the quantized encoders, started at the spawn pose (yaw in
  /// (-pi, pi]).
  Pose2D odometry;
  /// True velocity of the base frame: speed along the robot's heading and yaw rate about world z.
  BodyVelocity velocity;
  /// The command after the firmware's limits (CommandShaper) this step.
  BodyVelocity shaped_command;
  /// Wheel speed targets of the shaped command, as sent to the joint motors (rad/s).
  WheelPair wheel_targets_radps;
  /// True wheel rotation speeds (rad/s), positive rolling forward.
  WheelPair wheel_speeds_radps;
  /// Angle of the caster's swivel about z from trailing straight behind (left positive).
  double caster_swivel_rad = 0.0;
  /// Encoder tick counts since the spawn.
  std::int64_t ticks_left = 0;
  std::int64_t ticks_right = 0;
  /// Whether the chassis touched a static mesh or a kinematic body during the last step.
  bool collided = false;
};

/// A fresh Bullet world for one run: a static floor plane (z = 0), optional static triangle
/// meshes (walls, furniture), kinematic bodies the caller moves (people), and at most one
/// simulated Pioneer 3-DX.
///
/// The robot is a btMultiBody (reduced coordinates): the chassis box is the floating base; the
/// two drive wheels hang on revolute joints driven by btMultiBodyJointMotor velocity motors whose
/// impulse is limited by the torque limit; the rear caster is a swivel (revolute about z) with a
/// trailing wheel (revolute about y), both free (only a small Coulomb friction), with little
/// friction on the floor. Wheels and caster collide with the floor only; the chassis box, which
/// encloses the real robot's footprint, collides with the floor, the meshes and the kinematic
/// bodies.
///
/// The drive chain, in the order applied in step():
///   set_command (v, omega)
///   -> CommandShaper: clamp to the speed limits, first-order motor lag (motor_time_constant_s),
///      acceleration/deceleration limits (see drive_model.hpp for why in this order)
///   -> wheel_speed_targets_radps: differential drive, rim-speed saturation
///   -> one btMultiBodyJointMotor per wheel: a PI servo to the speed target and its integral,
///      impulse capped at wheel_max_torque_nm * dt (the torque limit) -> tyre contact.
///
/// Determinism: one fixed step of time_step_s per step() (Bullet's stepSimulation(dt, 0): no
/// substeps, no interpolation), one thread, no sleeping, a fresh world per run. Identical calls
/// give bit-identical states. The RNG is drawn from only when encoder_noise_fraction > 0 (two
/// normal draws per step); it must outlive the world.
///
/// Bullet stays behind the pimpl: including this header needs no Bullet headers.
class PhysicsWorld {
 public:
  /// Creates the world with its floor plane. Throws minav::InputError for invalid parameters.
  PhysicsWorld(const PioneerParams& params, std::mt19937_64& rng);
  ~PhysicsWorld();
  PhysicsWorld(PhysicsWorld&&) noexcept;
  PhysicsWorld& operator=(PhysicsWorld&&) noexcept;
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  [[nodiscard]] const PioneerParams& params() const;

  /// Adds static geometry as a triangle mesh (a Bullet BVH triangle mesh; the data is copied).
  /// Vertices in world coordinates (metres), triangles as three vertex indices. Throws
  /// minav::InputError naming `name` when a triangle refers to a missing vertex, a vertex is not
  /// finite, or the mesh is empty.
  void add_static_mesh(std::span<const Eigen::Vector3d> vertices_m,
                       std::span<const std::array<std::uint32_t, 3>> triangles,
                       std::string_view name = "static mesh");

  /// Adds a kinematic box with the given half extents, at pose X_WK (its centre in the world).
  KinematicBodyId add_kinematic_box(const Eigen::Vector3d& half_extents_m,
                                    const Eigen::Isometry3d& X_WK);

  /// Adds a kinematic upright capsule (axis along its local z): `radius_m` and the total height
  /// `height_m` (>= 2 radius), centred at X_WK. A person is about radius 0.25, height 1.7.
  KinematicBodyId add_kinematic_capsule(double radius_m, double height_m,
                                        const Eigen::Isometry3d& X_WK);

  /// Moves a kinematic body to X_WK, reached at the end of the next step; Bullet derives its
  /// velocity from the motion over that step, so it pushes what it meets. Call before step().
  void set_kinematic_pose(KinematicBodyId id, const Eigen::Isometry3d& X_WK);

  /// Places the robot at rest on the floor with its base frame at (x, y) and heading yaw, the
  /// caster trailing straight behind. Odometry starts at this pose. Once per world.
  void spawn_robot(double x_m, double y_m, double yaw_rad);

  /// Sets the velocity command held until the next call: forward speed and yaw rate (left
  /// positive). Values beyond the limits saturate. Throws std::invalid_argument if not finite.
  void set_command(double v_mps, double omega_radps);

  /// Lifts the robot and puts it down moved by (dx, dy) in the world frame and turned by dyaw
  /// about its base origin, at rest: every velocity of the body and its wheels is zeroed. The
  /// wheels do not turn, so the encoders and the odometry see nothing of the move (a kidnapped
  /// robot). The held command stays. Throws std::invalid_argument if not finite.
  void move_robot(double dx_m, double dy_m, double dyaw_rad);

  /// Friction coefficients of the left and right drive tyres on the floor (a slippery patch);
  /// PioneerParams::wheel_friction restores them. Throws std::invalid_argument if negative.
  void set_wheel_friction(double left, double right);

  /// The torque limits of the left and right drive motors as fractions (0..1) of
  /// PioneerParams::wheel_max_torque_nm (a weak motor); 1 restores them. Throws
  /// std::invalid_argument outside 0..1.
  void set_wheel_torque_fraction(double left, double right);

  /// Advances the world by one fixed time step.
  void step();

  /// Simulated time: number of steps times time_step_s.
  [[nodiscard]] double time_s() const;
  [[nodiscard]] std::int64_t step_count() const;

  [[nodiscard]] bool has_robot() const;
  /// Ground-truth pose of the base frame (full 3-D, stamped with time_s()).
  [[nodiscard]] StampedPose ground_truth() const;
  /// Ground truth on the floor: x, y and yaw in (-pi, pi].
  [[nodiscard]] Pose2D ground_truth_2d() const;
  /// Encoder dead reckoning, yaw in (-pi, pi].
  [[nodiscard]] Pose2D odometry() const;
  /// Whether the chassis touched a static mesh or a kinematic body during the last step.
  [[nodiscard]] bool robot_collided() const;
  /// The full snapshot of the robot. Robot queries throw std::logic_error before spawn_robot().
  [[nodiscard]] RobotState robot_state() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Yaw (rotation about world z) of an orientation, in (-pi, pi].
[[nodiscard]] double yaw_of(const Eigen::Quaterniond& orientation);

}  // namespace minav::engine
