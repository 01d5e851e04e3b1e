#pragma once
// The robot camera: pinhole intrinsics and the mounting on the robot. Frames: the world and the
// robot are x forward, y left, z up; the camera frame C is the optical frame (x right, y down,
// z along the optical axis), so a point p_C projects to u = fx x/z + cx, v = fy y/z + cy with
// pixel centres at integer (u, v), (0, 0) the centre of the top-left pixel.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/camera_intrinsics.hpp"

namespace minav::render {

/// Pinhole intrinsics in pixels: the same model the navigation stack uses (core/).
using PinholeCamera = minav::CameraIntrinsics;

/// Projects a point of the camera frame; false when it is not in front of the camera.
bool project(const PinholeCamera& camera, const Eigen::Vector3d& p_C, Eigen::Vector2d& uv);

/// Where the camera sits on the robot. The default is the paper's setup: optical axis
/// horizontal, looking forward.
struct CameraMount {
  double height_m = 0.45;   ///< Above the floor (the robot frame sits on the floor).
  double forward_m = 0.15;  ///< Ahead of the robot frame's origin.
  double lateral_m = 0.0;   ///< To the left of the robot frame's origin.
  double pitch_deg = 0.0;   ///< Positive looks down.

  /// X_RC: the camera's optical frame in the robot frame.
  [[nodiscard]] Eigen::Isometry3d X_RC() const;
};

/// X_WR of a robot on the floor at (x, y) with heading yaw (radians, about z).
[[nodiscard]] Eigen::Isometry3d planar_pose(double x_m, double y_m, double yaw_rad);

/// The OpenGL clip transform of the camera: camera-frame points to clip space, with image row 0
/// written to framebuffer row 0 (so glReadPixels returns the image top row first).
[[nodiscard]] Eigen::Matrix4f projection_matrix(const PinholeCamera& camera, double near_m,
                                                double far_m);

}  // namespace minav::render
