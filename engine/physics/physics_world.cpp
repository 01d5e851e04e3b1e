#include "engine/physics/physics_world.hpp"

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyMLCPConstraintSolver.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "engine/physics/internal/bullet_common.hpp"
#include "engine/physics/internal/gauss_seidel_lcp.hpp"
#include "engine/physics/internal/pioneer_robot.hpp"

namespace minav::engine {

using namespace internal;

namespace {

// Contact manifolds and collision algorithms pooled per world (see Impl's constructor).
constexpr int kPoolSize = 256;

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

}  // namespace

struct PhysicsWorld::Impl {
  PioneerParams params;
  std::mt19937_64* rng = nullptr;
  std::normal_distribution<double> normal{0.0, 1.0};
  std::int64_t steps = 0;

  std::unique_ptr<btDefaultCollisionConfiguration> configuration;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  // The constraints of a step as one mixed LCP (btMultiBodyMLCPConstraintSolver), solved by
  // projected Gauss-Seidel sweeps over its matrix (GaussSeidelLcp). Bullet's sequential-impulse
  // solver for multibodies sweeps the same rows, but 50 of its sweeps left the robot's path 10-20
  // times farther from the converged solution (1000 sweeps of either) than 50 sweeps of the matrix,
  // and took 70 % more time: after 60 s at v = 1 m/s, w = 1.5 rad/s, 16 mm against
  // 0.8 mm. The matrix form bounds each of a contact's two friction rows by mu times its normal
  // impulse (a friction box on axes set by the contact normal) instead of the sequential-impulse
  // solver's friction cone: the same while a contact sticks, up to sqrt(2) more where it slides
  // across both axes. Converged, both give the same paths to a micrometre, reversing (the caster
  // flips) and turning in place at full rate included; a collision ends a run before the chassis
  // slides along a wall or a walker. The robot is the only dynamic body (meshes and walkers are
  // static or kinematic), so the rigid-body and multibody systems, which this solver solves
  // apart, do not interact.
  std::unique_ptr<GaussSeidelLcp> lcp;
  std::unique_ptr<btMultiBodyMLCPConstraintSolver> solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;

  std::unique_ptr<btStaticPlaneShape> floor_shape;
  std::unique_ptr<btRigidBody> floor;
  std::vector<StaticMesh> meshes;
  std::vector<KinematicBody> kinematics;
  std::unique_ptr<PioneerRobot> robot;
  bool robot_collided = false;

  Impl(const PioneerParams& p, std::mt19937_64& r) : params(p), rng(&r) {
    validate(params);
    // Pools for 256 contact manifolds and collision algorithms instead of Bullet's 4096: the robot
    // meets the floor, a few wall or furniture triangles and the walkers, and Bullet allocates
    // past a full pool. The full pools cost 20 ms of first-touch page faults per world here.
    btDefaultCollisionConstructionInfo pools;
    pools.m_defaultMaxPersistentManifoldPoolSize = kPoolSize;
    pools.m_defaultMaxCollisionAlgorithmPoolSize = kPoolSize;
    configuration = std::make_unique<btDefaultCollisionConfiguration>(pools);
    dispatcher = std::make_unique<btCollisionDispatcher>(configuration.get());
    broadphase = std::make_unique<btDbvtBroadphase>();
    lcp = std::make_unique<GaussSeidelLcp>();
    solver = std::make_unique<btMultiBodyMLCPConstraintSolver>(lcp.get());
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
    robot.reset();  // removes itself from the world
    for (auto& k : kinematics)
      world->removeRigidBody(k.body.get());
    for (auto& m : meshes)
      world->removeRigidBody(m.body.get());
    world->removeRigidBody(floor.get());
    world.reset();
  }

  PioneerRobot& require_robot() const {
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
    k.body->setFriction(1.0);
    k.body->setUserIndex(kTagKinematic);
    world->addRigidBody(k.body.get(), kGroupKinematic, kGroupChassis);
    kinematics.push_back(std::move(k));
    return KinematicBodyId{static_cast<int>(kinematics.size()) - 1};
  }

  // Whether the chassis has a contact point at or below zero distance with a mesh or a
  // kinematic body, after the last step's collision detection.
  bool chassis_touched_obstacle() const {
    const btCollisionObject* chassis = robot->chassis_collider();
    const int manifolds = dispatcher->getNumManifolds();
    for (int i = 0; i < manifolds; ++i) {
      const btPersistentManifold* m = dispatcher->getManifoldByIndexInternal(i);
      const btCollisionObject* other = nullptr;
      if (m->getBody0() == chassis)
        other = m->getBody1();
      if (m->getBody1() == chassis)
        other = m->getBody0();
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

  void step() {
    if (robot)
      robot->before_step();
    // One step of exactly time_step_s: maxSubSteps = 0 disables Bullet's fixed-step
    // accumulator and its interpolated motion states.
    world->stepSimulation(params.time_step_s, 0, params.time_step_s);
    ++steps;
    if (!robot)
      return;
    robot->after_step(*rng, normal);
    robot_collided = chassis_touched_obstacle();
  }
};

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
  m.shape = std::make_unique<btBvhTriangleMeshShape>(m.mesh.get(),
                                                     /*useQuantizedAabbCompression=*/true);
  m.body = std::make_unique<btRigidBody>(0.0, nullptr, m.shape.get());
  m.body->setFriction(1.0);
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
  impl_->robot = std::make_unique<PioneerRobot>(*impl_->world, impl_->params, x_m, y_m, yaw_rad);
}

void PhysicsWorld::set_command(double v_mps, double omega_radps) {
  if (!std::isfinite(v_mps) || !std::isfinite(omega_radps)) {
    throw std::invalid_argument("PhysicsWorld::set_command: command must be finite");
  }
  impl_->require_robot().set_command({v_mps, omega_radps});
}

void PhysicsWorld::move_robot(double dx_m, double dy_m, double dyaw_rad) {
  if (!std::isfinite(dx_m) || !std::isfinite(dy_m) || !std::isfinite(dyaw_rad)) {
    throw std::invalid_argument("PhysicsWorld::move_robot: displacement must be finite");
  }
  PioneerRobot& robot = impl_->require_robot();
  const btTransform X_WB = robot.X_WB();
  // Turned about the vertical through the base origin, then shifted: the base keeps its height,
  // roll and pitch on the floor.
  btTransform turned(btQuaternion(btVector3(0.0, 0.0, 1.0), dyaw_rad) * X_WB.getRotation(),
                     X_WB.getOrigin() + btVector3(dx_m, dy_m, 0.0));
  robot.place_at_rest(turned);
}

void PhysicsWorld::set_wheel_friction(double left, double right) {
  if (!(left >= 0.0) || !(right >= 0.0) || !std::isfinite(left) || !std::isfinite(right)) {
    throw std::invalid_argument("PhysicsWorld::set_wheel_friction: need finite values >= 0");
  }
  impl_->require_robot().set_wheel_friction(left, right);
}

void PhysicsWorld::set_wheel_torque_fraction(double left, double right) {
  if (!(left >= 0.0 && left <= 1.0) || !(right >= 0.0 && right <= 1.0)) {
    throw std::invalid_argument("PhysicsWorld::set_wheel_torque_fraction: need values in 0..1");
  }
  impl_->require_robot().set_torque_fraction(left, right);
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
  const btTransform X_WB = impl_->require_robot().X_WB();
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
  Pose2D pose = impl_->require_robot().odometry().pose();
  pose.yaw_rad = wrap_angle(pose.yaw_rad);
  return pose;
}

bool PhysicsWorld::robot_collided() const {
  (void)impl_->require_robot();
  return impl_->robot_collided;
}

RobotState PhysicsWorld::robot_state() const {
  RobotState s;
  impl_->require_robot().fill(s);
  s.t_s = time_s();
  s.ground_truth = ground_truth();
  s.ground_truth_2d = ground_truth_2d();
  s.odometry = odometry();
  s.collided = impl_->robot_collided;
  return s;
}

double yaw_of(const Eigen::Quaterniond& q) {
  return std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()),
                    1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
}

}  // namespace minav::engine
