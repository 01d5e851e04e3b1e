#pragma once
// The robot poses a scenario puts the robot at, checked against its world before a run starts:
// the teach start, the repeat start and each kidnap's put-down pose.

#include <memory>
#include <vector>

#include "engine/physics/placement.hpp"
#include "engine/scenario/scenario.hpp"
#include "engine/world/world.hpp"

namespace minav::engine {

/// The triangles of a world's meshes that make its floor, seen from above: those whose three
/// corners lie within `band_m` of the physics' floor plane z = 0 (the floor the wheels roll on).
[[nodiscard]] std::vector<FloorTriangle> floor_triangles(const world::World& world,
                                                         double band_m = 0.01);

/// The placement checker of a loaded world (its collision triangles and floor) for the robot of
/// a scenario.
[[nodiscard]] std::unique_ptr<PlacementChecker> make_placement_checker(const Scenario& scenario,
                                                                       const world::World& world);

/// Where a kidnap is expected to put the robot down, for checking it before the run: the robot is
/// taken to be on the taught path, as far along it from the repeat start's projection as
/// repeat.speed_mps covers by start_s (the end of the path at most), heading along it; the fault
/// moves that pose by (dx_m, dy_m) and turns it by dyaw_deg. The run checks the pose it really
/// puts the robot down at again.
[[nodiscard]] Pose2Config expected_kidnap_pose(const Scenario& scenario, const FaultConfig& kidnap);

/// Checks the teach start (the first waypoint, heading to the second), the repeat start
/// (repeat.start moved by repeat.start_offset) and each kidnap's expected put-down pose against
/// the world: the robot's chassis clear of walls and furniture, its wheels on the floor. Throws
/// minav::InputError naming the field (teach.waypoints, repeat.start, repeat.faults.N), where it
/// was given and what is wrong.
void check_placements(const Scenario& scenario, const PlacementChecker& checker);

}  // namespace minav::engine
