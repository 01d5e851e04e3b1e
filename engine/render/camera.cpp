#include "engine/render/camera.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "core/error.hpp"

namespace minav::render {

bool project(const PinholeCamera& camera, const Eigen::Vector3d& p_C, Eigen::Vector2d& uv) {
  if (p_C.z() <= 0.0)
    return false;
  uv = {camera.fx * p_C.x() / p_C.z() + camera.cx, camera.fy * p_C.y() / p_C.z() + camera.cy};
  return true;
}

Eigen::Isometry3d CameraMount::X_RC() const {
  // Optical axes in the robot frame: x_C = -y_R, y_C = -z_R, z_C = x_R.
  Eigen::Matrix3d optical;
  optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  const double pitch = pitch_deg * std::numbers::pi / 180.0;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix() * optical;
  X.translation() = Eigen::Vector3d(forward_m, lateral_m, height_m);
  return X;
}

Eigen::Isometry3d planar_pose(double x_m, double y_m, double yaw_rad) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(x_m, y_m, 0.0);
  return X;
}

Eigen::Matrix4f projection_matrix(const PinholeCamera& k, double n, double f) {
  // Window x = u + 0.5 and window y = v + 0.5 for a point that projects to pixel (u, v).
  const double w = k.width;
  const double h = k.height;
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = 2.0 * k.fx / w;
  P(0, 2) = 2.0 * (k.cx + 0.5) / w - 1.0;
  P(1, 1) = 2.0 * k.fy / h;
  P(1, 2) = 2.0 * (k.cy + 0.5) / h - 1.0;
  P(2, 2) = (f + n) / (f - n);
  P(2, 3) = -2.0 * f * n / (f - n);
  P(3, 2) = 1.0;
  return P.cast<float>();
}

}  // namespace minav::render
