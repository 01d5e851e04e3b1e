#pragma once

namespace minav::navigation {

/// A planar pose from the robot's wheel odometry (dead reckoning): position in metres, heading
/// in radians (counter-clockwise, z up). Only its changes mean anything: odometry drifts, and its
/// origin is wherever the robot started counting.
struct OdometryPose {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;

  friend bool operator==(const OdometryPose&, const OdometryPose&) = default;
};

/// What the teach's odometry said at a key image: the distance driven since the first frame of
/// the learning sequence (the key image's place along the path) and the odometry pose then.
struct KeyImageOdometry {
  double distance_m = 0.0;
  OdometryPose pose;

  friend bool operator==(const KeyImageOdometry&, const KeyImageOdometry&) = default;
};

}  // namespace minav::navigation
