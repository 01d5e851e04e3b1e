#pragma once
// Walkers: people moving along waypoint polylines. The pose at time t is a pure function of t,
// so a run can be replayed or rendered at any instant.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace minav::world {

/// How one person walks.
struct WalkerSpec {
  std::string name = "walker";
  std::vector<Eigen::Vector2d> waypoints_m;  ///< At least one (x, y) on the floor.
  double speed_mps = 1.2;
  bool loop = false;              ///< Walk back to the first waypoint and around again.
  double start_time_s = 0.0;      ///< Stands at the first waypoint before this time.
  double bob_amplitude_m = 0.02;  ///< Vertical gait bobbing (two bobs per stride).
  double stride_m = 1.4;          ///< Distance of one full stride (two steps).
  double height_m = 1.75;         ///< Of the built-in person mesh.
  double radius_m = 0.25;         ///< Of the bounding cylinder (kinematic body for the physics).
  std::string mesh_path;          ///< Empty: the built-in person mesh.
};

/// Pose of the walker's feet frame in the world at time t (x along the walking direction,
/// z up). Before start_time_s: first waypoint; past the end of an open path: the last waypoint.
[[nodiscard]] Eigen::Isometry3d walker_pose(const WalkerSpec& spec, double t_s);

/// Throws minav::InputError when the spec is unusable (no waypoints, non-positive speed, ...).
void validate(const WalkerSpec& spec);

}  // namespace minav::world
