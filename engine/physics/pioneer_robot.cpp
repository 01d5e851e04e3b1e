#include "engine/physics/internal/pioneer_robot.hpp"

#include <algorithm>
#include <cmath>

#include "engine/physics/internal/bullet_common.hpp"

namespace minav::engine::internal {
namespace {

// Links of the multibody (the chassis is the base, index -1).
constexpr int kLinkRightWheel = 0;
constexpr int kLinkLeftWheel = 1;
constexpr int kLinkSwivel = 2;
constexpr int kLinkCasterWheel = 3;
constexpr int kNumLinks = 4;

// Inertia of a solid box about its centre (diagonal, box axes).
btVector3 box_inertia(double mass, double lx, double ly, double lz) {
  return {mass * (ly * ly + lz * lz) / 12.0, mass * (lx * lx + lz * lz) / 12.0,
          mass * (lx * lx + ly * ly) / 12.0};
}

// Inertia of a solid disc of radius r and width w whose axle is the y axis.
btVector3 wheel_inertia(double mass, double r, double w) {
  const double across = mass * (3.0 * r * r + w * w) / 12.0;
  return {across, 0.5 * mass * r * r, across};
}

}  // namespace

PioneerRobot::PioneerRobot(btMultiBodyDynamicsWorld& world, const PioneerParams& p, double x_m,
                           double y_m, double yaw_rad)
    : world_(world), params_(p) {
  const double cx = p.chassis_center_x_m;
  const double cz = 0.5 * (p.chassis_bottom_z_m + p.chassis_top_z_m);
  const double lz = p.chassis_top_z_m - p.chassis_bottom_z_m;
  const double half_track = 0.5 * p.track_m;
  const btQuaternion no_rotation = btQuaternion::getIdentity();
  const btVector3 at_pivot(0.0, 0.0, 0.0);
  const btVector3 y_axis(0.0, 1.0, 0.0);
  X_CB_ = btTransform(no_rotation, btVector3(-cx, 0.0, -cz));

  body_ = std::make_unique<btMultiBody>(
      kNumLinks, p.chassis_mass_kg,
      box_inertia(p.chassis_mass_kg, p.chassis_length_m, p.chassis_width_m, lz),
      /*fixedBase=*/false, /*canSleep=*/false);
  btMultiBody& mb = *body_;
  const btVector3 wheel_I = wheel_inertia(p.wheel_mass_kg, p.wheel_radius_m, p.wheel_width_m);
  // Offsets run from the chassis centre of mass to each joint, in the chassis frame; every link
  // has its centre of mass on its joint axis. Positive wheel rotation about +y rolls forward.
  mb.setupRevolute(kLinkRightWheel, p.wheel_mass_kg, wheel_I, -1, no_rotation, y_axis,
                   btVector3(-cx, -half_track, p.wheel_radius_m - cz), at_pivot, true);
  mb.setupRevolute(kLinkLeftWheel, p.wheel_mass_kg, wheel_I, -1, no_rotation, y_axis,
                   btVector3(-cx, half_track, p.wheel_radius_m - cz), at_pivot, true);
  const double fork_r = 0.03;  // the swivel fork's inertia, as a small disc about z
  const double fork_I = p.caster_swivel_mass_kg * fork_r * fork_r;
  mb.setupRevolute(
      kLinkSwivel, p.caster_swivel_mass_kg, btVector3(0.25 * fork_I, 0.25 * fork_I, 0.5 * fork_I),
      -1, no_rotation, btVector3(0.0, 0.0, 1.0),
      btVector3(p.caster_swivel_x_m - cx, 0.0, p.caster_swivel_z_m - cz), at_pivot, true);
  mb.setupRevolute(
      kLinkCasterWheel, p.caster_wheel_mass_kg,
      wheel_inertia(p.caster_wheel_mass_kg, p.caster_wheel_radius_m, p.caster_wheel_width_m),
      kLinkSwivel, no_rotation, y_axis,
      btVector3(-p.caster_trail_m, 0.0, p.caster_wheel_radius_m - p.caster_swivel_z_m), at_pivot,
      true);
  mb.finalizeMultiDof();
  mb.setHasSelfCollision(false);
  mb.setLinearDamping(0.0);
  mb.setAngularDamping(0.0);
  mb.setUseGyroTerm(true);

  const btTransform X_WB(btQuaternion(btVector3(0.0, 0.0, 1.0), yaw_rad), btVector3(x_m, y_m, 0.0));
  mb.setBaseWorldTransform(X_WB * X_CB_.inverse());
  world_.addMultiBody(body_.get());

  // Wheels are spheres of the wheel radius: on a flat floor a sphere touches where a disc would,
  // in a single point straight under the axle (a cylinder's contact on a plane jumps between its
  // rim edges, an asymmetry that would steer the robot). They meet the floor only; the chassis
  // box, which encloses the real robot's footprint, meets walls and people.
  chassis_shape_ = std::make_unique<btBoxShape>(
      btVector3(0.5 * p.chassis_length_m, 0.5 * p.chassis_width_m, 0.5 * lz));
  chassis_shape_->setMargin(0.005);
  wheel_shape_ = std::make_unique<btSphereShape>(p.wheel_radius_m);
  caster_shape_ = std::make_unique<btSphereShape>(p.caster_wheel_radius_m);
  add_collider(-1, chassis_shape_.get(), kGroupChassis,
               kGroupFloor | kGroupStatic | kGroupKinematic, p.chassis_friction, kTagChassis);
  wheel_right_collider_ = add_collider(kLinkRightWheel, wheel_shape_.get(), kGroupWheel,
                                       kGroupFloor, p.wheel_friction, kTagWheel);
  wheel_left_collider_ = add_collider(kLinkLeftWheel, wheel_shape_.get(), kGroupWheel, kGroupFloor,
                                      p.wheel_friction, kTagWheel);
  add_collider(kLinkCasterWheel, caster_shape_.get(), kGroupWheel, kGroupFloor, p.caster_friction,
               kTagWheel);
  update_colliders();

  motor_right_ = add_motor(kLinkRightWheel, p.wheel_max_torque_nm);
  motor_left_ = add_motor(kLinkLeftWheel, p.wheel_max_torque_nm);
  // Free joints: a zero-velocity constraint whose impulse is capped at friction * dt is Coulomb
  // friction, not a drive (it never adds energy).
  if (p.caster_swivel_friction_nm > 0.0)
    add_motor(kLinkSwivel, p.caster_swivel_friction_nm);
  if (p.caster_wheel_friction_nm > 0.0)
    add_motor(kLinkCasterWheel, p.caster_wheel_friction_nm);

  odometry_.reset({x_m, y_m, yaw_rad}, 0, 0);
}

PioneerRobot::~PioneerRobot() {
  for (auto& motor : motors_)
    world_.removeMultiBodyConstraint(motor.get());
  for (auto& collider : colliders_)
    world_.removeCollisionObject(collider.get());
  world_.removeMultiBody(body_.get());
}

void PioneerRobot::update_colliders() {
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  world_to_local.resize(kNumLinks + 1);
  local_origin.resize(kNumLinks + 1);
  body_->forwardKinematics(world_to_local, local_origin);
  body_->updateCollisionObjectWorldTransforms(world_to_local, local_origin);
}

void PioneerRobot::place_at_rest(const btTransform& X_WB) {
  body_->setBaseWorldTransform(X_WB * X_CB_.inverse());
  body_->setBaseVel(btVector3(0.0, 0.0, 0.0));
  body_->setBaseOmega(btVector3(0.0, 0.0, 0.0));
  for (int link = 0; link < kNumLinks; ++link)
    body_->setJointVel(link, 0.0);
  update_colliders();
}

void PioneerRobot::set_wheel_friction(double left, double right) {
  wheel_left_collider_->setFriction(left);
  wheel_right_collider_->setFriction(right);
}

void PioneerRobot::set_torque_fraction(double left, double right) {
  const double full = params_.wheel_max_torque_nm * params_.time_step_s;
  motor_left_->setMaxAppliedImpulse(left * full);
  motor_right_->setMaxAppliedImpulse(right * full);
}

btMultiBodyLinkCollider* PioneerRobot::add_collider(int link, btCollisionShape* shape, int group,
                                                    int mask, double friction, int tag) {
  auto collider = std::make_unique<btMultiBodyLinkCollider>(body_.get(), link);
  collider->setCollisionShape(shape);
  collider->setFriction(friction);
  collider->setUserIndex(tag);
  if (link < 0) {
    body_->setBaseCollider(collider.get());
    chassis_collider_ = collider.get();
  } else {
    body_->getLink(link).m_collider = collider.get();
  }
  world_.addCollisionObject(collider.get(), group, mask);
  colliders_.push_back(std::move(collider));
  return colliders_.back().get();
}

btMultiBodyJointMotor* PioneerRobot::add_motor(int link, double max_torque_nm) {
  auto motor = std::make_unique<btMultiBodyJointMotor>(body_.get(), link, 0.0,
                                                       max_torque_nm * params_.time_step_s);
  world_.addMultiBodyConstraint(motor.get());
  motors_.push_back(std::move(motor));
  return motors_.back().get();
}

// Each wheel motor servos its joint to the speed target and to the reference angle, the target's
// integral: a PI speed loop. The angle term removes the steady velocity error an iterative solver
// leaves and holds the wheels at zero command, as the robot's own servo does. Anti-windup: the
// reference stays within wheel_servo_window_rad of the wheel's angle.
void PioneerRobot::before_step() {
  const double dt = params_.time_step_s;
  const BodyVelocity shaped = shaper_.step(params_, command_, dt);
  wheel_targets_radps_ = wheel_speed_targets_radps(params_, shaped);
  const auto servo = [&](btMultiBodyJointMotor* motor, int link, double target_radps,
                         double& reference) {
    const double angle = body_->getJointPos(link);
    const double window = params_.wheel_servo_window_rad;
    reference = std::clamp(reference, angle - window, angle + window);
    motor->setPositionTarget(reference, params_.wheel_servo_angle_gain);
    motor->setVelocityTarget(target_radps, 1.0);
    reference += target_radps * dt;
  };
  servo(motor_left_, kLinkLeftWheel, wheel_targets_radps_.left, reference_angle_rad_.left);
  servo(motor_right_, kLinkRightWheel, wheel_targets_radps_.right, reference_angle_rad_.right);
}

void PioneerRobot::after_step(std::mt19937_64& rng, std::normal_distribution<double>& normal) {
  const double angle_left = body_->getJointPos(kLinkLeftWheel);
  const double angle_right = body_->getJointPos(kLinkRightWheel);
  double noise_left = 1.0;
  double noise_right = 1.0;
  if (params_.encoder_noise_fraction > 0.0) {
    noise_left += params_.encoder_noise_fraction * normal(rng);
    noise_right += params_.encoder_noise_fraction * normal(rng);
  }
  encoder_left_.add_rotation((angle_left - last_angle_rad_.left) * noise_left);
  encoder_right_.add_rotation((angle_right - last_angle_rad_.right) * noise_right);
  last_angle_rad_ = {angle_left, angle_right};
  odometry_.update(params_, encoder_left_.ticks(params_.encoder_ticks_per_rev),
                   encoder_right_.ticks(params_.encoder_ticks_per_rev));
}

btTransform PioneerRobot::X_WB() const {
  return body_->getBaseWorldTransform() * X_CB_;
}

void PioneerRobot::fill(RobotState& s) const {
  // Velocity of the base point B: v_B = v_C + omega x (p_B - p_C), then along the heading.
  const btTransform X_WC = body_->getBaseWorldTransform();
  const btVector3 p_B = (X_WC * X_CB_).getOrigin();
  const btVector3 omega = body_->getBaseOmega();
  const btVector3 v_B = body_->getBaseVel() + omega.cross(p_B - X_WC.getOrigin());
  const btVector3 heading = X_WC.getBasis().getColumn(0);
  const double norm = std::hypot(heading.x(), heading.y());
  s.velocity = {(v_B.x() * heading.x() + v_B.y() * heading.y()) / norm, omega.z()};
  s.shaped_command = shaper_.current();
  s.wheel_targets_radps = wheel_targets_radps_;
  s.wheel_speeds_radps = {body_->getJointVel(kLinkLeftWheel), body_->getJointVel(kLinkRightWheel)};
  s.caster_swivel_rad = wrap_angle(body_->getJointPos(kLinkSwivel));
  s.ticks_left = encoder_left_.ticks(params_.encoder_ticks_per_rev);
  s.ticks_right = encoder_right_.ticks(params_.encoder_ticks_per_rev);
}

}  // namespace minav::engine::internal
