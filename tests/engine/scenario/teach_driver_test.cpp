#include "engine/scenario/teach_driver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numbers>
#include <vector>

#include "engine/scenario/scenario_io.hpp"

namespace {

using minav::engine::DriveCommand;
using minav::engine::Point2;
using minav::engine::Polyline;
using minav::engine::Pose2D;
using minav::engine::PurePursuitParams;
using minav::engine::PurePursuitState;

struct Drive {
  std::vector<Pose2D> poses;
  std::vector<DriveCommand> commands;
  bool finished = false;
  double time_s = 0.0;
};

/// Drives a kinematic unicycle (exact arc integration) with the teach driver at a fixed step.
Drive drive(const PurePursuitParams& params, const std::vector<Point2>& waypoints, Pose2D pose,
            double dt_s = 1.0 / 240.0, double max_time_s = 300.0) {
  const Polyline path(waypoints);
  PurePursuitState state;
  Drive d;
  for (; d.time_s < max_time_s; d.time_s += dt_s) {
    const DriveCommand c = pure_pursuit_step(params, path, state, pose, dt_s);
    if (state.finished) {
      d.finished = true;
      EXPECT_EQ(c.v_mps, 0.0);
      EXPECT_EQ(c.omega_radps, 0.0);
      break;
    }
    d.commands.push_back(c);
    const double yaw1 = pose.yaw_rad + c.omega_radps * dt_s;
    if (std::abs(c.omega_radps) > 1e-12) {
      const double r = c.v_mps / c.omega_radps;
      pose.x_m += r * (std::sin(yaw1) - std::sin(pose.yaw_rad));
      pose.y_m -= r * (std::cos(yaw1) - std::cos(pose.yaw_rad));
    } else {
      pose.x_m += c.v_mps * dt_s * std::cos(pose.yaw_rad);
      pose.y_m += c.v_mps * dt_s * std::sin(pose.yaw_rad);
    }
    pose.yaw_rad = yaw1;
    d.poses.push_back(pose);
  }
  return d;
}

// The largest distance of a pose to the polyline itself (its segments, not their extensions
// past the ends: a closed path's first segment, extended backwards, runs past its last).
double max_deviation(const Drive& d, const std::vector<Point2>& waypoints) {
  double worst = 0.0;
  for (const Pose2D& p : d.poses) {
    double dist = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < waypoints.size(); ++i) {
      const Point2& a = waypoints[i];
      const Point2& b = waypoints[i + 1];
      const double lx = b.x - a.x;
      const double ly = b.y - a.y;
      const double u =
          std::clamp(((p.x_m - a.x) * lx + (p.y_m - a.y) * ly) / (lx * lx + ly * ly), 0.0, 1.0);
      dist = std::min(dist, std::hypot(p.x_m - (a.x + u * lx), p.y_m - (a.y + u * ly)));
    }
    worst = std::max(worst, dist);
  }
  return worst;
}

Pose2D start_of(const std::vector<Point2>& w) {
  return {w[0].x, w[0].y, std::atan2(w[1].y - w[0].y, w[1].x - w[0].x)};
}

TEST(TeachDriver, FollowsRightAngleCornersWithinAFewCentimetresAndStopsAtTheEnd) {
  const PurePursuitParams params;  // the scenario defaults
  // Left, right and left 90 degree turns.
  const std::vector<Point2> path{{0, 0}, {3, 0}, {3, 3}, {5, 3}, {5, 5}};
  const Drive d = drive(params, path, start_of(path));
  ASSERT_TRUE(d.finished) << "did not finish in " << d.time_s << " s";
  const double deviation = max_deviation(d, path);
  // Pure pursuit rounds a 90 degree corner by about 0.37 lookahead (4.4 cm with the defaults).
  EXPECT_LT(deviation, 0.05) << "max distance to the taught polyline";
  EXPECT_GT(deviation, 0.01) << "a rounded corner, not a corner cut to the exact vertex";
  const Pose2D& last = d.poses.back();
  EXPECT_LT(std::hypot(last.x_m - 5.0, last.y_m - 5.0), params.goal_tolerance_m + 0.002);
  double v_max = 0.0;
  for (const DriveCommand& c : d.commands) {
    v_max = std::max(v_max, c.v_mps);
    EXPECT_LE(std::abs(c.omega_radps), params.max_angular_speed_radps + 1e-12);
    EXPECT_GE(c.v_mps, 0.0);
  }
  EXPECT_NEAR(v_max, params.speed_mps, 1e-12) << "reaches cruise speed on the 3 m stretches";
  // 10 m at up to 0.3 m/s with four slow corners: well under a minute, more than 10 / 0.3 s.
  EXPECT_GT(d.time_s, 10.0 / 0.3);
  EXPECT_LT(d.time_s, 60.0);
}

TEST(TeachDriver, SlowsDownIntoCorners) {
  const PurePursuitParams params;
  const std::vector<Point2> path{{0, 0}, {4, 0}, {4, 4}};
  const Drive d = drive(params, path, start_of(path));
  ASSERT_TRUE(d.finished);
  // The speed where the robot is closest to the corner, and far before it.
  double v_at_corner = 1.0;
  double best = 1e9;
  for (std::size_t i = 0; i < d.poses.size(); ++i) {
    const double dist = std::hypot(d.poses[i].x_m - 4.0, d.poses[i].y_m);
    if (dist < best) {
      best = dist;
      v_at_corner = d.commands[i].v_mps;
    }
  }
  EXPECT_LE(v_at_corner, params.corner_speed_mps + 1e-9);
  // Accelerations stay within the limit (speed rises at most max_accel * dt per step).
  for (std::size_t i = 1; i < d.commands.size(); ++i) {
    EXPECT_LE(d.commands[i].v_mps - d.commands[i - 1].v_mps, params.max_accel_mps2 / 240.0 + 1e-12);
  }
}

TEST(TeachDriver, ConvergesFromAnOffsetStart) {
  const PurePursuitParams params;
  const std::vector<Point2> path{{0, 0}, {6, 0}};
  const Drive d = drive(params, path, {0.0, 0.15, 10.0 * std::numbers::pi / 180.0});
  ASSERT_TRUE(d.finished);
  for (const Pose2D& p : d.poses) {
    if (p.x_m > 2.0) {
      EXPECT_LT(std::abs(p.y_m), 0.01) << "at x = " << p.x_m;
    }
  }
}

// A path that ends where it starts (a round trip, a closed circuit) is driven to its end: the
// robot starts within the goal tolerance of the end point, which must not end the drive.
TEST(TeachDriver, DrivesAPathThatEndsWhereItStarts) {
  const PurePursuitParams params;
  for (const std::vector<Point2>& path :
       {std::vector<Point2>{{0, 0}, {3, 0}, {3, 2}, {0, 2}, {0, 0}},
        std::vector<Point2>{{0, 0}, {2, 0}, {2, 0.5}, {0, 0.5}, {0, 0.01}}}) {
    const Drive d = drive(params, path, start_of(path));
    ASSERT_TRUE(d.finished);
    const double length = Polyline(path).length_m();
    double travelled = 0.0;
    for (std::size_t i = 1; i < d.poses.size(); ++i) {
      travelled +=
          std::hypot(d.poses[i].x_m - d.poses[i - 1].x_m, d.poses[i].y_m - d.poses[i - 1].y_m);
    }
    EXPECT_GT(travelled, length - 0.2) << "path of " << length << " m";
    EXPECT_LT(max_deviation(d, path), 0.06);
    const Pose2D& last = d.poses.back();
    EXPECT_LT(std::hypot(last.x_m - path.back().x, last.y_m - path.back().y),
              params.goal_tolerance_m + 0.002);
  }
}

// A turn of more than 90 degrees puts the pursued point behind the robot: it turns on the spot
// and comes back along the path instead of driving on (pure pursuit of a point right behind
// goes straight ahead).
TEST(TeachDriver, TurnsOnTheSpotWhenThePathTurnsBack) {
  const PurePursuitParams params;
  // A hairpin of two 90 degree corners 0.3 m apart is driven through; a turn of 180 or 153
  // degrees needs the turn on the spot.
  struct Case {
    std::vector<Point2> path;
    bool on_the_spot;
  };
  for (const Case& c :
       {Case{{{0, 0}, {3, 0}, {0, 0}}, true}, Case{{{0, 0}, {3, 0}, {3, 0.3}, {0.5, 0.3}}, false},
        Case{{{0, 0}, {3, 0}, {1, 1}}, true}}) {
    const std::vector<Point2>& path = c.path;
    const Drive d = drive(params, path, start_of(path));
    ASSERT_TRUE(d.finished) << "path ending at (" << path.back().x << ", " << path.back().y << ")";
    EXPECT_LT(max_deviation(d, path), 0.2);
    bool turned_on_the_spot = false;
    for (const DriveCommand& command : d.commands) {
      EXPECT_LE(std::abs(command.omega_radps), params.max_angular_speed_radps + 1e-12);
      if (command.v_mps == 0.0 && std::abs(command.omega_radps) == params.max_angular_speed_radps) {
        turned_on_the_spot = true;
      }
    }
    EXPECT_EQ(turned_on_the_spot, c.on_the_spot)
        << "path ending at (" << path.back().x << ", " << path.back().y << ")";
    for (const Pose2D& p : d.poses)
      EXPECT_LT(p.x_m, 3.0 + 0.05) << "ran past the turnaround";
  }
}

TEST(TeachDriver, IsDeterministicAndStateIsCopyable) {
  const PurePursuitParams params;
  const std::vector<Point2> path{{0, 0}, {2, 0}, {2, 1}};
  const Drive a = drive(params, path, start_of(path));
  const Drive b = drive(params, path, start_of(path));
  ASSERT_EQ(a.poses.size(), b.poses.size());
  for (std::size_t i = 0; i < a.poses.size(); ++i) {
    ASSERT_EQ(a.poses[i].x_m, b.poses[i].x_m);
    ASSERT_EQ(a.poses[i].y_m, b.poses[i].y_m);
  }
  // Copying the state and stepping both copies gives the same command.
  const Polyline line(path);
  PurePursuitState s1;
  (void)pure_pursuit_step(params, line, s1, {0.5, 0.01, 0.0}, 0.01);
  PurePursuitState s2 = s1;
  const DriveCommand c1 = pure_pursuit_step(params, line, s1, {0.6, 0.01, 0.0}, 0.01);
  const DriveCommand c2 = pure_pursuit_step(params, line, s2, {0.6, 0.01, 0.0}, 0.01);
  EXPECT_EQ(c1.v_mps, c2.v_mps);
  EXPECT_EQ(c1.omega_radps, c2.omega_radps);
  EXPECT_EQ(s1, s2);
}

TEST(TeachDriver, ParamsComeFromTheTeachConfig) {
  minav::engine::TeachConfig teach;
  teach.speed_mps = 0.25;
  teach.lookahead_m = 0.5;
  teach.goal_tolerance_m = 0.04;
  const PurePursuitParams p = PurePursuitParams::from(teach);
  EXPECT_EQ(p.speed_mps, 0.25);
  EXPECT_EQ(p.lookahead_m, 0.5);
  EXPECT_EQ(p.goal_tolerance_m, 0.04);
  EXPECT_EQ(p.corner_speed_mps, teach.corner_speed_mps);
}

}  // namespace

namespace {

TEST(TeachDriver, DrivesEveryShippedScenarioPath) {
  const auto dir = std::filesystem::path(MINAV_SOURCE_DIR) / "scenarios";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml")
      continue;
    SCOPED_TRACE(entry.path().filename().string());
    const minav::engine::Scenario s = minav::engine::load_scenario(entry.path());
    const auto params = PurePursuitParams::from(s.teach);
    const auto start = minav::engine::teach_start_pose(s.teach);
    const Drive d = drive(params, s.teach.waypoints,
                          {start.x, start.y, start.yaw_deg * std::numbers::pi / 180.0},
                          s.physics.dt_s, s.teach.timeout_s);
    EXPECT_TRUE(d.finished);
    const double deviation = max_deviation(d, s.teach.waypoints);
    EXPECT_LT(deviation, 0.05);
    std::printf("  %-18s path %5.2f m, teach %5.1f s simulated, max deviation %.3f m\n",
                s.name.c_str(), Polyline(s.teach.waypoints).length_m(), d.time_s, deviation);
    ++count;
  }
  EXPECT_GE(count, 5);
}

}  // namespace
