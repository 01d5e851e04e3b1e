// Where the robot fits (PlacementChecker), and what the physics does to it for the repeat's
// faults: lifted and put down elsewhere, a slippery floor, a weak motor.
#include "engine/physics/placement.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "engine/physics/physics_world.hpp"

namespace {

using minav::engine::FloorTriangle;
using minav::engine::PhysicsWorld;
using minav::engine::PioneerParams;
using minav::engine::PlacementChecker;

// A 4 x 4 m floor from (0, 0) to (4, 4) (two triangles) with a wall along x = 3 from y = 0 to
// y = 2, 1 m high.
struct SmallWorld {
  std::vector<Eigen::Vector3d> vertices{{3, 0, 0}, {3, 2, 0}, {3, 2, 1}, {3, 0, 1}};
  std::vector<std::array<std::uint32_t, 3>> triangles{{0, 1, 2}, {0, 2, 3}};
  std::vector<FloorTriangle> floor{
      FloorTriangle{Eigen::Vector2d(0, 0), Eigen::Vector2d(4, 0), Eigen::Vector2d(4, 4)},
      FloorTriangle{Eigen::Vector2d(0, 0), Eigen::Vector2d(4, 4), Eigen::Vector2d(0, 4)}};
};

TEST(Placement, TheChassisMustBeClearOfWallsAndTheWheelsOnTheFloor) {
  const SmallWorld w;
  const PlacementChecker checker(PioneerParams{}, w.vertices, w.triangles, w.floor);
  EXPECT_TRUE(checker.has_floor());
  EXPECT_EQ(checker.problem_at(1.0, 1.0, 0.0), "");
  // Facing the wall: the chassis front (0.455 / 2 - 0.045 = 0.18 m ahead) reaches x = 3 from
  // 2.82 m on.
  EXPECT_EQ(checker.problem_at(2.78, 1.0, 0.0), "");
  const std::string in_wall = checker.problem_at(2.9, 1.0, 0.0);
  EXPECT_NE(in_wall.find("its chassis (0.455 x 0.381 m, 0.060 to 0.237 m above the floor) "
                         "overlaps the world's geometry at (3.000, "),
            std::string::npos)
      << in_wall;
  // Past the wall's end the robot fits, even with its nose beyond x = 3.
  EXPECT_EQ(checker.problem_at(2.9, 3.0, 0.0), "");
  // Turned so that the wall runs along its side.
  EXPECT_EQ(checker.problem_at(2.7, 1.0, std::numbers::pi / 2), "");
  EXPECT_NE(checker.problem_at(2.85, 1.0, std::numbers::pi / 2), "");
  // Off the floor: the first support point that is (the caster trails 0.21 m behind).
  EXPECT_EQ(checker.problem_at(0.1, 1.0, 0.0), "its caster at (-0.111, 1.000) m is off the floor");
  EXPECT_EQ(checker.problem_at(1.0, 0.1, 0.0),
            "its right wheel at (1.000, -0.065) m is off the floor");
  EXPECT_EQ(checker.problem_at(-2.0, 1.0, 0.0),
            "its base origin at (-2.000, 1.000) m is off the floor");
  EXPECT_TRUE(checker.within_extent(1.0, 1.0));
  EXPECT_FALSE(checker.within_extent(-2.0, 1.0));
}

TEST(Placement, AWorldWithoutFloorGeometryHasItsFloorEverywhere) {
  const SmallWorld w;
  const PlacementChecker walls_only(PioneerParams{}, w.vertices, w.triangles, {});
  EXPECT_FALSE(walls_only.has_floor());
  EXPECT_EQ(walls_only.problem_at(-20.0, 1.0, 0.0), "");
  EXPECT_NE(walls_only.problem_at(2.9, 1.0, 0.0), "");
  const PlacementChecker nothing(PioneerParams{}, {}, {}, {});
  EXPECT_EQ(nothing.problem_at(2.9, 1.0, 0.0), "");
  EXPECT_TRUE(nothing.within_extent(1e3, 1e3));
}

// Drives straight at 0.3 m/s for `steps` steps.
void drive(PhysicsWorld& world, int steps, double omega = 0.0) {
  for (int i = 0; i < steps; ++i) {
    world.set_command(0.3, omega);
    world.step();
  }
}

TEST(PhysicsFaults, AMovedRobotRestsWhereItIsPutAndItsOdometryDoesNotSeeIt) {
  std::mt19937_64 rng(1);
  PhysicsWorld world(PioneerParams{}, rng);
  world.spawn_robot(1.0, 2.0, 0.0);
  drive(world, 480);
  const auto before = world.ground_truth_2d();
  const auto odometry = world.odometry();
  world.move_robot(0.5, -0.25, 10.0 * std::numbers::pi / 180.0);
  const auto after = world.robot_state();
  EXPECT_NEAR(after.ground_truth_2d.x_m, before.x_m + 0.5, 1e-9);
  EXPECT_NEAR(after.ground_truth_2d.y_m, before.y_m - 0.25, 1e-9);
  EXPECT_NEAR(after.ground_truth_2d.yaw_rad, before.yaw_rad + 10.0 * std::numbers::pi / 180.0,
              1e-9);
  EXPECT_EQ(after.velocity.v_mps, 0.0);
  EXPECT_EQ(after.velocity.omega_radps, 0.0);
  EXPECT_EQ(after.wheel_speeds_radps.left, 0.0);
  EXPECT_EQ(after.odometry.x_m, odometry.x_m);
  EXPECT_EQ(after.odometry.y_m, odometry.y_m);
  // It drives on from there, and the odometry goes on from where it was.
  drive(world, 240);
  const auto later = world.robot_state();
  EXPECT_FALSE(later.collided);
  EXPECT_GT(later.ground_truth_2d.x_m, after.ground_truth_2d.x_m + 0.1);
  EXPECT_NEAR(later.ground_truth_2d.yaw_rad, after.ground_truth_2d.yaw_rad, 0.02);
  EXPECT_NEAR(later.odometry.yaw_rad, odometry.yaw_rad, 0.02);
  EXPECT_GT(later.odometry.x_m, odometry.x_m + 0.1);
  EXPECT_THROW(world.move_robot(NAN, 0.0, 0.0), std::invalid_argument);
}

TEST(PhysicsFaults, AWeakMotorTurnsTheRobotTowardItsWheel) {
  const auto heading_after = [](double left_fraction) {
    std::mt19937_64 rng(1);
    PhysicsWorld world(PioneerParams{}, rng);
    world.spawn_robot(0.0, 0.0, 0.0);
    world.set_wheel_torque_fraction(left_fraction, 1.0);
    drive(world, 480);
    return world.ground_truth_2d().yaw_rad;
  };
  EXPECT_NEAR(heading_after(1.0), 0.0, 1e-3);
  // A left motor at 2 % of its torque lags behind the right one: the robot turns to the left
  // (positive yaw).
  EXPECT_GT(heading_after(0.02), 0.05);
  std::mt19937_64 rng(1);
  PhysicsWorld world(PioneerParams{}, rng);
  world.spawn_robot(0.0, 0.0, 0.0);
  EXPECT_THROW(world.set_wheel_torque_fraction(1.5, 1.0), std::invalid_argument);
  EXPECT_THROW(world.set_wheel_friction(-0.1, 0.9), std::invalid_argument);
}

TEST(PhysicsFaults, ATyreWithoutGripSpinsAndTheOdometryOverCounts) {
  // On a floor without grip under the left tyre, the robot turns toward it; the odometry, which
  // counts wheel turns, does not see the turn as it happened.
  std::mt19937_64 rng(1);
  PhysicsWorld world(PioneerParams{}, rng);
  world.spawn_robot(0.0, 0.0, 0.0);
  world.set_wheel_friction(0.0, PioneerParams{}.wheel_friction);
  drive(world, 480);
  const auto state = world.robot_state();
  EXPECT_GT(state.ground_truth_2d.yaw_rad, 0.05);
  EXPECT_GT(std::abs(state.odometry.yaw_rad - state.ground_truth_2d.yaw_rad), 0.05);
}

}  // namespace
