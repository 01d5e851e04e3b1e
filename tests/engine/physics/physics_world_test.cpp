// The physics world: determinism, rest, collisions with meshes and kinematic bodies, input checks.
#include "engine/physics/physics_world.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "core/error.hpp"
#include "engine/io/tum.hpp"
#include "tests/engine/physics/drive_helpers.hpp"

namespace {

using minav::engine::KinematicBodyId;
using minav::engine::PhysicsWorld;
using minav::engine::PioneerParams;
using minav::engine::RobotState;
using minav::engine::StampedPose;
using namespace minav::engine::testing;

// A vertical wall across the x axis at x = wall_x_m, 4 m wide and 2 m high (two triangles).
void add_wall(PhysicsWorld& world, double wall_x_m) {
  const std::vector<Eigen::Vector3d> vertices{
      {wall_x_m, -2.0, 0.0}, {wall_x_m, 2.0, 0.0}, {wall_x_m, 2.0, 2.0}, {wall_x_m, -2.0, 2.0}};
  const std::vector<std::array<std::uint32_t, 3>> triangles{{0, 1, 2}, {0, 2, 3}};
  world.add_static_mesh(vertices, triangles, "wall");
}

// One run of a drive with a turn, a wall and a person crossing far away; returns the TUM bytes.
std::string run_to_tum(const std::filesystem::path& file) {
  std::mt19937_64 rng(42);
  PioneerParams params;
  params.encoder_noise_fraction = 0.01;
  PhysicsWorld world(params, rng);
  add_wall(world, 20.0);
  const KinematicBodyId person =
      world.add_kinematic_capsule(0.25, 1.7, Eigen::Isometry3d(Eigen::Translation3d(5, 5, 0.85)));
  world.spawn_robot(0.0, 0.0, 0.0);
  std::vector<StampedPose> poses{world.ground_truth()};
  for (int i = 0; i < 2400; ++i) {
    world.set_command(0.5, i < 1200 ? 0.0 : 0.6);
    world.set_kinematic_pose(person,
                             Eigen::Isometry3d(Eigen::Translation3d(5.0, 5.0 - 0.005 * i, 0.85)));
    world.step();
    poses.push_back(world.ground_truth());
  }
  minav::engine::write_tum(file, poses);
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(PhysicsWorld, TwoRunsGiveByteIdenticalTrajectories) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string a = run_to_tum(dir / "minav_physics_determinism_a.tum");
  const std::string b = run_to_tum(dir / "minav_physics_determinism_b.tum");
  EXPECT_GT(a.size(), 2400u * 8u);
  EXPECT_EQ(a, b);
}

TEST(PhysicsWorld, RobotAtRestDoesNotJitter) {
  const auto states = drive({{0.0, 0.0, 5.0}});
  double max_move_m = 0.0;
  double max_speed = 0.0;
  for (const RobotState& s : states) {
    max_move_m = std::max(max_move_m, s.ground_truth.position_m.norm());
    max_speed = std::max(max_speed, std::abs(s.velocity.v_mps) + std::abs(s.velocity.omega_radps));
  }
  std::printf("rest: largest displacement %.3g m, largest speed %.3g\n", max_move_m, max_speed);
  EXPECT_LT(max_move_m, 1e-4);
  EXPECT_LT(max_speed, 1e-3);
  EXPECT_LT(max_tilt_rad(states), 1e-3);
  EXPECT_EQ(states.back().ticks_left, 0);
  EXPECT_EQ(states.back().ticks_right, 0);
}

TEST(PhysicsWorld, RobotDoesNotCreepAfterAStop) {
  const auto states = drive({{0.5, 0.3, 4.0}, {0.0, 0.0, 4.0}, {0.0, 0.0, 10.0}});
  const RobotState& stopped = states[index_at(states, 8.0)];
  const RobotState& end = states.back();
  const double creep_m = std::hypot(end.ground_truth_2d.x_m - stopped.ground_truth_2d.x_m,
                                    end.ground_truth_2d.y_m - stopped.ground_truth_2d.y_m);
  const double turn_rad = std::abs(end.ground_truth_2d.yaw_rad - stopped.ground_truth_2d.yaw_rad);
  std::printf("creep over 10 s at zero command: %.3g m, %.3g rad\n", creep_m, turn_rad);
  EXPECT_LT(creep_m, 1e-4);
  EXPECT_LT(turn_rad, 1e-4);
  EXPECT_EQ(end.ticks_left, stopped.ticks_left);
  EXPECT_EQ(end.ticks_right, stopped.ticks_right);
}

TEST(PhysicsWorld, ChassisHittingAWallIsReported) {
  std::mt19937_64 rng(1);
  PhysicsWorld world(PioneerParams{}, rng);
  add_wall(world, 1.0);
  world.spawn_robot(0.0, 0.0, 0.0);
  world.set_command(0.3, 0.0);
  double hit_at_x = -1.0;
  for (int i = 0; i < 240 * 10 && hit_at_x < 0.0; ++i) {
    world.step();
    if (world.robot_collided())
      hit_at_x = world.ground_truth_2d().x_m;
  }
  // The chassis front is 0.455 / 2 - 0.045 = 0.1825 m ahead of the axle.
  ASSERT_GT(hit_at_x, 0.0) << "no collision reported";
  EXPECT_NEAR(hit_at_x + 0.1825, 1.0, 0.01);
  // Pushing on: the wall holds, the tyres slip, the robot stays upright and the contact stays.
  for (int i = 0; i < 240 * 3; ++i) {
    world.step();
    ASSERT_TRUE(world.robot_collided()) << "at t = " << world.time_s();
    ASSERT_LT(world.ground_truth_2d().x_m + 0.1825, 1.005);
    ASSERT_LT(tilt_rad(world.robot_state()), 0.02);
  }
}

TEST(PhysicsWorld, NoCollisionReportedInTheOpen) {
  std::mt19937_64 rng(1);
  PhysicsWorld world(PioneerParams{}, rng);
  add_wall(world, 3.0);
  world.spawn_robot(0.0, 0.0, 0.0);
  world.set_command(0.3, 0.0);
  for (int i = 0; i < 240 * 5; ++i) {
    world.step();
    ASSERT_FALSE(world.robot_collided()) << "at t = " << world.time_s();
  }
}

TEST(PhysicsWorld, KinematicBodyPushesAndIsReported) {
  std::mt19937_64 rng(1);
  PhysicsWorld world(PioneerParams{}, rng);
  world.spawn_robot(0.0, 0.0, 0.0);
  // A box walking in from the left at 0.5 m/s toward the robot's side (chassis half width 0.19).
  const auto pose = [](double y) {
    return Eigen::Isometry3d(Eigen::Translation3d(-0.045, y, 0.5));
  };
  const KinematicBodyId box = world.add_kinematic_box({0.2, 0.2, 0.5}, pose(1.0));
  bool collided = false;
  for (int i = 0; i < 240 * 2; ++i) {
    world.set_kinematic_pose(box, pose(1.0 - 0.5 * (i + 1) / 240.0));
    world.step();
    collided = collided || world.robot_collided();
  }
  EXPECT_TRUE(collided);
  // The box went through y = 0; the robot was shoved to the right.
  EXPECT_LT(world.ground_truth_2d().y_m, -0.05);
}

TEST(PhysicsWorld, GroundTruthIsTheAxleMidpointOnTheFloor) {
  std::mt19937_64 rng(1);
  PhysicsWorld world(PioneerParams{}, rng);
  world.spawn_robot(1.5, -2.0, 0.7);
  for (int i = 0; i < 240; ++i)
    world.step();
  const StampedPose pose = world.ground_truth();
  EXPECT_NEAR(pose.position_m.x(), 1.5, 1e-4);
  EXPECT_NEAR(pose.position_m.y(), -2.0, 1e-4);
  EXPECT_NEAR(pose.position_m.z(), 0.0, 1e-3);
  EXPECT_NEAR(world.ground_truth_2d().yaw_rad, 0.7, 1e-4);
  EXPECT_NEAR(world.odometry().yaw_rad, 0.7, 1e-12);
  EXPECT_DOUBLE_EQ(pose.t_s, 1.0);
  EXPECT_DOUBLE_EQ(world.time_s(), 240 * (1.0 / 240.0));
}

TEST(PhysicsWorld, RejectsBadParametersAndMeshes) {
  std::mt19937_64 rng(1);
  PioneerParams slow;
  slow.time_step_s = 0.01;
  EXPECT_THROW(PhysicsWorld(slow, rng), minav::InputError);
  PioneerParams massless;
  massless.chassis_mass_kg = 0.0;
  try {
    PhysicsWorld world(massless, rng);
    FAIL() << "expected an InputError";
  } catch (const minav::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("chassis_mass_kg"), std::string::npos) << e.what();
  }

  PhysicsWorld world(PioneerParams{}, rng);
  const std::vector<Eigen::Vector3d> vertices{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const std::vector<std::array<std::uint32_t, 3>> bad{{0, 1, 3}};
  try {
    world.add_static_mesh(vertices, bad, "room.obj");
    FAIL() << "expected an InputError";
  } catch (const minav::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("room.obj"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("vertex 3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(world.add_static_mesh(vertices, {}, "empty"), minav::InputError);
  EXPECT_THROW((void)world.ground_truth(), std::logic_error);
  EXPECT_THROW(world.set_command(0.1, 0.0), std::logic_error);
  world.spawn_robot(0, 0, 0);
  EXPECT_THROW(world.spawn_robot(0, 0, 0), std::logic_error);
  EXPECT_THROW(world.set_command(std::nan(""), 0.0), std::invalid_argument);
  EXPECT_THROW(world.set_kinematic_pose(KinematicBodyId{3}, Eigen::Isometry3d::Identity()),
               std::out_of_range);
}

}  // namespace
