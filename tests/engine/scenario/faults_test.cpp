// The repeat's faults on their own (RepeatFaults), on synthetic frames and a bare physics world,
// and the camera's sensor effects (CameraSensor).
#include "engine/scenario/faults.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/core.hpp>
#include <random>
#include <string>
#include <vector>

#include "engine/scenario/camera_sensor.hpp"
#include "engine/scenario/scenario_io.hpp"

namespace {

using namespace minav::engine;

// The faults of a scenario written as YAML, loaded and checked as a file's.
std::vector<FaultConfig> faults_of(const std::string& yaml) {
  const std::string text =
      "name: f\nworld: w.glb\nteach: {waypoints: [[0, 0], [4, 0]]}\nrepeat: {faults: " + yaml +
      "}\n";
  return parse_scenario(text, "f.yaml", "/base").repeat.faults;
}

// A textured 64 x 48 gray frame (a horizontal ramp with vertical stripes).
cv::Mat textured() {
  cv::Mat image(48, 64, CV_8UC1);
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x)
      image.at<unsigned char>(y, x) = static_cast<unsigned char>(60 + 2 * x + (x % 8 < 4 ? 30 : 0));
  }
  return image;
}

CameraFrame frame_at(const RepeatFaults& faults, int k, double t_s) {
  CameraFrame f;
  f.frame = k;
  f.t_s = t_s;
  f.image = textured();
  faults.begin_capture(f);
  return f;
}

// Delivers frames 0..n-1 every 0.2 s; returns which were lost.
std::vector<bool> deliver_frames(RepeatFaults& faults, int n, std::vector<RunEvent>& events) {
  std::vector<bool> lost;
  for (int k = 0; k < n; ++k) {
    const CameraFrame f = frame_at(faults, k, 0.2 * k);
    lost.push_back(!faults.deliver(f, 0.2 * k, events));
  }
  return lost;
}

TEST(RepeatFaults, WithoutFaultsNothingChangesAndNothingIsDrawn) {
  const std::vector<FaultConfig> none;
  std::mt19937_64 rng(7);
  const std::mt19937_64 before = rng;
  RepeatFaults faults(none, PioneerParams{}, rng, nullptr);
  EXPECT_EQ(rng, before);
  CameraFrame f = frame_at(faults, 0, 0.0);
  const cv::Mat original = f.image.clone();
  EXPECT_EQ(faults.lighting(f, 0.7), 0.7);
  faults.occlude(f, f.image, 1.0);
  faults.black_out(f);
  std::vector<RunEvent> events;
  EXPECT_TRUE(faults.deliver(f, 0.0, events));
  EXPECT_EQ(cv::countNonZero(f.image != original), 0);
  EXPECT_TRUE(events.empty());
  EXPECT_TRUE(faults.reports().empty());
}

TEST(RepeatFaults, FramesAreLostWithTheProbabilityInTheWindowOnly) {
  const std::vector<FaultConfig> config =
      faults_of("[{type: frame_drop, start_s: 20, duration_s: 100, probability: 0.3}]");
  std::mt19937_64 rng(3);
  RepeatFaults faults(config, PioneerParams{}, rng, nullptr);
  std::vector<RunEvent> events;
  const std::vector<bool> lost = deliver_frames(faults, 700, events);
  int in_window = 0;
  int dropped = 0;
  for (int k = 0; k < 700; ++k) {
    const double t = 0.2 * k;
    if (t < 20.0 || t >= 120.0) {
      EXPECT_FALSE(lost[static_cast<std::size_t>(k)]) << k;
    } else {
      ++in_window;
      dropped += lost[static_cast<std::size_t>(k)] ? 1 : 0;
    }
  }
  EXPECT_EQ(in_window, 500);
  EXPECT_NEAR(dropped / 500.0, 0.3, 0.06);
  // One line where it starts, one where it ends with the count: not one per lost frame.
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].detail, "frame_drop start: probability 0.30");
  EXPECT_EQ(events[0].frame, 100);
  EXPECT_EQ(events[1].detail, "frame_drop end: " + std::to_string(dropped) + " of 500 frames lost");
  EXPECT_EQ(events[1].frame, 600);
  ASSERT_EQ(faults.reports().size(), 1u);
  EXPECT_EQ(faults.reports()[0].frames_in_window, 500);
  EXPECT_EQ(faults.reports()[0].frames_affected, dropped);
  // The same seed loses the same frames; another seed other ones.
  std::mt19937_64 same(3), other(4);
  RepeatFaults again(config, PioneerParams{}, same, nullptr);
  RepeatFaults different(config, PioneerParams{}, other, nullptr);
  std::vector<RunEvent> ignored;
  EXPECT_EQ(deliver_frames(again, 700, ignored), lost);
  EXPECT_NE(deliver_frames(different, 700, ignored), lost);
}

TEST(RepeatFaults, AFrameDropStillActiveAtTheEndIsClosedWithItsCount) {
  const std::vector<FaultConfig> config =
      faults_of("[{type: frame_drop, start_s: 1, duration_s: 100, probability: 1}]");
  std::mt19937_64 rng(3);
  RepeatFaults faults(config, PioneerParams{}, rng, nullptr);
  std::vector<RunEvent> events;
  const std::vector<bool> lost = deliver_frames(faults, 10, events);
  EXPECT_EQ(lost,
            std::vector<bool>({false, false, false, false, false, true, true, true, true, true}));
  faults.finish(1.9, 9, events);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[1].detail, "frame_drop end: 5 of 5 frames lost (the phase ended)");
}

TEST(RepeatFaults, AnOcclusionCoversItsFractionOfTheViewFromOneSide) {
  for (const double fraction : {0.25, 0.5}) {
    SCOPED_TRACE("fraction " + std::to_string(fraction));
    const std::vector<FaultConfig> config = faults_of(
        "[{type: occlusion, start_s: 1, duration_s: 1, fraction: " + std::to_string(fraction) +
        "}]");
    std::mt19937_64 rng(11);
    RepeatFaults faults(config, PioneerParams{}, rng, nullptr);
    // A white frame: the patch is what is darker.
    CameraFrame before = frame_at(faults, 0, 0.8);
    before.image.setTo(255);
    faults.occlude(before, before.image, 1.0);
    EXPECT_EQ(cv::countNonZero(before.image != 255), 0);
    CameraFrame f = frame_at(faults, 5, 1.0);
    f.image.setTo(255);
    faults.occlude(f, f.image, 1.0);
    cv::Mat dark = f.image < 128;
    EXPECT_NEAR(cv::countNonZero(dark) / double(f.image.total()), fraction, 0.03);
    // Dark (a near object), textured, and the same patch on every frame of the fault.
    cv::Scalar mean, stddev;
    cv::meanStdDev(f.image, mean, stddev, dark);
    EXPECT_LT(mean[0], 70.0);
    EXPECT_GT(stddev[0], 1.0);
    CameraFrame g = frame_at(faults, 6, 1.2);
    g.image.setTo(255);
    faults.occlude(g, g.image, 1.0);
    EXPECT_EQ(cv::countNonZero(g.image != f.image), 0);
    // Lit like the scene: at half the brightness, half the gray level.
    CameraFrame h = frame_at(faults, 7, 1.4);
    h.image.setTo(255);
    faults.occlude(h, h.image, 0.5);
    cv::Scalar dim = cv::mean(h.image, dark);
    EXPECT_NEAR(dim[0], 0.5 * mean[0], 2.0);
    std::vector<RunEvent> events;
    (void)faults.deliver(f, 1.0, events);
    ASSERT_EQ(events.size(), 1u);
    EXPECT_EQ(events[0].detail.rfind(
                  "occlusion start: " + std::to_string(static_cast<int>(100 * fraction)) +
                      " % of the view from the ",
                  0),
              0u)
        << events[0].detail;
  }
  // The side comes from the seed: over a few seeds, more than one.
  std::vector<std::string> sides;
  const std::vector<FaultConfig> config =
      faults_of("[{type: occlusion, start_s: 0, duration_s: 1, fraction: 0.3}]");
  for (std::uint64_t seed = 0; seed < 12; ++seed) {
    std::mt19937_64 rng(seed);
    RepeatFaults faults(config, PioneerParams{}, rng, nullptr);
    CameraFrame f = frame_at(faults, 0, 0.0);
    faults.occlude(f, f.image, 1.0);
    std::vector<RunEvent> events;
    (void)faults.deliver(f, 0.0, events);
    const std::string side = events.at(0).detail.substr(events[0].detail.rfind(' ') + 1);
    if (std::find(sides.begin(), sides.end(), side) == sides.end())
      sides.push_back(side);
  }
  EXPECT_GE(sides.size(), 3u);
}

TEST(RepeatFaults, LightsOffSetsTheLightingOfTheFramesItCovers) {
  const std::vector<FaultConfig> config = faults_of(
      "[{type: lights_off, start_s: 1, duration_s: 0.5, lighting: 0.1}, {type: "
      "lights_off, start_s: 3, duration_s: 1}]");
  std::mt19937_64 rng(1);
  RepeatFaults faults(config, PioneerParams{}, rng, nullptr);
  EXPECT_EQ(faults.lighting(frame_at(faults, 0, 0.8), 0.9), 0.9);
  EXPECT_EQ(faults.lighting(frame_at(faults, 0, 1.0), 0.9), 0.1);
  EXPECT_EQ(faults.lighting(frame_at(faults, 0, 1.5), 0.9), 0.9);
  EXPECT_EQ(faults.lighting(frame_at(faults, 0, 3.5), 0.9), 0.0);  // lighting's default: off
  std::vector<RunEvent> events;
  (void)deliver_frames(faults, 25, events);
  ASSERT_EQ(events.size(), 4u);
  EXPECT_EQ(events[0].detail, "lights_off start: lighting 0.10");
  EXPECT_EQ(events[0].frame, 5);
  EXPECT_EQ(events[1].detail, "lights_off end");
  EXPECT_EQ(events[1].frame, 8);
  EXPECT_EQ(events[2].detail, "lights_off start: lighting 0.00");
  EXPECT_EQ(faults.reports()[0].frames_affected, 3);
  EXPECT_EQ(faults.reports()[1].frames_affected, 5);
}

TEST(RepeatFaults, ABlackoutOverAnOcclusionIsBlack) {
  const std::vector<FaultConfig> config = faults_of(
      "[{type: occlusion, start_s: 0, duration_s: 2, fraction: 0.5}, {type: blackout, "
      "start_s: 1, duration_s: 0.5}]");
  std::mt19937_64 rng(1);
  RepeatFaults faults(config, PioneerParams{}, rng, nullptr);
  CameraFrame f = frame_at(faults, 5, 1.0);
  faults.occlude(f, f.image, 1.0);
  faults.black_out(f);
  EXPECT_EQ(cv::countNonZero(f.image), 0);
}

// A bare physics world with the robot driving straight along +x from the origin.
struct Drive {
  std::mt19937_64 rng{1};
  PhysicsWorld world{PioneerParams{}, rng};
  Drive() { world.spawn_robot(0.0, 0.0, 0.0); }
  // Steps with the faults, as the repeat loop does; returns the end reason if any.
  std::string run(RepeatFaults& faults, int steps, std::vector<RunEvent>& events) {
    for (int i = 0; i < steps; ++i) {
      world.set_command(0.3, 0.0);
      const std::string end = faults.before_step(world, i / 48, events);
      if (!end.empty())
        return end;
      world.step();
    }
    return "";
  }
};

TEST(RepeatFaults, AKidnapMovesTheRobotOnceAndTheOdometryGoesOn) {
  const std::vector<FaultConfig> config =
      faults_of("[{type: kidnap, start_s: 1, dx_m: 0.4, dy_m: -0.3, dyaw_deg: 15}]");
  Drive drive;
  std::mt19937_64 rng(1);
  RepeatFaults faults(config, PioneerParams{}, rng, nullptr);
  std::vector<RunEvent> events;
  EXPECT_EQ(drive.run(faults, 240, events), "");
  const Pose2D before = drive.world.ground_truth_2d();
  const Pose2D odometry = drive.world.odometry();
  EXPECT_TRUE(events.empty());
  // Step 240, t = 1 s: the kidnap, before the step.
  EXPECT_EQ(faults.before_step(drive.world, 5, events), "");
  const Pose2D after = drive.world.ground_truth_2d();
  EXPECT_NEAR(after.x_m - before.x_m, 0.4, 1e-9);
  EXPECT_NEAR(after.y_m - before.y_m, -0.3, 1e-9);
  EXPECT_NEAR(after.yaw_rad - before.yaw_rad, 15.0 * std::numbers::pi / 180.0, 1e-9);
  EXPECT_EQ(drive.world.odometry().x_m, odometry.x_m);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_NEAR(events[0].t_s, 1.0, 1e-9);
  EXPECT_EQ(events[0].detail.rfind("kidnap: moved by (0.400, -0.300) m and 15.0 deg, from (", 0),
            0u)
      << events[0].detail;
  EXPECT_EQ(drive.run(faults, 480, events), "");
  EXPECT_EQ(events.size(), 1u);  // once
  ASSERT_EQ(faults.reports().size(), 1u);
  EXPECT_TRUE(faults.reports()[0].applied);
  EXPECT_NEAR(faults.reports()[0].put_down.x_m, after.x_m, 1e-9);
}

TEST(RepeatFaults, AKidnapIntoAWallEndsThePhase) {
  // A wall across x = 1 m: the robot, at about 0.2 m after 1 s, would be put down 0.9 m ahead.
  const std::vector<Eigen::Vector3d> vertices{{1, -2, 0}, {1, 2, 0}, {1, 2, 1}, {1, -2, 1}};
  const std::vector<std::array<std::uint32_t, 3>> triangles{{0, 1, 2}, {0, 2, 3}};
  const PlacementChecker placement(PioneerParams{}, vertices, triangles, {});
  const std::vector<FaultConfig> config = faults_of("[{type: kidnap, start_s: 1, dx_m: 0.9}]");
  Drive drive;
  std::mt19937_64 rng(1);
  RepeatFaults faults(config, PioneerParams{}, rng, &placement);
  std::vector<RunEvent> events;
  EXPECT_EQ(drive.run(faults, 480, events), "kidnap_blocked");
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].detail.rfind("kidnap blocked: the robot cannot be put down at (", 0), 0u);
  EXPECT_NE(events[0].detail.find("its chassis"), std::string::npos);
  EXPECT_FALSE(faults.reports()[0].applied);
  EXPECT_LT(drive.world.ground_truth_2d().x_m, 0.5);  // not moved
}

TEST(RepeatFaults, ASlipRegionActsOnTheTyresInsideIt) {
  // The robot drives along y = 0; a slip region under its left tyre only (y 0.1 .. 0.3) from
  // x = 0.1 to 0.2 m.
  const std::vector<FaultConfig> config =
      faults_of("[{type: slip, region: [[0.1, 0.1], [0.2, 0.3]], friction: 0.05}]");
  Drive drive;
  std::mt19937_64 rng(1);
  RepeatFaults faults(config, PioneerParams{}, rng, nullptr);
  std::vector<RunEvent> events;
  EXPECT_EQ(drive.run(faults, 3 * 240, events), "");
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].detail, "slip enter: left wheel enters repeat.faults.0 (friction 0.05)");
  EXPECT_EQ(events[1].detail, "slip leave: left wheel leaves repeat.faults.0");
  EXPECT_GT(events[1].t_s, events[0].t_s);
  EXPECT_EQ(faults.reports()[0].entries, 1);
}

TEST(RepeatFaults, AWeakMotorActsInItsIntervalAndSaysSo) {
  // A right motor at 2 % of its torque while the robot accelerates from rest: it turns right.
  // (Cruising on a flat floor needs little torque: a weak motor shows where torque is needed.)
  const std::vector<FaultConfig> config =
      faults_of("[{type: wheel_torque, start_s: 0, duration_s: 1, wheel: right, fraction: 0.02}]");
  Drive drive;
  std::mt19937_64 rng(1);
  RepeatFaults faults(config, PioneerParams{}, rng, nullptr);
  std::vector<RunEvent> events;
  EXPECT_EQ(drive.run(faults, 2 * 240, events), "");
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].detail, "wheel_torque start: right wheel at 0.02 of its torque limit");
  EXPECT_EQ(events[0].t_s, 0.0);
  EXPECT_EQ(events[1].detail, "wheel_torque end: right wheel");
  EXPECT_NEAR(events[1].t_s, 1.0, 1e-9);
  EXPECT_LT(drive.world.ground_truth_2d().yaw_rad, -0.02);
  // Without it, straight on.
  Drive clean;
  const std::vector<FaultConfig> none;
  RepeatFaults no_faults(none, PioneerParams{}, rng, nullptr);
  EXPECT_EQ(clean.run(no_faults, 2 * 240, events), "");
  EXPECT_NEAR(clean.world.ground_truth_2d().yaw_rad, 0.0, 1e-3);
}

TEST(CameraSensor, EverythingOffLeavesTheImageAndTheGeneratorAlone) {
  const CameraConfig config;
  const auto camera = minav::render::PinholeCamera::from_hfov(64, 48, 60.0);
  const CameraSensor sensor(config, camera, minav::render::CameraMount{}.X_RC());
  EXPECT_FALSE(sensor.enabled());
  EXPECT_FALSE(sensor.draws_random());
  cv::Mat image = textured();
  const cv::Mat original = image.clone();
  std::mt19937_64 rng(1);
  const std::mt19937_64 before = rng;
  sensor.apply_blur(image, {0.3, 0.5});
  sensor.apply_sensor(image, rng);
  EXPECT_EQ(cv::countNonZero(image != original), 0);
  EXPECT_EQ(rng, before);
}

TEST(CameraSensor, MotionBlurFollowsTheImageMotionOfTheExposure) {
  CameraConfig config;
  config.motion_blur.strength = 1.0;
  config.exposure_time_s = 0.05;
  const auto camera = minav::render::PinholeCamera::from_hfov(64, 48, 60.0);
  const CameraSensor sensor(config, camera, minav::render::CameraMount{}.X_RC());
  EXPECT_TRUE(sensor.enabled());
  // Turning left at 1 rad/s: f * omega * t_exp pixels of horizontal motion, content to the right.
  const minav::render::MotionBlur turn = sensor.motion_blur({0.0, 1.0});
  EXPECT_NEAR(turn.shift_px, camera.fx * 1.0 * 0.05, 1e-9);
  EXPECT_EQ(turn.zoom, 0.0);
  // Forward at 1 m/s: a radial blur about the principal point (the optical axis looks ahead).
  const minav::render::MotionBlur forward = sensor.motion_blur({1.0, 0.0});
  EXPECT_EQ(forward.shift_px, 0.0);
  EXPECT_NEAR(forward.zoom, 0.05 / kMotionBlurDepthM, 1e-12);
  EXPECT_NEAR(forward.center_x, camera.cx, 1e-9);
  EXPECT_NEAR(forward.center_y, camera.cy, 1e-9);
  // Turning smooths the stripes along the rows and blurs nothing across them (the rows stay
  // alike); standing still blurs nothing.
  cv::Mat still = textured();
  sensor.apply_blur(still, {0.0, 0.0});
  EXPECT_EQ(cv::countNonZero(still != textured()), 0);
  cv::Mat turned = textured();
  sensor.apply_blur(turned, {0.0, 1.0});
  const auto edge_energy = [](const cv::Mat& image) {
    cv::Mat a, b;
    image.colRange(1, image.cols).convertTo(a, CV_64F);
    image.colRange(0, image.cols - 1).convertTo(b, CV_64F);
    const cv::Mat d = a - b;
    return cv::sum(d.mul(d))[0];
  };
  EXPECT_LT(edge_energy(turned), 0.6 * edge_energy(textured()));
  EXPECT_EQ(cv::countNonZero(turned.rowRange(1, 48) != turned.rowRange(0, 47)), 0);
  // A stronger blur blurs more.
  config.motion_blur.strength = 3.0;
  const CameraSensor stronger(config, camera, minav::render::CameraMount{}.X_RC());
  EXPECT_NEAR(stronger.motion_blur({0.0, 1.0}).shift_px, 3.0 * turn.shift_px, 1e-9);
}

TEST(CameraSensor, NoiseGainAndVignettingDrawFromTheGivenGenerator) {
  CameraConfig config;
  config.noise_sigma = 4.0;
  config.gain = 1.5;
  config.vignetting = 0.5;
  const auto camera = minav::render::PinholeCamera::from_hfov(64, 48, 60.0);
  const CameraSensor sensor(config, camera, minav::render::CameraMount{}.X_RC());
  EXPECT_TRUE(sensor.draws_random());
  cv::Mat a(48, 64, CV_8UC1, cv::Scalar(100)), b = a.clone(), c = a.clone();
  std::mt19937_64 ra(5), rb(5), rc(6);
  sensor.apply_sensor(a, ra);
  sensor.apply_sensor(b, rb);
  sensor.apply_sensor(c, rc);
  EXPECT_EQ(cv::countNonZero(a != b), 0);
  EXPECT_GT(cv::countNonZero(a != c), 0);
  // The gain brightens the centre, the vignetting darkens the corners.
  EXPECT_NEAR(cv::mean(a(cv::Rect(28, 20, 8, 8)))[0], 150.0, 5.0);
  EXPECT_LT(cv::mean(a(cv::Rect(0, 0, 4, 4)))[0], 100.0);
}

}  // namespace
