// Command shaping, wheel mapping, motor lag, encoders and dead reckoning, without Bullet.
#include "engine/physics/drive_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/physics/odometry.hpp"

namespace {

using minav::engine::BodyVelocity;
using minav::engine::CommandShaper;
using minav::engine::DeadReckoning;
using minav::engine::PioneerParams;
using minav::engine::WheelEncoder;
using minav::engine::WheelPair;

// Runs the shaper for `seconds` toward `command`, checking every step against the rate limits.
BodyVelocity run(CommandShaper& shaper, BodyVelocity command, double seconds) {
  const PioneerParams p;
  const double dt = p.time_step_s;
  BodyVelocity out = shaper.current();
  for (long i = 0; i < std::lround(seconds / dt); ++i) {
    const BodyVelocity previous = out;
    out = shaper.step(p, command, dt);
    const double change = std::abs(out.v_mps - previous.v_mps);
    const bool growing =
        std::abs(out.v_mps) > std::abs(previous.v_mps) && out.v_mps * previous.v_mps >= 0.0;
    EXPECT_LE(change, (growing ? p.max_accel_mps2 : p.max_decel_mps2) * dt * (1 + 1e-12));
    EXPECT_GE(out.v_mps * previous.v_mps, 0.0 - 1e-300) << "sign change without passing zero";
  }
  return out;
}

TEST(CommandShaper, LargeStepsFollowTheAccelerationRamp) {
  const PioneerParams p;
  CommandShaper shaper;
  // The lag (tau 0.2 s) runs ahead of a 0.3 m/s^2 ramp: one second gives exactly 0.3 m/s.
  EXPECT_NEAR(run(shaper, {1.0, 0.0}, 1.0).v_mps, p.max_accel_mps2 * 1.0, 1e-9);
  // Stopping: 0.6 m/s^2 down, then the lag's tail.
  EXPECT_NEAR(run(shaper, {0.0, 0.0}, 0.25).v_mps, 0.3 - 0.25 * p.max_decel_mps2, 1e-9);
  EXPECT_NEAR(run(shaper, {0.0, 0.0}, 4.0).v_mps, 0.0, 1e-6);
}

TEST(CommandShaper, SmallStepsFollowTheMotorLag) {
  const PioneerParams p;
  CommandShaper shaper;
  // 0.01 m/s: the lag's initial slope 0.05 m/s^2 is under the ramp, so the lag shows.
  const double after_tau = run(shaper, {0.01, 0.0}, p.motor_time_constant_s).v_mps;
  EXPECT_NEAR(after_tau, 0.01 * (1.0 - std::exp(-1.0)), 1e-12);
}

TEST(CommandShaper, ReversalDeceleratesThroughZeroFirst) {
  CommandShaper shaper;
  ASSERT_NEAR(run(shaper, {0.3, 0.0}, 4.0).v_mps, 0.3, 1e-6);
  EXPECT_NEAR(run(shaper, {-0.3, 0.0}, 6.0).v_mps, -0.3, 1e-6);
}

TEST(CommandShaper, ClampsSpeedAndYawRate) {
  const PioneerParams p;
  CommandShaper shaper;
  BodyVelocity out;
  for (int i = 0; i < 240 * 20; ++i) {
    out = shaper.step(p, {5.0, -20.0}, p.time_step_s);
    ASSERT_LE(out.v_mps, p.max_speed_mps);
    ASSERT_GE(out.omega_radps, -p.max_yaw_rate_radps);
  }
  EXPECT_NEAR(out.v_mps, p.max_speed_mps, 1e-9);
  EXPECT_NEAR(out.omega_radps, -p.max_yaw_rate_radps, 1e-9);
}

TEST(WheelMapping, DifferentialDriveRoundTripsAndSaturatesRims) {
  const PioneerParams p;
  const WheelPair w = minav::engine::wheel_speed_targets_radps(p, {0.2, 0.4});
  EXPECT_NEAR(w.right, (0.2 + 0.4 * 0.165) / 0.0975, 1e-12);
  EXPECT_NEAR(w.left, (0.2 - 0.4 * 0.165) / 0.0975, 1e-12);
  const BodyVelocity back = minav::engine::body_velocity_of_wheels(p, w);
  EXPECT_NEAR(back.v_mps, 0.2, 1e-12);
  EXPECT_NEAR(back.omega_radps, 0.4, 1e-12);
  // 1.2 m/s with 2 rad/s would need 1.53 m/s on the right rim: both scale by 1.2 / 1.53.
  const WheelPair s = minav::engine::wheel_speed_targets_radps(p, {1.2, 2.0});
  EXPECT_NEAR(s.right * p.wheel_radius_m, p.max_wheel_rim_speed_mps, 1e-12);
  const BodyVelocity scaled = minav::engine::body_velocity_of_wheels(p, s);
  EXPECT_NEAR(scaled.v_mps / scaled.omega_radps, 1.2 / 2.0, 1e-12);  // same curvature
}

TEST(WheelEncoder, CountsWholeTicksFromHalfATickOffAnEdge) {
  WheelEncoder encoder;
  const double tick = 2.0 * std::numbers::pi / 500.0;
  encoder.add_rotation(-0.4 * tick);  // jitter at rest does not count
  EXPECT_EQ(encoder.ticks(500), 0);
  encoder.add_rotation(0.8 * tick);
  EXPECT_EQ(encoder.ticks(500), 0);
  encoder.add_rotation(2.0 * tick);  // 2.4 ticks
  EXPECT_EQ(encoder.ticks(500), 2);
  encoder.add_rotation(-3.0 * tick);  // -0.6 ticks
  EXPECT_EQ(encoder.ticks(500), -1);
}

TEST(DeadReckoning, IntegratesStraightLinesAndTurns) {
  const PioneerParams p;
  const double metres_per_tick = 2.0 * std::numbers::pi * p.wheel_radius_m / 500.0;
  DeadReckoning odometry;
  odometry.reset({1.0, 2.0, std::numbers::pi / 2}, 10, 20);
  odometry.update(p, 110, 120);  // 100 ticks on both wheels: straight along +y
  EXPECT_NEAR(odometry.pose().x_m, 1.0, 1e-12);
  EXPECT_NEAR(odometry.pose().y_m, 2.0 + 100 * metres_per_tick, 1e-12);
  // Opposite ticks turn in place: dyaw = 2 n d / track.
  odometry.update(p, 60, 170);
  EXPECT_NEAR(odometry.pose().yaw_rad, std::numbers::pi / 2 + 100 * metres_per_tick / p.track_m,
              1e-12);
  EXPECT_NEAR(odometry.pose().y_m, 2.0 + 100 * metres_per_tick, 1e-12);
}

}  // namespace
