#include "core/camera_intrinsics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"

namespace {

using minav::CameraIntrinsics;

TEST(CameraIntrinsics, FromHfovPutsTheImageEdgeAtHalfTheFieldOfView) {
  const CameraIntrinsics k = CameraIntrinsics::from_hfov(640, 480, 60.0);
  // The left edge of pixel 0 (u = -0.5) sees the ray at -30 degrees.
  const double x_edge = (-0.5 - k.cx) / k.fx;
  EXPECT_NEAR(std::atan(x_edge) * 180.0 / std::numbers::pi, -30.0, 1e-9);
  EXPECT_DOUBLE_EQ(k.fx, k.fy);
  EXPECT_DOUBLE_EQ(k.cx, 319.5);
  EXPECT_DOUBLE_EQ(k.cy, 239.5);
}

TEST(CameraIntrinsics, ScaledHalvesFocalAndKeepsCentre) {
  const CameraIntrinsics k = CameraIntrinsics::from_hfov(640, 480, 60.0);
  const CameraIntrinsics h = k.scaled(0.5);
  EXPECT_EQ(h.width, 320);
  EXPECT_EQ(h.height, 240);
  EXPECT_DOUBLE_EQ(h.fx, 0.5 * k.fx);
  EXPECT_DOUBLE_EQ(h.cx, 159.5);
}

TEST(CameraIntrinsics, RejectsBadFieldOfView) {
  EXPECT_THROW((void)CameraIntrinsics::from_hfov(640, 480, 0.0), minav::InputError);
  EXPECT_THROW((void)CameraIntrinsics::from_hfov(640, 480, 180.0), minav::InputError);
  EXPECT_THROW((void)CameraIntrinsics::from_hfov(0, 480, 60.0), minav::InputError);
}

// The extremes a scenario allows are cameras; focal lengths and principal points no pinhole
// camera has (a map file's) are not.
TEST(CameraIntrinsics, ScenarioExtremesAreValidAbsurdValuesAreNot) {
  EXPECT_NO_THROW((void)CameraIntrinsics::from_hfov(16, 16, 178.9));
  EXPECT_NO_THROW((void)CameraIntrinsics::from_hfov(8192, 8192, 1.01));
  CameraIntrinsics k = CameraIntrinsics::from_hfov(160, 120, 60.0);
  k.fy = 1e-300;
  EXPECT_THROW(k.validate(), minav::InputError);
  k = CameraIntrinsics::from_hfov(160, 120, 60.0);
  k.cx = 1e308;
  EXPECT_THROW(k.validate(), minav::InputError);
  k.cx = -1.0;
  EXPECT_THROW(k.validate(), minav::InputError);
}

}  // namespace
