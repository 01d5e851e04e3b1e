// Acceptance of the simulated Pioneer 3-DX (issue 2): straight and backward drives, arcs,
// turning in place, limits, odometry, tipping. Figures are printed for the closing report.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "tests/engine/physics/drive_helpers.hpp"

namespace {

using minav::engine::PioneerParams;
using minav::engine::RobotState;
using namespace minav::engine::testing;

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

struct StraightFigures {
  double max_lateral_m = 0.0;
  double max_heading_change_rad = 0.0;
  double mean_speed_mps = 0.0;
  double worst_speed_mps = 0.0;  // the steady-window sample farthest from the command
  double max_tilt_rad = 0.0;
};

// Straight drive at v for 10 s; the steady window is the last 5 s (the ramp at 0.3 m/s^2 and the
// 0.2 s motor lag are over by 2 s).
StraightFigures straight(double v_mps) {
  const auto states = drive({{v_mps, 0.0, 10.0}});
  StraightFigures f;
  for (const RobotState& s : states) {
    f.max_lateral_m = std::max(f.max_lateral_m, std::abs(s.ground_truth_2d.y_m));
    f.max_heading_change_rad =
        std::max(f.max_heading_change_rad, std::abs(s.ground_truth_2d.yaw_rad));
  }
  const std::size_t a = index_at(states, 5.0);
  const RobotState& first = states[a];
  const RobotState& last = states.back();
  f.mean_speed_mps =
      (last.ground_truth_2d.x_m - first.ground_truth_2d.x_m) / (last.t_s - first.t_s);
  f.worst_speed_mps = v_mps;
  for (std::size_t i = a; i < states.size(); ++i) {
    if (std::abs(states[i].velocity.v_mps - v_mps) > std::abs(f.worst_speed_mps - v_mps)) {
      f.worst_speed_mps = states[i].velocity.v_mps;
    }
  }
  f.max_tilt_rad = max_tilt_rad(states);
  return f;
}

void check_straight(double v_mps) {
  const StraightFigures f = straight(v_mps);
  std::printf(
      "straight v=%+.2f: lateral %.3g m, heading %.3g deg, mean speed %.6f m/s (%.3f %%), "
      "worst sample %.6f m/s, tilt %.3g deg\n",
      v_mps, f.max_lateral_m, f.max_heading_change_rad * kDegPerRad, f.mean_speed_mps,
      100.0 * (f.mean_speed_mps - v_mps) / v_mps, f.worst_speed_mps, f.max_tilt_rad * kDegPerRad);
  EXPECT_LT(f.max_lateral_m, 0.01);
  EXPECT_LT(f.max_heading_change_rad * kDegPerRad, 0.5);
  EXPECT_NEAR(f.mean_speed_mps, v_mps, 0.02 * std::abs(v_mps));
  EXPECT_NEAR(f.worst_speed_mps, v_mps, 0.02 * std::abs(v_mps));
  EXPECT_LT(f.max_tilt_rad * kDegPerRad, 1.0);
}

TEST(RobotMotion, StraightForwardKeepsLineHeadingAndSpeed) {
  check_straight(0.3);
}

TEST(RobotMotion, StraightBackwardKeepsLineHeadingAndSpeed) {
  check_straight(-0.3);
}

// Kasa's algebraic circle fit: minimizes sum (x^2 + y^2 + D x + E y + F)^2.
double fitted_radius(const std::vector<RobotState>& states, std::size_t from) {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (std::size_t i = from; i < states.size(); ++i) {
    const double x = states[i].ground_truth_2d.x_m;
    const double y = states[i].ground_truth_2d.y_m;
    const Eigen::Vector3d row(x, y, 1.0);
    A += row * row.transpose();
    b += row * -(x * x + y * y);
  }
  const Eigen::Vector3d s = A.ldlt().solve(b);
  return std::sqrt(0.25 * (s[0] * s[0] + s[1] * s[1]) - s[2]);
}

TEST(RobotMotion, ArcHasTheCommandedRadius) {
  const double v = 0.2;
  const double w = 0.4;
  const auto states = drive({{v, w, 20.0}});
  const double radius = fitted_radius(states, index_at(states, 5.0));
  const double expected = v / w;
  std::printf("arc v=%.2f w=%.2f: fitted radius %.6f m, v/w %.6f m, error %.3f %%, tilt %.3g deg\n",
              v, w, radius, expected, 100.0 * (radius - expected) / expected,
              max_tilt_rad(states) * kDegPerRad);
  EXPECT_NEAR(radius, expected, 0.03 * expected);
  EXPECT_LT(max_tilt_rad(states) * kDegPerRad, 1.0);
  // The caster trails its own motion: its wheel at x = -0.211 m moves at (v, omega * x) in the
  // robot frame, 22.9 deg to the right of straight ahead, and the swivel turns to follow.
  const double caster_deg = states.back().caster_swivel_rad * kDegPerRad;
  const double expected_deg = std::atan2(w * (-0.185 - 0.026), v) * kDegPerRad;
  std::printf("arc: caster swivel %.2f deg (its wheel's path direction %.2f deg)\n", caster_deg,
              expected_deg);
  EXPECT_NEAR(caster_deg, expected_deg, 3.0);
}

TEST(RobotMotion, InPlaceTurnSettlesAtTheCommandedRate) {
  const double w = 1.0;
  const auto states = drive({{0.0, w, 8.0}});
  const auto yaw = unwrapped_yaw(states);
  const std::size_t a = index_at(states, 3.0);
  const double mean_rate = (yaw.back() - yaw[a]) / (states.back().t_s - states[a].t_s);
  double worst = w;
  double max_drift_m = 0.0;
  for (std::size_t i = a; i < states.size(); ++i) {
    if (std::abs(states[i].velocity.omega_radps - w) > std::abs(worst - w)) {
      worst = states[i].velocity.omega_radps;
    }
  }
  for (const RobotState& s : states) {
    max_drift_m = std::max(max_drift_m, std::hypot(s.ground_truth_2d.x_m, s.ground_truth_2d.y_m));
  }
  std::printf(
      "in-place turn w=%.2f: mean rate %.6f rad/s (%.3f %%), worst sample %.6f, axle "
      "midpoint drift %.3g m\n",
      w, mean_rate, 100.0 * (mean_rate - w) / w, worst, max_drift_m);
  EXPECT_NEAR(mean_rate, w, 0.05 * w);
  EXPECT_NEAR(worst, w, 0.05 * w);
  EXPECT_LT(max_drift_m, 0.02);
}

// The solver's 50 sweeps per step leave the path close to the converged one (1000 sweeps): on a
// fast tight arc, where the wheel motors and the contacts pull hardest on each other.
TEST(RobotMotion, PathStaysNearTheConvergedSolution) {
  const std::vector<Segment> segments{{1.0, 1.5, 20.0}, {0.3, -0.4, 10.0}};
  PioneerParams converged;
  converged.solver_iterations = 1000;
  const RobotState a = drive(segments).back();
  const RobotState b = drive(segments, converged).back();
  const double apart_m = std::hypot(a.ground_truth_2d.x_m - b.ground_truth_2d.x_m,
                                    a.ground_truth_2d.y_m - b.ground_truth_2d.y_m);
  const double heading_deg = std::remainder(a.ground_truth_2d.yaw_rad - b.ground_truth_2d.yaw_rad,
                                            2.0 * std::numbers::pi) *
                             kDegPerRad;
  std::printf("converged: after 30 s, %.3g m and %.3g deg from the path of 1000 sweeps\n", apart_m,
              heading_deg);
  // 0.9 mm and 0.02 deg here; Bullet's sequential-impulse solver, 50 sweeps too: 16 mm, 0.44 deg.
  EXPECT_LT(apart_m, 3e-3);
  EXPECT_LT(std::abs(heading_deg), 0.1);
}

TEST(RobotMotion, SpeedsSaturateAtTheLimits) {
  const PioneerParams p;
  const auto fast = drive({{3.0, 0.0, 8.0}});
  EXPECT_NEAR(fast.back().velocity.v_mps, p.max_speed_mps, 0.01 * p.max_speed_mps);
  const auto back = drive({{-3.0, 0.0, 8.0}});
  EXPECT_NEAR(back.back().velocity.v_mps, -p.max_speed_mps, 0.01 * p.max_speed_mps);
  const auto spin = drive({{0.0, 10.0, 5.0}});
  EXPECT_NEAR(spin.back().velocity.omega_radps, p.max_yaw_rate_radps, 0.01 * p.max_yaw_rate_radps);
  std::printf("saturation: v %.5f m/s (limit %.2f), w %.5f rad/s (limit %.5f)\n",
              fast.back().velocity.v_mps, p.max_speed_mps, spin.back().velocity.omega_radps,
              p.max_yaw_rate_radps);
  // Never above the limit, at any step.
  for (const RobotState& s : fast)
    EXPECT_LE(s.velocity.v_mps, p.max_speed_mps * 1.001);
  for (const RobotState& s : spin) {
    EXPECT_LE(s.velocity.omega_radps, p.max_yaw_rate_radps * 1.001);
  }
}

struct AccelFigures {
  double up = 0.0;      // largest acceleration while |speed| grows
  double down = 0.0;    // largest deceleration while |speed| shrinks
  double across = 0.0;  // largest rate over a window that passes through zero speed
};

// Accelerations of the true velocity, differenced over `lag` steps (1/24 s) to look past the
// contact noise of single steps. A window whose ends have opposite signs both decelerates and
// accelerates; it is reported apart and bounded by the larger limit.
AccelFigures extreme_accel(const std::vector<RobotState>& states, bool yaw, double dt_s) {
  constexpr std::size_t lag = 10;
  AccelFigures f;
  for (std::size_t i = lag; i < states.size(); ++i) {
    const double a0 = yaw ? states[i - lag].velocity.omega_radps : states[i - lag].velocity.v_mps;
    const double a1 = yaw ? states[i].velocity.omega_radps : states[i].velocity.v_mps;
    const double accel = std::abs(a1 - a0) / (lag * dt_s);
    if (a0 * a1 < 0.0) {
      f.across = std::max(f.across, accel);
    } else if (std::abs(a1) > std::abs(a0)) {
      f.up = std::max(f.up, accel);
    } else {
      f.down = std::max(f.down, accel);
    }
  }
  return f;
}

TEST(RobotMotion, AccelerationStaysWithinTheConfiguredLimits) {
  const PioneerParams p;
  // Full speed ahead, a hard stop, full speed backwards, a stop.
  const auto states =
      drive({{1.2, 0.0, 6.0}, {0.0, 0.0, 4.0}, {-1.2, 0.0, 6.0}, {1.2, 0.0, 8.0}, {0.0, 0.0, 4.0}});
  const AccelFigures a = extreme_accel(states, false, p.time_step_s);
  std::printf(
      "accel: largest %.4f m/s^2 (limit %.2f), largest decel %.4f m/s^2 (limit %.2f), "
      "through zero %.4f, tilt %.3g deg\n",
      a.up, p.max_accel_mps2, a.down, p.max_decel_mps2, a.across,
      max_tilt_rad(states) * kDegPerRad);
  EXPECT_LE(a.up, p.max_accel_mps2 * 1.02);
  EXPECT_LE(a.down, p.max_decel_mps2 * 1.02);
  EXPECT_LE(a.across, p.max_decel_mps2 * 1.02);
  // The limits are reached, not just respected: large changes follow the ramp.
  EXPECT_GT(a.up, p.max_accel_mps2 * 0.9);
  EXPECT_GT(a.down, p.max_decel_mps2 * 0.9);
  EXPECT_LT(max_tilt_rad(states) * kDegPerRad, 2.0);

  const auto turns = drive({{0.0, 5.0, 5.0}, {0.0, -5.0, 8.0}, {0.0, 0.0, 5.0}});
  const AccelFigures w = extreme_accel(turns, true, p.time_step_s);
  std::printf(
      "yaw accel: largest %.4f rad/s^2, decel %.4f, through zero %.4f (limits %.4f, "
      "%.4f)\n",
      w.up, w.down, w.across, p.max_yaw_accel_radps2, p.max_yaw_decel_radps2);
  EXPECT_LE(w.up, p.max_yaw_accel_radps2 * 1.02);
  EXPECT_LE(w.down, p.max_yaw_decel_radps2 * 1.02);
  EXPECT_LE(w.across, std::max(p.max_yaw_accel_radps2, p.max_yaw_decel_radps2) * 1.02);
  EXPECT_GT(w.up, p.max_yaw_accel_radps2 * 0.9);
}

TEST(RobotMotion, TorqueLimitBoundsTheAcceleration) {
  PioneerParams weak;
  weak.wheel_max_torque_nm = 0.05;
  const auto states = drive({{0.3, 0.0, 8.0}}, weak);
  const AccelFigures a = extreme_accel(states, false, weak.time_step_s);
  // Two wheels pushing the whole robot: a <= 2 tau / (r m) (the wheels' own inertia takes more).
  const double mass_kg = weak.chassis_mass_kg + 2 * weak.wheel_mass_kg +
                         weak.caster_swivel_mass_kg + weak.caster_wheel_mass_kg;
  const double bound = 2.0 * weak.wheel_max_torque_nm / (weak.wheel_radius_m * mass_kg);
  std::printf("torque limit %.2f N m: largest accel %.4f m/s^2 (bound %.4f), final speed %.4f\n",
              weak.wheel_max_torque_nm, a.up, bound, states.back().velocity.v_mps);
  EXPECT_LE(a.up, bound * 1.02);
  EXPECT_GT(a.up, bound * 0.5);
  EXPECT_NEAR(states.back().velocity.v_mps, 0.3, 0.003);  // cruising needs little torque
}

// A loop of about 10 m with four left turns, starting and ending at rest.
std::vector<Segment> ten_metre_loop() {
  std::vector<Segment> segments;
  for (int i = 0; i < 4; ++i) {
    segments.push_back({0.4, 0.0, 5.5});
    segments.push_back({0.25, 0.5, std::numbers::pi});
  }
  segments.push_back({0.0, 0.0, 3.0});
  return segments;
}

double path_length_m(const std::vector<RobotState>& states) {
  double length = 0.0;
  for (std::size_t i = 1; i < states.size(); ++i) {
    length += std::hypot(states[i].ground_truth_2d.x_m - states[i - 1].ground_truth_2d.x_m,
                         states[i].ground_truth_2d.y_m - states[i - 1].ground_truth_2d.y_m);
  }
  return length;
}

TEST(RobotMotion, OdometryFollowsGroundTruthOverTenMetresWithTurns) {
  const auto states = drive(ten_metre_loop());
  const RobotState& end = states.back();
  const double length = path_length_m(states);
  const double position_error = std::hypot(end.odometry.x_m - end.ground_truth_2d.x_m,
                                           end.odometry.y_m - end.ground_truth_2d.y_m);
  const double heading_error = std::abs(
      std::remainder(end.odometry.yaw_rad - end.ground_truth_2d.yaw_rad, 2 * std::numbers::pi));
  double worst_position_error = 0.0;
  for (const RobotState& s : states) {
    worst_position_error = std::max(
        worst_position_error,
        std::hypot(s.odometry.x_m - s.ground_truth_2d.x_m, s.odometry.y_m - s.ground_truth_2d.y_m));
  }
  std::printf(
      "odometry over %.3f m: final error %.4f m (%.3f %% of path), heading %.4f deg, worst "
      "along the way %.4f m\n",
      length, position_error, 100.0 * position_error / length, heading_error * kDegPerRad,
      worst_position_error);
  EXPECT_GT(length, 10.0);
  EXPECT_LT(position_error, 0.02);
  EXPECT_LT(heading_error * kDegPerRad, 0.5);
  EXPECT_LT(worst_position_error, 0.02);
}

TEST(RobotMotion, OdometryNoiseIsSeededAndLeavesGroundTruthAlone) {
  PioneerParams noisy;
  noisy.encoder_noise_fraction = 0.02;
  const std::vector<Segment> arc{{0.4, 0.3, 8.0}};
  const auto a = drive(arc, noisy, 7);
  const auto b = drive(arc, noisy, 7);
  const auto c = drive(arc, noisy, 8);
  const auto clean = drive(arc);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.back().odometry.x_m, b.back().odometry.x_m);
  EXPECT_EQ(a.back().odometry.yaw_rad, b.back().odometry.yaw_rad);
  EXPECT_NE(a.back().odometry.x_m, c.back().odometry.x_m);
  // Noise touches the encoders only, never the ground truth.
  EXPECT_EQ(a.back().ground_truth_2d.x_m, clean.back().ground_truth_2d.x_m);
  const auto error = [](const RobotState& s) {
    return std::hypot(s.odometry.x_m - s.ground_truth_2d.x_m,
                      s.odometry.y_m - s.ground_truth_2d.y_m);
  };
  std::printf("odometry with 2 %% noise: error %.4f m (seed 7), %.4f m (seed 8), %.4f m clean\n",
              error(a.back()), error(c.back()), error(clean.back()));
  EXPECT_NE(error(a.back()), error(clean.back()));
}

}  // namespace
