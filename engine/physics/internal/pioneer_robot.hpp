#pragma once

// The Pioneer 3-DX as a Bullet multibody; used by PhysicsWorld only.
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <memory>
#include <random>
#include <vector>

#include "engine/physics/physics_world.hpp"

namespace minav::engine::internal {

/// The robot in a Bullet world: the multibody (chassis base; right wheel, left wheel, caster
/// swivel, caster wheel links), its colliders and joint motors, and the state of its drive
/// chain, encoders and odometry. Adds itself to the world on construction and removes itself
/// on destruction.
class PioneerRobot {
 public:
  PioneerRobot(btMultiBodyDynamicsWorld& world, const PioneerParams& params, double x_m, double y_m,
               double yaw_rad);
  ~PioneerRobot();
  PioneerRobot(const PioneerRobot&) = delete;
  PioneerRobot& operator=(const PioneerRobot&) = delete;

  void set_command(BodyVelocity command) { command_ = command; }

  /// Puts the base frame at X_WB, every velocity of the body and its joints zero; the joint
  /// angles, and so the encoders, stay as they were.
  void place_at_rest(const btTransform& X_WB);
  /// Friction coefficients of the two drive wheels' tyres (Bullet multiplies them with the
  /// floor's 1).
  void set_wheel_friction(double left, double right);
  /// The drive motors' torque limits as fractions of wheel_max_torque_nm.
  void set_torque_fraction(double left, double right);

  /// Shapes the command and sets the wheel motors' targets for the coming step.
  void before_step();
  /// Reads the encoders (with noise drawn from rng when enabled) and updates the odometry.
  void after_step(std::mt19937_64& rng, std::normal_distribution<double>& normal);

  [[nodiscard]] const btCollisionObject* chassis_collider() const { return chassis_collider_; }
  /// The base frame (axle midpoint on the floor) in the world.
  [[nodiscard]] btTransform X_WB() const;
  [[nodiscard]] const DeadReckoning& odometry() const { return odometry_; }
  /// Fills the robot's part of a snapshot (all but time, poses and the collision flag).
  void fill(RobotState& state) const;

 private:
  btMultiBodyLinkCollider* add_collider(int link, btCollisionShape* shape, int group, int mask,
                                        double friction, int tag);
  // Moves the colliders to the body's current pose.
  void update_colliders();
  btMultiBodyJointMotor* add_motor(int link, double max_torque_nm);

  btMultiBodyDynamicsWorld& world_;
  const PioneerParams& params_;
  std::unique_ptr<btMultiBody> body_;
  std::unique_ptr<btBoxShape> chassis_shape_;
  std::unique_ptr<btSphereShape> wheel_shape_;
  std::unique_ptr<btSphereShape> caster_shape_;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders_;
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors_;  // drive motors, then frictions
  btMultiBodyJointMotor* motor_left_ = nullptr;
  btMultiBodyJointMotor* motor_right_ = nullptr;
  const btMultiBodyLinkCollider* chassis_collider_ = nullptr;
  btMultiBodyLinkCollider* wheel_left_collider_ = nullptr;
  btMultiBodyLinkCollider* wheel_right_collider_ = nullptr;
  // The base frame B (axle midpoint on the floor) in the chassis centre-of-mass frame C.
  btTransform X_CB_;

  BodyVelocity command_;
  CommandShaper shaper_;
  WheelPair wheel_targets_radps_;
  // Integrated wheel speed targets: the servo's reference angles (see before_step).
  WheelPair reference_angle_rad_;
  WheelEncoder encoder_left_;
  WheelEncoder encoder_right_;
  WheelPair last_angle_rad_;
  DeadReckoning odometry_;
};

}  // namespace minav::engine::internal
