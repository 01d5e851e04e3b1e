#include "engine/physics/physics_world.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace minav::engine {
namespace {

// Collision groups: wheels and caster meet only the floor; the chassis meets everything.
constexpr int kGroupFloor = 1 << 6;
constexpr int kGroupChassis = 1 << 7;
constexpr int kGroupWheel = 1 << 8;
constexpr int kGroupStatic = 1 << 9;
constexpr int kGroupKinematic = 1 << 10;

// Tags in btCollisionObject::getUserIndex(), to classify contacts.
constexpr int kTagFloor = 1;
constexpr int kTagStatic = 2;
constexpr int kTagKinematic = 3;
constexpr int kTagChassis = 4;
constexpr int kTagWheel = 5;

// Links of the robot's multibody (the chassis is the base, index -1).
constexpr int kLinkRightWheel = 0;
constexpr int kLinkLeftWheel = 1;
constexpr int kLinkSwivel = 2;
constexpr int kLinkCasterWheel = 3;
constexpr int kNumLinks = 4;

btVector3 to_bt(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

btTransform to_bt(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.rotation());
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), to_bt(X.translation()));
}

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

double wrap_angle(double a) {
  return std::remainder(a, 2.0 * std::numbers::pi);
}

struct StaticMesh {
  std::unique_ptr<btTriangleMesh> mesh;
  std::unique_ptr<btBvhTriangleMeshShape> shape;
  std::unique_ptr<btRigidBody> body;
};

struct KinematicBody {
  std::unique_ptr<btCollisionShape> shape;
  std::unique_ptr<btDefaultMotionState> motion;
  std::unique_ptr<btRigidBody> body;
};

struct Robot {
  std::unique_ptr<btMultiBody> body;
  std::unique_ptr<btBoxShape> chassis_shape;
  std::unique_ptr<btSphereShape> wheel_shape;
  std::unique_ptr<btSphereShape> caster_shape;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors;  // drive motors, then frictions
  btMultiBodyJointMotor* motor_left = nullptr;
  btMultiBodyJointMotor* motor_right = nullptr;
  const btMultiBodyLinkCollider* chassis_collider = nullptr;
  // The base frame B (axle midpoint on the floor) in the chassis centre-of-mass frame C.
  btTransform X_CB;

  BodyVelocity command;
  CommandShaper shaper;
  WheelPair wheel_targets_radps;
  // Integrated wheel speed targets: the servo's reference angles (see drive_wheel_motors).
  WheelPair reference_angle_rad;
  WheelEncoder encoder_left;
  WheelEncoder encoder_right;
  double last_angle_left_rad = 0.0;
  double last_angle_right_rad = 0.0;
  DeadReckoning odometry;
  bool collided = false;
};

}  // namespace

struct PhysicsWorld::Impl {
  PioneerParams params;
  std::mt19937_64* rng = nullptr;
  std::normal_distribution<double> normal{0.0, 1.0};
  std::int64_t steps = 0;

  std::unique_ptr<btDefaultCollisionConfiguration> configuration;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;

  std::unique_ptr<btStaticPlaneShape> floor_shape;
  std::unique_ptr<btRigidBody> floor;
  std::vector<StaticMesh> meshes;
  std::vector<KinematicBody> kinematics;
  std::unique_ptr<Robot> robot;

  Impl(const PioneerParams& p, std::mt19937_64& r) : params(p), rng(&r) {
    validate(params);
    configuration = std::make_unique<btDefaultCollisionConfiguration>();
    dispatcher = std::make_unique<btCollisionDispatcher>(configuration.get());
    broadphase = std::make_unique<btDbvtBroadphase>();
    solver = std::make_unique<btMultiBodyConstraintSolver>();
    world = std::make_unique<btMultiBodyDynamicsWorld>(dispatcher.get(), broadphase.get(),
                                                       solver.get(), configuration.get());
    world->setGravity(btVector3(0.0, 0.0, -params.gravity_mps2));
    world->getSolverInfo().m_numIterations = params.solver_iterations;
    // Warm-start multibody contacts and friction with the full impulse of the previous step: the
    // iterative solver then converges on resting contact, where a partial warm start leaves a
    // residual that lets a parked robot slide by micrometres per second.
    world->getSolverInfo().m_solverMode |= SOLVER_USE_ARTICULATED_WARMSTARTING;
    world->getSolverInfo().m_articulatedWarmstartingFactor = 1.0;

    floor_shape = std::make_unique<btStaticPlaneShape>(btVector3(0.0, 0.0, 1.0), 0.0);
    floor = std::make_unique<btRigidBody>(0.0, nullptr, floor_shape.get());
    floor->setFriction(1.0);
    floor->setUserIndex(kTagFloor);
    world->addRigidBody(floor.get(), kGroupFloor, kGroupChassis | kGroupWheel);
  }

  ~Impl() {
    if (robot) {
      for (auto& motor : robot->motors)
        world->removeMultiBodyConstraint(motor.get());
      for (auto& collider : robot->colliders)
        world->removeCollisionObject(collider.get());
      world->removeMultiBody(robot->body.get());
    }
    for (auto& k : kinematics)
      world->removeRigidBody(k.body.get());
    for (auto& m : meshes)
      world->removeRigidBody(m.body.get());
    world->removeRigidBody(floor.get());
    robot.reset();
    world.reset();
  }

  Robot& require_robot() const {
    if (!robot)
      throw std::logic_error("PhysicsWorld: no robot (call spawn_robot first)");
    return *robot;
  }

  KinematicBodyId add_kinematic(std::unique_ptr<btCollisionShape> shape,
                                const Eigen::Isometry3d& X_WK) {
    KinematicBody k;
    k.shape = std::move(shape);
    k.motion = std::make_unique<btDefaultMotionState>(to_bt(X_WK));
    k.body = std::make_unique<btRigidBody>(0.0, k.motion.get(), k.shape.get());
    k.body->setCollisionFlags(k.body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    k.body->setActivationState(DISABLE_DEACTIVATION);
    k.body->setFriction(0.5);
    k.body->setUserIndex(kTagKinematic);
    world->addRigidBody(k.body.get(), kGroupKinematic, kGroupChassis);
    kinematics.push_back(std::move(k));
    return KinematicBodyId{static_cast<int>(kinematics.size()) - 1};
  }

  void add_collider(Robot& r, int link, btCollisionShape* shape, int group, int mask,
                    double friction, int tag) {
    auto collider = std::make_unique<btMultiBodyLinkCollider>(r.body.get(), link);
    collider->setCollisionShape(shape);
    collider->setFriction(friction);
    collider->setUserIndex(tag);
    if (link < 0) {
      r.body->setBaseCollider(collider.get());
      r.chassis_collider = collider.get();
    } else {
      r.body->getLink(link).m_collider = collider.get();
    }
    world->addCollisionObject(collider.get(), group, mask);
    r.colliders.push_back(std::move(collider));
  }

  btMultiBodyJointMotor* add_motor(Robot& r, int link, double max_torque_nm) {
    auto motor = std::make_unique<btMultiBodyJointMotor>(r.body.get(), link, 0.0,
                                                         max_torque_nm * params.time_step_s);
    world->addMultiBodyConstraint(motor.get());
    r.motors.push_back(std::move(motor));
    return r.motors.back().get();
  }

  void spawn(double x_m, double y_m, double yaw_rad);
  void drive_wheel_motors(Robot& r) const;
  void step();
  bool chassis_touched_obstacle() const;
};

void PhysicsWorld::Impl::spawn(double x_m, double y_m, double yaw_rad) {
  const PioneerParams& p = params;
  auto r = std::make_unique<Robot>();
  const double cx = p.chassis_center_x_m;
  const double cz = 0.5 * (p.chassis_bottom_z_m + p.chassis_top_z_m);
  const double lz = p.chassis_top_z_m - p.chassis_bottom_z_m;
  const double half_track = 0.5 * p.track_m;
  const btQuaternion no_rotation = btQuaternion::getIdentity();
  const btVector3 at_pivot(0.0, 0.0, 0.0);
  r->X_CB = btTransform(no_rotation, btVector3(-cx, 0.0, -cz));

  r->body = std::make_unique<btMultiBody>(
      kNumLinks, p.chassis_mass_kg,
      box_inertia(p.chassis_mass_kg, p.chassis_length_m, p.chassis_width_m, lz),
      /*fixedBase=*/false, /*canSleep=*/false);
  btMultiBody& mb = *r->body;
  const btVector3 wheel_I = wheel_inertia(p.wheel_mass_kg, p.wheel_radius_m, p.wheel_width_m);
  // Offsets are from the chassis centre of mass to each joint, in the chassis frame.
  mb.setupRevolute(kLinkRightWheel, p.wheel_mass_kg, wheel_I, -1, no_rotation,
                   btVector3(0.0, 1.0, 0.0), btVector3(-cx, -half_track, p.wheel_radius_m - cz),
                   at_pivot, true);
  mb.setupRevolute(kLinkLeftWheel, p.wheel_mass_kg, wheel_I, -1, no_rotation,
                   btVector3(0.0, 1.0, 0.0), btVector3(-cx, half_track, p.wheel_radius_m - cz),
                   at_pivot, true);
  const double fork_r = 0.03;  // the swivel fork's inertia, as a small disc about z
  mb.setupRevolute(kLinkSwivel, p.caster_swivel_mass_kg,
                   btVector3(0.25, 0.25, 0.5) * (p.caster_swivel_mass_kg * fork_r * fork_r), -1,
                   no_rotation, btVector3(0.0, 0.0, 1.0),
                   btVector3(p.caster_swivel_x_m - cx, 0.0, p.caster_swivel_z_m - cz), at_pivot,
                   true);
  mb.setupRevolute(kLinkCasterWheel, p.caster_wheel_mass_kg,
                   wheel_inertia(p.caster_wheel_mass_kg, p.caster_wheel_radius_m, 0.03),
                   kLinkSwivel, no_rotation, btVector3(0.0, 1.0, 0.0),
                   btVector3(-p.caster_trail_m, 0.0, p.caster_wheel_radius_m - p.caster_swivel_z_m),
                   at_pivot, true);
  mb.finalizeMultiDof();
  mb.setHasSelfCollision(false);
  mb.setLinearDamping(0.0);
  mb.setAngularDamping(0.0);
  mb.setUseGyroTerm(true);

  const btTransform X_WB(btQuaternion(btVector3(0.0, 0.0, 1.0), yaw_rad), btVector3(x_m, y_m, 0.0));
  mb.setBaseWorldTransform(X_WB * r->X_CB.inverse());
  world->addMultiBody(r->body.get());

  // Wheels are spheres of the wheel radius: on a flat floor a sphere touches where a disc would,
  // in a single point straight under the axle (a cylinder's contact on a plane jumps between its
  // rim edges, an asymmetry that would steer the robot).
  r->chassis_shape = std::make_unique<btBoxShape>(
      btVector3(0.5 * p.chassis_length_m, 0.5 * p.chassis_width_m, 0.5 * lz));
  r->chassis_shape->setMargin(0.005);
  r->wheel_shape = std::make_unique<btSphereShape>(p.wheel_radius_m);
  r->caster_shape = std::make_unique<btSphereShape>(p.caster_wheel_radius_m);
  const int obstacles = kGroupFloor | kGroupStatic | kGroupKinematic;
  add_collider(*r, -1, r->chassis_shape.get(), kGroupChassis, obstacles, 0.5, kTagChassis);
  add_collider(*r, kLinkRightWheel, r->wheel_shape.get(), kGroupWheel, kGroupFloor,
               p.wheel_friction, kTagWheel);
  add_collider(*r, kLinkLeftWheel, r->wheel_shape.get(), kGroupWheel, kGroupFloor, p.wheel_friction,
               kTagWheel);
  add_collider(*r, kLinkCasterWheel, r->caster_shape.get(), kGroupWheel, kGroupFloor,
               p.caster_friction, kTagWheel);
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  world_to_local.resize(kNumLinks + 1);
  local_origin.resize(kNumLinks + 1);
  mb.forwardKinematics(world_to_local, local_origin);
  mb.updateCollisionObjectWorldTransforms(world_to_local, local_origin);

  r->motor_right = add_motor(*r, kLinkRightWheel, p.wheel_max_torque_nm);
  r->motor_left = add_motor(*r, kLinkLeftWheel, p.wheel_max_torque_nm);
  // Free joints: a zero-velocity constraint whose impulse is capped at friction * dt is Coulomb
  // friction, not a drive (it never adds energy).
  if (p.caster_swivel_friction_nm > 0.0)
    add_motor(*r, kLinkSwivel, p.caster_swivel_friction_nm);
  if (p.caster_wheel_friction_nm > 0.0) {
    add_motor(*r, kLinkCasterWheel, p.caster_wheel_friction_nm);
  }

  r->odometry.reset({x_m, y_m, yaw_rad}, 0, 0);
  robot = std::move(r);
}

bool PhysicsWorld::Impl::chassis_touched_obstacle() const {
  const int manifolds = dispatcher->getNumManifolds();
  for (int i = 0; i < manifolds; ++i) {
    const btPersistentManifold* m = dispatcher->getManifoldByIndexInternal(i);
    const btCollisionObject* a = m->getBody0();
    const btCollisionObject* b = m->getBody1();
    const btCollisionObject* other = nullptr;
    if (a == robot->chassis_collider)
      other = b;
    if (b == robot->chassis_collider)
      other = a;
    if (other == nullptr)
      continue;
    if (other->getUserIndex() != kTagStatic && other->getUserIndex() != kTagKinematic)
      continue;
    for (int j = 0; j < m->getNumContacts(); ++j) {
      if (m->getContactPoint(j).getDistance() <= 0.0)
        return true;
    }
  }
  return false;
}

// Each wheel motor servos its joint to the speed target and to the reference angle, the target's
// integral: a PI speed loop. The angle term removes the steady velocity error the iterative
// solver leaves (without it a parked robot creeps by tens of micrometres per second) and holds
// the wheels at zero command, as the robot's own servo does. Anti-windup: the reference stays
// within kWindow of the wheel's angle, so a blocked wheel does not store a jump for later.
void PhysicsWorld::Impl::drive_wheel_motors(Robot& r) const {
  constexpr double kWindow = 0.05;    // rad, 5 mm of tyre
  constexpr double kAngleGain = 0.2;  // fraction of the angle error corrected per step
  const double dt = params.time_step_s;
  const auto servo = [&](btMultiBodyJointMotor* motor, int link, double target_radps,
                         double& reference) {
    const double angle = r.body->getJointPos(link);
    reference = std::clamp(reference, angle - kWindow, angle + kWindow);
    motor->setPositionTarget(reference, kAngleGain);
    motor->setVelocityTarget(target_radps, 1.0);
    reference += target_radps * dt;
  };
  servo(r.motor_left, kLinkLeftWheel, r.wheel_targets_radps.left, r.reference_angle_rad.left);
  servo(r.motor_right, kLinkRightWheel, r.wheel_targets_radps.right, r.reference_angle_rad.right);
}

void PhysicsWorld::Impl::step() {
  const double dt = params.time_step_s;
  if (robot) {
    Robot& r = *robot;
    const BodyVelocity shaped = r.shaper.step(params, r.command, dt);
    r.wheel_targets_radps = wheel_speed_targets_radps(params, shaped);
    drive_wheel_motors(r);
  }
  world->stepSimulation(dt, 0, dt);
  ++steps;
  if (!robot)
    return;

  Robot& r = *robot;
  const double angle_left = r.body->getJointPos(kLinkLeftWheel);
  const double angle_right = r.body->getJointPos(kLinkRightWheel);
  double noise_left = 1.0;
  double noise_right = 1.0;
  if (params.encoder_noise_fraction > 0.0) {
    noise_left += params.encoder_noise_fraction * normal(*rng);
    noise_right += params.encoder_noise_fraction * normal(*rng);
  }
  r.encoder_left.add_rotation((angle_left - r.last_angle_left_rad) * noise_left);
  r.encoder_right.add_rotation((angle_right - r.last_angle_right_rad) * noise_right);
  r.last_angle_left_rad = angle_left;
  r.last_angle_right_rad = angle_right;
  r.odometry.update(params, r.encoder_left.ticks(params.encoder_ticks_per_rev),
                    r.encoder_right.ticks(params.encoder_ticks_per_rev));
  r.collided = chassis_touched_obstacle();
}

PhysicsWorld::PhysicsWorld(const PioneerParams& params, std::mt19937_64& rng)
    : impl_(std::make_unique<Impl>(params, rng)) {}
PhysicsWorld::~PhysicsWorld() = default;
PhysicsWorld::PhysicsWorld(PhysicsWorld&&) noexcept = default;
PhysicsWorld& PhysicsWorld::operator=(PhysicsWorld&&) noexcept = default;

const PioneerParams& PhysicsWorld::params() const {
  return impl_->params;
}

void PhysicsWorld::add_static_mesh(std::span<const Eigen::Vector3d> vertices_m,
                                   std::span<const std::array<std::uint32_t, 3>> triangles,
                                   std::string_view name) {
  const std::string where(name);
  if (triangles.empty())
    throw InputError(where_what(where, "static mesh has no triangles"));
  for (std::size_t i = 0; i < vertices_m.size(); ++i) {
    if (!vertices_m[i].allFinite()) {
      throw InputError(where_what(where, "vertex " + std::to_string(i) + " is not finite"));
    }
  }
  StaticMesh m;
  m.mesh =
      std::make_unique<btTriangleMesh>(/*use32bitIndices=*/true, /*use4componentVertices=*/true);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (const std::uint32_t index : triangles[t]) {
      if (index >= vertices_m.size()) {
        throw InputError(where_what(where, "triangle " + std::to_string(t) + " refers to vertex " +
                                               std::to_string(index) + " of " +
                                               std::to_string(vertices_m.size())));
      }
    }
    m.mesh->addTriangle(to_bt(vertices_m[triangles[t][0]]), to_bt(vertices_m[triangles[t][1]]),
                        to_bt(vertices_m[triangles[t][2]]));
  }
  m.shape =
      std::make_unique<btBvhTriangleMeshShape>(m.mesh.get(), /*useQuantizedAabbCompression=*/true);
  m.body = std::make_unique<btRigidBody>(0.0, nullptr, m.shape.get());
  m.body->setFriction(0.5);
  m.body->setUserIndex(kTagStatic);
  impl_->world->addRigidBody(m.body.get(), kGroupStatic, kGroupChassis);
  impl_->meshes.push_back(std::move(m));
}

KinematicBodyId PhysicsWorld::add_kinematic_box(const Eigen::Vector3d& half_extents_m,
                                                const Eigen::Isometry3d& X_WK) {
  if (!half_extents_m.allFinite() || (half_extents_m.array() <= 0.0).any()) {
    throw std::invalid_argument("add_kinematic_box: half extents must be finite and > 0");
  }
  auto shape = std::make_unique<btBoxShape>(to_bt(half_extents_m));
  shape->setMargin(std::min(0.01, 0.5 * half_extents_m.minCoeff()));
  return impl_->add_kinematic(std::move(shape), X_WK);
}

KinematicBodyId PhysicsWorld::add_kinematic_capsule(double radius_m, double height_m,
                                                    const Eigen::Isometry3d& X_WK) {
  if (!(radius_m > 0.0) || !(height_m >= 2.0 * radius_m) || !std::isfinite(height_m)) {
    throw std::invalid_argument("add_kinematic_capsule: need radius > 0 and height >= 2 radius");
  }
  return impl_->add_kinematic(
      std::make_unique<btCapsuleShapeZ>(radius_m, height_m - 2.0 * radius_m), X_WK);
}

void PhysicsWorld::set_kinematic_pose(KinematicBodyId id, const Eigen::Isometry3d& X_WK) {
  if (id.value < 0 || id.value >= static_cast<int>(impl_->kinematics.size())) {
    throw std::out_of_range("set_kinematic_pose: unknown kinematic body " +
                            std::to_string(id.value));
  }
  impl_->kinematics[static_cast<std::size_t>(id.value)].motion->setWorldTransform(to_bt(X_WK));
}

void PhysicsWorld::spawn_robot(double x_m, double y_m, double yaw_rad) {
  if (impl_->robot)
    throw std::logic_error("PhysicsWorld::spawn_robot: the robot exists already");
  if (!std::isfinite(x_m) || !std::isfinite(y_m) || !std::isfinite(yaw_rad)) {
    throw std::invalid_argument("PhysicsWorld::spawn_robot: pose must be finite");
  }
  impl_->spawn(x_m, y_m, yaw_rad);
}

void PhysicsWorld::set_command(double v_mps, double omega_radps) {
  if (!std::isfinite(v_mps) || !std::isfinite(omega_radps)) {
    throw std::invalid_argument("PhysicsWorld::set_command: command must be finite");
  }
  impl_->require_robot().command = {v_mps, omega_radps};
}

void PhysicsWorld::step() {
  impl_->step();
}

double PhysicsWorld::time_s() const {
  return static_cast<double>(impl_->steps) * impl_->params.time_step_s;
}

std::int64_t PhysicsWorld::step_count() const {
  return impl_->steps;
}

bool PhysicsWorld::has_robot() const {
  return impl_->robot != nullptr;
}

StampedPose PhysicsWorld::ground_truth() const {
  const Robot& r = impl_->require_robot();
  const btTransform X_WB = r.body->getBaseWorldTransform() * r.X_CB;
  const btQuaternion q = X_WB.getRotation();
  StampedPose pose;
  pose.t_s = time_s();
  pose.position_m = {X_WB.getOrigin().x(), X_WB.getOrigin().y(), X_WB.getOrigin().z()};
  pose.orientation = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized();
  return pose;
}

Pose2D PhysicsWorld::ground_truth_2d() const {
  const StampedPose pose = ground_truth();
  return {pose.position_m.x(), pose.position_m.y(), yaw_of(pose.orientation)};
}

Pose2D PhysicsWorld::odometry() const {
  Pose2D pose = impl_->require_robot().odometry.pose();
  pose.yaw_rad = wrap_angle(pose.yaw_rad);
  return pose;
}

bool PhysicsWorld::robot_collided() const {
  return impl_->require_robot().collided;
}

RobotState PhysicsWorld::robot_state() const {
  const Robot& r = impl_->require_robot();
  const PioneerParams& p = impl_->params;
  RobotState s;
  s.t_s = time_s();
  s.ground_truth = ground_truth();
  s.ground_truth_2d = ground_truth_2d();
  s.odometry = odometry();
  // Velocity of the base point B: v_B = v_C + omega x (p_B - p_C), then along the heading.
  const btTransform X_WC = r.body->getBaseWorldTransform();
  const btVector3 p_B = (X_WC * r.X_CB).getOrigin();
  const btVector3 omega = r.body->getBaseOmega();
  const btVector3 v_B = r.body->getBaseVel() + omega.cross(p_B - X_WC.getOrigin());
  const double yaw = s.ground_truth_2d.yaw_rad;
  s.velocity = {v_B.x() * std::cos(yaw) + v_B.y() * std::sin(yaw), omega.z()};
  s.shaped_command = r.shaper.current();
  s.wheel_targets_radps = r.wheel_targets_radps;
  s.wheel_speeds_radps = {r.body->getJointVel(kLinkLeftWheel),
                          r.body->getJointVel(kLinkRightWheel)};
  s.caster_swivel_rad = wrap_angle(r.body->getJointPos(kLinkSwivel));
  s.ticks_left = r.encoder_left.ticks(p.encoder_ticks_per_rev);
  s.ticks_right = r.encoder_right.ticks(p.encoder_ticks_per_rev);
  s.collided = r.collided;
  return s;
}

double yaw_of(const Eigen::Quaterniond& q) {
  return std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()),
                    1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
}

}  // namespace minav::engine
