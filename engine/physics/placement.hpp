#pragma once
// Whether the robot fits at a pose of a world before it is put there: a start pose or the pose a
// kidnapped robot is put down at.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "engine/physics/pioneer_params.hpp"

namespace minav::engine {

/// A triangle of the floor seen from above (world x, y in metres).
using FloorTriangle = std::array<Eigen::Vector2d, 3>;

/// Checks robot poses against one world: the chassis box (PioneerParams' footprint and height,
/// the box that meets walls in PhysicsWorld) must not touch the static collision mesh, and a
/// vertical ray through the base origin and through each wheel's and the caster's contact point
/// must meet the floor's geometry. A world without floor geometry has the physics' floor plane
/// everywhere, so only its walls are checked. Built once per world (a Bullet collision world of
/// the mesh); the checks do not change it.
class PlacementChecker {
 public:
  /// `vertices_m` and `triangles`: the static collision mesh, as given to
  /// PhysicsWorld::add_static_mesh (may be empty); `floor`: the floor's triangles. Throws
  /// minav::InputError for invalid parameters.
  PlacementChecker(const PioneerParams& params, std::span<const Eigen::Vector3d> vertices_m,
                   std::span<const std::array<std::uint32_t, 3>> triangles,
                   std::vector<FloorTriangle> floor);
  ~PlacementChecker();
  PlacementChecker(const PlacementChecker&) = delete;
  PlacementChecker& operator=(const PlacementChecker&) = delete;

  /// What is wrong with the robot's base frame at (x, y) with heading yaw: empty when it fits,
  /// else a phrase such as "its chassis overlaps the world's geometry at (1.2, 0.4, 0.1) m" or
  /// "its right wheel at (3.1, -0.2) m is off the floor".
  [[nodiscard]] std::string problem_at(double x_m, double y_m, double yaw_rad) const;

  /// Whether the world has floor geometry (else the floor is checked nowhere).
  [[nodiscard]] bool has_floor() const { return !floor_.empty(); }

  /// Whether (x, y) lies within the extent of the world's geometry seen from above (its floor
  /// and its collision mesh); true when it has none.
  [[nodiscard]] bool within_extent(double x_m, double y_m) const;

 private:
  struct Bullet;
  PioneerParams params_;
  std::vector<FloorTriangle> floor_;
  std::unique_ptr<Bullet> bullet_;
  Eigen::Vector2d extent_min_;
  Eigen::Vector2d extent_max_;

  [[nodiscard]] bool on_floor(const Eigen::Vector2d& p) const;
};

}  // namespace minav::engine
