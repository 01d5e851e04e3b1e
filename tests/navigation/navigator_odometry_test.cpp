// The navigator with odometry (PathProgress): the fake scene of navigator_test.cpp
// (turn_path.hpp), the robot's odometry integrated from the commands it obeys.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "navigation/memory/key_image_selection.hpp"
#include "navigation/navigator.hpp"
#include "tests/navigation/fake_comparator.hpp"
#include "tests/navigation/turn_path.hpp"

namespace minav::navigation {
namespace {

using testing::FakeComparator;

using testing::kDeg;
using testing::kPathLength_m;
using testing::path_heading;
using testing::Rig;

constexpr double kDt = 0.2;  // 5 Hz

// Maps the path with its odometry (every 2 cm) and navigates it with odometry.
Rig make_navigator(const NavigatorParameters& parameters = {},
                   double (*heading)(double) = path_heading) {
  auto fake = std::make_unique<FakeComparator>();
  KeyImageSelector selector(MappingParameters{}, FakeComparator::camera(), *fake);
  OdometryPose odometry;
  for (double s = 0.0; s <= kPathLength_m + 1e-9; s += 0.02) {
    selector.add_frame(fake->image_of({s, heading(s)}), std::nullopt, odometry);
    odometry.x_m += 0.02 * std::cos(heading(s + 0.01));
    odometry.y_m += 0.02 * std::sin(heading(s + 0.01));
    odometry.yaw_rad = std::remainder(heading(s + 0.02), 2.0 * std::numbers::pi);
  }
  const KeyImageMap map = selector.finish();
  EXPECT_TRUE(map.has_odometry());
  std::vector<KeyImageOdometry> taught;
  for (const KeyImage& key : map.key_images)
    taught.push_back(*key.odometry);
  Rig rig;
  rig.fake = fake.get();
  rig.key_count = map.key_images.size();
  rig.navigator =
      std::make_unique<Navigator>(std::move(fake), FakeComparator::camera(), parameters, taught);
  return rig;
}

// The robot along the path: position, heading and its odometry (started elsewhere, turned).
struct Robot {
  double s_m = 0.0;
  double heading_rad = 0.0;
  OdometryPose odometry{3.0, -2.0, 1.0};

  void obey(const NavigationCommand& c) {
    const double yaw = odometry.yaw_rad + 0.5 * c.omega_radps * kDt;
    odometry.x_m += c.v_mps * kDt * std::cos(yaw);
    odometry.y_m += c.v_mps * kDt * std::sin(yaw);
    odometry.yaw_rad =
        std::remainder(odometry.yaw_rad + c.omega_radps * kDt, 2.0 * std::numbers::pi);
    s_m += c.v_mps * kDt;
    heading_rad += c.omega_radps * kDt;
  }
};

TEST(NavigatorWithOdometry, FollowsTheTurnAndEndsAtTheLastKeyImage) {
  Rig rig = make_navigator();
  ASSERT_TRUE(rig.navigator->uses_odometry());
  // At the first key image's place (the distance starts at the best-matching key image's),
  // yawed 3 degrees left of the path.
  Robot robot;
  robot.heading_rad = 3.0 * kDeg;
  double max_error = 0.0;
  double max_distance_error = 0.0;
  NavigationCommand c;
  for (int step = 0; step < 1000; ++step) {
    c = rig.navigator->step(rig.fake->image_of({robot.s_m, robot.heading_rad}), step * kDt,
                            robot.odometry);
    if (c.state == NavigatorState::kFinished)
      break;
    ASSERT_EQ(c.state, step == 0 ? NavigatorState::kLocalizing : NavigatorState::kNavigating)
        << "at s = " << robot.s_m;
    ASSERT_TRUE(std::isfinite(c.distance_m));
    max_distance_error = std::max(max_distance_error, std::abs(c.distance_m - robot.s_m));
    if (step > 10)
      max_error = std::max(max_error, std::abs(robot.heading_rad - path_heading(robot.s_m)));
    robot.obey(c);
  }
  ASSERT_EQ(c.state, NavigatorState::kFinished);
  EXPECT_EQ(c.next, static_cast<int>(rig.key_count) - 1);
  EXPECT_NEAR(robot.s_m, kPathLength_m, 0.12);
  EXPECT_NEAR(robot.heading_rad, 90.0 * kDeg, 2.0 * kDeg);
  // The taught turn rate leads the turn: the heading follows the path closely.
  EXPECT_LT(max_error, 4.0 * kDeg);
  EXPECT_LT(max_distance_error, 0.15);
}

// The camera says nothing between `from` and `to` metres along the path.
NavigationCommand drive_with_blank(Rig& rig, Robot& robot, double from_m, double to_m,
                                   std::vector<NavigatorState>& states) {
  NavigationCommand c;
  for (int step = 0; step < 1000; ++step) {
    const bool blank = robot.s_m >= from_m && robot.s_m < to_m;
    c = rig.navigator->step(rig.fake->image_of({robot.s_m, robot.heading_rad, blank}), step * kDt,
                            robot.odometry);
    states.push_back(c.state);
    if (c.state == NavigatorState::kFinished)
      break;
    robot.obey(c);
    if (c.state == NavigatorState::kLost && c.v_mps == 0.0 && states.size() > 20 &&
        std::count(states.end() - 20, states.end(), NavigatorState::kLost) == 20)
      break;  // stopped for good
  }
  return c;
}

TEST(NavigatorWithOdometry, DrivesThroughAShortBlackoutOnTheTaughtHeadings) {
  // Blank over 0.6 m of the turn: blind, then navigating again, and the path is finished.
  Rig rig = make_navigator();
  Robot robot;
  robot.odometry = {};
  std::vector<NavigatorState> states;
  const NavigationCommand c = drive_with_blank(rig, robot, 1.4, 2.0, states);
  ASSERT_EQ(c.state, NavigatorState::kFinished);
  EXPECT_GT(std::count(states.begin(), states.end(), NavigatorState::kBlind), 5);
  EXPECT_EQ(std::count(states.begin(), states.end(), NavigatorState::kLost), 0);
  EXPECT_NEAR(robot.s_m, kPathLength_m, 0.12);
  EXPECT_NEAR(robot.heading_rad, 90.0 * kDeg, 3.0 * kDeg);
}

TEST(NavigatorWithOdometry, StopsLostWhenTheBlackoutOutlastsTheBlindDistance) {
  NavigatorParameters parameters;
  parameters.progress.blind_distance_m = 0.5;
  Rig rig = make_navigator(parameters);
  Robot robot;
  std::vector<NavigatorState> states;
  const NavigationCommand c = drive_with_blank(rig, robot, 0.5, 10.0, states);
  ASSERT_EQ(c.state, NavigatorState::kLost);
  EXPECT_EQ(c.v_mps, 0.0);
  EXPECT_EQ(c.omega_radps, 0.0);
  // It drove the blind distance past the start of the blank part, a frame's travel at most more.
  EXPECT_GE(robot.s_m, 0.5 + 0.5 - 0.02);
  EXPECT_LE(robot.s_m, 0.5 + 0.5 + 0.08 * kDt + 0.02);
}

TEST(NavigatorWithOdometry, EndsByOdometryWhenTheLastViewsSayNothing) {
  // Without the odometry the end is never seen (the last key image's M̂I stays at its floor);
  // with it the run ends once the last key image is passed by the margin.
  NavigatorParameters parameters;
  Rig rig = make_navigator(parameters);
  Robot robot;
  std::vector<NavigatorState> states;
  const NavigationCommand c = drive_with_blank(rig, robot, 3.1, 10.0, states);
  ASSERT_EQ(c.state, NavigatorState::kFinished);
  EXPECT_GE(robot.s_m, kPathLength_m);
  EXPECT_LE(robot.s_m, kPathLength_m + parameters.progress.pass_margin_m + 0.05);
}

TEST(NavigatorWithOdometry, DoesNotSwitchAheadOfTheOdometry) {
  // A robot that stands still sees the same image; whatever the images, the target key image
  // cannot run ahead of the distance driven.
  Rig rig = make_navigator();
  Robot robot;
  robot.s_m = 1.2;
  robot.heading_rad = path_heading(1.2);
  NavigationCommand c =
      rig.navigator->step(rig.fake->image_of({robot.s_m, robot.heading_rad}), 0.0, robot.odometry);
  const int first_next = c.next;
  for (int step = 1; step < 50; ++step) {
    // The view is of 0.3 m further on (the images say "ahead"), the odometry says "still".
    c = rig.navigator->step(rig.fake->image_of({robot.s_m + 0.3, robot.heading_rad}), step * kDt,
                            robot.odometry);
  }
  // Each switch needs the distance within the window of I_N, and the distance moves forward by
  // the correction budget (one window) at most.
  const double window = NavigatorParameters{}.progress.switch_window_m;
  EXPECT_LE(rig.fake->reference_view(static_cast<std::size_t>(c.next)).s_m,
            rig.fake->reference_view(static_cast<std::size_t>(first_next)).s_m + 2.0 * window);
}

// A teach that turned 90 degrees over 0.12 m (13 rad/m), nearly on the spot.
double sharp_heading(double s_m) {
  return std::clamp((s_m - 1.5) / 0.12, 0.0, 1.0) * 90.0 * kDeg;
}

TEST(NavigatorWithOdometry, SlowsWhereTheTaughtTurnIsTighterThanTheRobotCanTurn) {
  const NavigatorParameters parameters;
  Rig rig = make_navigator(parameters, sharp_heading);
  Robot robot;
  double slowest = 1.0;
  NavigationCommand c;
  for (int step = 0; step < 1000; ++step) {
    c = rig.navigator->step(rig.fake->image_of({robot.s_m, robot.heading_rad}), step * kDt,
                            robot.odometry);
    if (c.state == NavigatorState::kFinished)
      break;
    if (step > 0)
      slowest = std::min(slowest, c.v_mps);
    robot.obey(c);
  }
  ASSERT_EQ(c.state, NavigatorState::kFinished);
  // 0.8 of the 0.5 rad/s limit at 13 rad/m: 0.03 m/s at most through the turn.
  EXPECT_LE(slowest, 0.8 * parameters.control.max_omega_radps / (90.0 * kDeg / 0.12) + 1e-9);
  EXPECT_GT(slowest, 0.0);
  EXPECT_NEAR(robot.heading_rad, 90.0 * kDeg, 3.0 * kDeg);
}

// The robot is carried `by_m` along the path (the odometry does not see it) once it has driven
// to `at_m`; returns the last command, with the frames that relocalized.
NavigationCommand drive_carried(Rig& rig, Robot& robot, double at_m, double by_m,
                                std::vector<int>& relocalized, double& distance_error_after) {
  NavigationCommand c;
  bool carried = false;
  distance_error_after = 0.0;
  for (int step = 0; step < 2000; ++step) {
    if (!carried && robot.s_m >= at_m) {
      robot.s_m += by_m;
      robot.heading_rad = path_heading(robot.s_m);
      carried = true;
    }
    c = rig.navigator->step(rig.fake->image_of({robot.s_m, robot.heading_rad}), step * kDt,
                            robot.odometry);
    if (c.relocalized)
      relocalized.push_back(step);
    if (c.state == NavigatorState::kFinished)
      break;
    if (!relocalized.empty() && c.relocalized == false)
      distance_error_after = std::max(distance_error_after, std::abs(c.distance_m - robot.s_m));
    robot.obey(c);
  }
  return c;
}

TEST(NavigatorWithOdometry, RelocalizesWhenCarriedForward) {
  Rig rig = make_navigator();
  Robot robot;
  std::vector<int> relocalized;
  double error_after = 0.0;
  const NavigationCommand c = drive_carried(rig, robot, 0.4, 1.2, relocalized, error_after);
  ASSERT_EQ(c.state, NavigatorState::kFinished);
  ASSERT_EQ(relocalized.size(), 1u);
  EXPECT_LT(error_after, 0.15);
  // It ends at the end of the path, not 1.2 m past it where the odometry alone would.
  EXPECT_NEAR(robot.s_m, kPathLength_m, 0.12);
  EXPECT_NEAR(robot.heading_rad, 90.0 * kDeg, 3.0 * kDeg);
}

TEST(NavigatorWithOdometry, RelocalizesWhenCarriedBack) {
  Rig rig = make_navigator();
  Robot robot;
  std::vector<int> relocalized;
  double error_after = 0.0;
  const NavigationCommand c = drive_carried(rig, robot, 2.6, -1.5, relocalized, error_after);
  ASSERT_EQ(c.state, NavigatorState::kFinished);
  ASSERT_EQ(relocalized.size(), 1u);
  EXPECT_LT(error_after, 0.15);
  EXPECT_NEAR(robot.s_m, kPathLength_m, 0.12);
}

TEST(NavigatorWithOdometry, DoesNotRelocalizeOnAPlainRun) {
  Rig rig = make_navigator();
  Robot robot;
  std::vector<int> relocalized;
  double error_after = 0.0;
  const NavigationCommand c = drive_carried(rig, robot, 100.0, 0.0, relocalized, error_after);
  ASSERT_EQ(c.state, NavigatorState::kFinished);
  EXPECT_TRUE(relocalized.empty());
}

TEST(NavigatorWithOdometry, IsOffWhenDisabledOrWithoutTheTeachOdometry) {
  NavigatorParameters parameters;
  parameters.progress.enabled = false;
  Rig rig = make_navigator(parameters);
  EXPECT_FALSE(rig.navigator->uses_odometry());
  Robot robot;
  const NavigationCommand c =
      rig.navigator->step(rig.fake->image_of({robot.s_m, robot.heading_rad}), 0.0, robot.odometry);
  EXPECT_TRUE(std::isnan(c.distance_m));
}

}  // namespace
}  // namespace minav::navigation
