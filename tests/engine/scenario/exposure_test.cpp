#include "engine/scenario/exposure.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>

#include "core/error.hpp"
#include "engine/scenario/frame_stats.hpp"
#include "engine/scenario/scenario_io.hpp"

namespace {

using minav::engine::ExposureConfig;
using minav::engine::ExposureControl;
using minav::engine::ExposureMode;

cv::Mat gray(int value) {
  return cv::Mat(24, 32, CV_8UC1, cv::Scalar(value));
}

TEST(Exposure, AutoMovesTowardTheTargetWithItsTimeConstant) {
  ExposureConfig config;  // target 120, 0.5 s
  config.mode = ExposureMode::kAuto;
  ExposureControl control(config, 0.2);
  EXPECT_DOUBLE_EQ(control.exposure(), 1.0);
  control.meter(gray(60));
  EXPECT_NEAR(control.exposure(), std::pow(2.0, 1.0 - std::exp(-0.4)), 1e-12);
  ExposureControl settled(config, 0.2);
  settled.meter(gray(60), true);
  EXPECT_NEAR(settled.exposure(), 2.0, 1e-12);
  settled.meter(gray(120));
  EXPECT_NEAR(settled.exposure(), 2.0, 1e-12);  // on target: no change
}

TEST(Exposure, StaysInItsRangeAndFixedKeepsItsValue) {
  ExposureConfig config;
  config.mode = ExposureMode::kAuto;
  config.max = 4.0;
  ExposureControl control(config, 0.2);
  control.meter(gray(0), true);  // a black frame
  EXPECT_DOUBLE_EQ(control.exposure(), 4.0);
  config.mode = ExposureMode::kFixed;
  config.value = 0.7;
  ExposureControl fixed(config, 0.2);
  fixed.meter(gray(10), true);
  EXPECT_DOUBLE_EQ(fixed.exposure(), 0.7);
  EXPECT_FALSE(fixed.automatic());
}

TEST(Exposure, ScenarioFieldTakesAModeOrAMapping) {
  const char* base = "name: t\nworld: w.glb\nteach: {waypoints: [[0, 0], [3, 0]]}\n";
  using minav::engine::parse_override;
  using minav::engine::parse_scenario;
  minav::engine::Scenario s = parse_scenario(base, "t.yaml", "/base");
  EXPECT_EQ(s.camera.exposure.mode, ExposureMode::kFixed);
  s = parse_scenario(
      base, "t.yaml", "/base",
      {parse_override("camera.exposure.value=2"), parse_override("camera.exposure=auto")});
  EXPECT_EQ(s.camera.exposure.mode, ExposureMode::kAuto);
  EXPECT_DOUBLE_EQ(s.camera.exposure.value, 1.0);  // the shorthand resets the other fields
  s = parse_scenario(base, "t.yaml", "/base",
                     {parse_override("camera.exposure={mode: auto, target_gray: 100}")});
  EXPECT_DOUBLE_EQ(s.camera.exposure.target_gray, 100.0);
  // The resolved scenario reads back the same.
  EXPECT_EQ(parse_scenario(minav::engine::resolved_scenario_yaml(s), "r.yaml", "/base"), s);
  try {
    (void)parse_scenario(base, "t.yaml", "/base", {parse_override("camera.exposure=manual")});
    FAIL() << "accepted an unknown mode";
  } catch (const minav::InputError& e) {
    EXPECT_STREQ(e.what(),
                 "--set camera.exposure: camera.exposure.mode: expected one of auto, fixed, got "
                 "'manual'");
  }
}

TEST(FrameStats, CountsSaturatedBlackAndFlatFrames) {
  minav::engine::FrameStats stats;
  cv::Mat half = gray(255);
  half.colRange(0, 16).setTo(cv::Scalar(0));
  stats.add(half, 1.5);
  cv::Mat varied(24, 32, CV_8UC1);
  cv::randu(varied, 0, 256);
  stats.add(varied, 0.5);
  EXPECT_EQ(stats.frames, 2);
  EXPECT_EQ(stats.flat_frames, 1);
  EXPECT_NEAR(stats.saturated_fraction(), 0.25, 0.01);
  EXPECT_NEAR(stats.black_fraction(), 0.25, 0.01);
  EXPECT_DOUBLE_EQ(stats.exposure_mean(), 1.0);
  EXPECT_DOUBLE_EQ(stats.exposure_min, 0.5);
  EXPECT_DOUBLE_EQ(stats.exposure_max, 1.5);
}

}  // namespace
