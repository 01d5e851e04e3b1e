#include "navigation/localization/path_progress.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/error.hpp"

namespace minav::navigation {
namespace {

constexpr double kPi = std::numbers::pi;

// Key images at 0, 1, 2, 3 m: straight, then a turn left of 0.9 pi over the second metre and
// 0.15 pi more over the third, the last yaw written wrapped (as odometry reports it).
std::vector<KeyImageOdometry> taught() {
  return {{0.0, {0.0, 0.0, 0.0}},
          {1.0, {1.0, 0.0, 0.0}},
          {2.0, {1.2, 0.6, 0.9 * kPi}},
          {3.0, {0.2, 0.7, -0.95 * kPi}}};
}

TEST(PathProgress, UnwrapsTheTaughtHeadings) {
  const PathProgress p(taught(), {});
  EXPECT_DOUBLE_EQ(p.key_heading_rad(1), 0.0);
  EXPECT_DOUBLE_EQ(p.key_heading_rad(2), 0.9 * kPi);
  EXPECT_NEAR(p.key_heading_rad(3), 1.05 * kPi, 1e-12);
}

TEST(PathProgress, CountsTheSignedDistanceAndTheTurn) {
  PathProgress p(taught(), {});
  p.start(1, {5.0, 5.0, kPi / 2.0});
  EXPECT_DOUBLE_EQ(p.distance_m(), 1.0);
  EXPECT_DOUBLE_EQ(p.heading_rad(), 0.0);   // assumed the key image's until measured
  p.advance({5.0, 5.3, kPi / 2.0 + 0.05});  // 0.3 m forward, turned 0.05 rad left
  EXPECT_NEAR(p.distance_m(), 1.3, 1e-3);
  EXPECT_NEAR(p.heading_rad(), 0.05, 1e-12);
  p.advance({5.0, 5.2, kPi / 2.0 + 0.05});  // backed up 0.1 m
  EXPECT_NEAR(p.distance_m(), 1.2, 1e-3);
  EXPECT_NEAR(p.blind_m(), 0.4, 1e-3);
}

TEST(PathProgress, BoundsSwitchingByTheDistance) {
  ProgressParameters parameters;
  parameters.switch_window_m = 0.15;
  parameters.pass_margin_m = 0.1;
  PathProgress p(taught(), parameters);
  p.start(0, {0.0, 0.0, 0.0});
  p.advance({0.8, 0.0, 0.0});
  EXPECT_FALSE(p.may_pass(1));  // 0.2 m before key image 1
  p.advance({0.9, 0.0, 0.0});
  EXPECT_TRUE(p.may_pass(1));
  EXPECT_FALSE(p.must_pass(1));
  p.advance({2.05, 0.0, 0.0});  // past key image 2 as well: key image 1 is behind
  EXPECT_TRUE(p.must_pass(1));
  // A switch to (1, 2) keeps the distance within the window of key image 2.
  p.on_switch(2);
  EXPECT_DOUBLE_EQ(p.distance_m(), 2.05);
  EXPECT_FALSE(p.must_pass(3));
  p.advance({3.2, 0.0, 0.0});
  EXPECT_TRUE(p.must_pass(3));  // the last one, passed by the margin
}

TEST(PathProgress, SwitchesBoundTheDistanceWithinTheWindow) {
  PathProgress p(taught(), {});  // switch window 0.15 m
  p.start(0, {0.0, 0.0, 0.0});
  p.advance({0.9, 0.0, 0.0});
  p.on_switch(2);  // the images say: between key images 1 and 2; the odometry says 0.9 m
  EXPECT_NEAR(p.distance_m(), 0.9, 1e-12);
  p.advance({2.1, 0.0, 0.0});
  p.on_switch(2);  // not past key image 2 by more than the window: the odometry is kept
  EXPECT_NEAR(p.distance_m(), 2.1, 1e-12);
  p.advance({2.5, 0.0, 0.0});
  p.on_switch(2);  // far past it: the distance comes back to the window's edge
  EXPECT_NEAR(p.distance_m(), 2.15, 1e-12);

  PathProgress behind(taught(), {});
  behind.start(0, {0.0, 0.0, 0.0});
  behind.advance({0.5, 0.0, 0.0});
  behind.on_switch(2);  // between key images 1 and 2 while the odometry says 0.5 m: forward
  EXPECT_NEAR(behind.distance_m(), 0.85, 1e-12);
}

TEST(PathProgress, FollowsTheTaughtHeadingAndItsRate) {
  PathProgress p(taught(), {});
  p.start(1, {0.0, 0.0, 0.0});
  p.advance({0.5, 0.0, 0.0});
  EXPECT_NEAR(p.reference_heading_rad(), 0.45 * kPi, 1e-3);
  EXPECT_NEAR(p.curvature_per_m(), 0.9 * kPi, 1e-9);
  p.start(0, {0.0, 0.0, 0.0});
  p.advance({0.5, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(p.curvature_per_m(), 0.0);
  EXPECT_DOUBLE_EQ(p.curvature_ahead_per_m(), 0.0);  // the turn starts 0.5 m ahead
  p.advance({0.8, 0.0, 0.0});
  EXPECT_NEAR(p.curvature_ahead_per_m(), 0.9 * kPi, 1e-9);
}

TEST(PathProgress, RefusesHeadingsFarFromThePredictionAndWidensTheGateWhenBlind) {
  ProgressParameters parameters;
  parameters.heading_gate_rad = 0.1;
  parameters.heading_gate_growth_rad_per_m = 0.2;
  PathProgress p(taught(), parameters);
  p.start(0, {0.0, 0.0, 0.0});
  // Settling: within the deviation from the path, whatever the filter says.
  for (int k = 0; k < PathProgress::kSettlingMeasurements; ++k) {
    EXPECT_TRUE(p.plausible(0.25));
    EXPECT_FALSE(p.plausible(0.35));
    p.correct(0.02);
  }
  EXPECT_NEAR(p.predicted_heading_rad(), 0.02, 1e-12);  // the mean of the settling ones
  EXPECT_TRUE(p.plausible(0.1));
  EXPECT_FALSE(p.plausible(0.2));
  p.advance({0.5, 0.0, 0.0});  // half a metre without a measurement: gate 0.2 rad
  EXPECT_TRUE(p.plausible(0.2));
  EXPECT_FALSE(p.plausible(-0.2));
}

TEST(PathProgress, TheGateFollowsTheOdometryNotAStuckMeasurement) {
  // A registration stuck on a false maximum says the same heading while the robot turns: the
  // filtered prediction turns with the odometry and leaves it outside the gate.
  ProgressParameters parameters;
  parameters.heading_gate_rad = 0.08;
  parameters.heading_filter_gain = 0.05;
  PathProgress p(taught(), parameters);
  p.start(0, {0.0, 0.0, 0.0});
  p.correct(0.0);
  OdometryPose odometry;
  int accepted = 0;
  for (int frame = 0; frame < 20; ++frame) {
    odometry.yaw_rad += 0.02;  // the robot turns left, 0.02 rad a frame
    odometry.x_m += 0.01;
    p.advance(odometry);
    if (!p.plausible(0.0))
      break;
    p.correct(0.0);
    ++accepted;
  }
  EXPECT_LT(accepted, 8);
  EXPECT_GE(accepted, 2);
}

TEST(PathProgress, RefusesBadParameters) {
  ProgressParameters parameters;
  parameters.blind_distance_m = -1.0;
  EXPECT_THROW(PathProgress(taught(), parameters), InputError);
  parameters = {};
  parameters.heading_gate_rad = 0.0;
  EXPECT_THROW(parameters.validate(), InputError);
}

}  // namespace
}  // namespace minav::navigation
