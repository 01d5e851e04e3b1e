#include "engine/scenario/placement_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <numbers>
#include <string>

#include "core/error.hpp"
#include "engine/scenario/polyline.hpp"

namespace minav::engine {
namespace {

double radians(double degrees) {
  return degrees * std::numbers::pi / 180.0;
}

std::string pose_text(const Pose2Config& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(x %.3f m, y %.3f m, yaw %.1f deg)", p.x, p.y, p.yaw_deg);
  return text;
}

// The location to name for a field: the first of `paths` given in the file or an override.
std::string location(const Scenario& s, std::initializer_list<const char*> paths) {
  for (const char* path : paths) {
    for (const auto& [given, at] : s.sources.where) {
      if (given == path || given.rfind(std::string(path) + ".", 0) == 0)
        return s.sources.at(given);
    }
  }
  return s.sources.at(*paths.begin());
}

// What a pose's problem says, with the likely cause when the pose is not even within the
// world's extent: a file read with the wrong up axis or scale puts the path outside its world.
std::string with_cause(const PlacementChecker& checker, const Pose2Config& pose,
                       const std::string& problem) {
  if (checker.within_extent(pose.x, pose.y))
    return problem;
  return problem +
         "; the pose is outside the world's extent (are world.up_axis and world.scale right?)";
}

}  // namespace

std::vector<FloorTriangle> floor_triangles(const world::World& world, double band_m) {
  std::vector<FloorTriangle> floor;
  for (const world::Mesh& mesh : world.meshes) {
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
      FloorTriangle triangle;
      bool flat = true;
      for (std::size_t k = 0; k < 3; ++k) {
        const Eigen::Vector3f& p = mesh.positions[mesh.indices[t + k]];
        flat = flat && std::abs(p.z()) <= band_m;
        triangle[k] = Eigen::Vector2d(p.x(), p.y());
      }
      const Eigen::Vector2d a = triangle[1] - triangle[0];
      const Eigen::Vector2d b = triangle[2] - triangle[0];
      if (flat && std::abs(a.x() * b.y() - a.y() * b.x()) > 1e-12)
        floor.push_back(triangle);
    }
  }
  return floor;
}

std::unique_ptr<PlacementChecker> make_placement_checker(const Scenario& scenario,
                                                         const world::World& world) {
  PioneerParams params;
  params.time_step_s = scenario.physics.dt_s;
  const world::CollisionMesh& collision = world.collision;
  std::vector<std::array<std::uint32_t, 3>> triangles(collision.triangle_count());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    triangles[t] = {collision.indices[3 * t], collision.indices[3 * t + 1],
                    collision.indices[3 * t + 2]};
  }
  return std::make_unique<PlacementChecker>(params, collision.vertices, triangles,
                                            floor_triangles(world));
}

Pose2Config expected_kidnap_pose(const Scenario& scenario, const FaultConfig& kidnap) {
  const Polyline path(scenario.teach.waypoints);
  const Pose2Config start = repeat_start_pose(scenario.repeat);
  const double start_arc = std::clamp(path.project({start.x, start.y}).arc_m, 0.0, path.length_m());
  const double arc =
      std::min(path.length_m(), start_arc + scenario.repeat.speed_mps * kidnap.start_s);
  const Point2 at = path.point_at(arc);
  // The heading along the path there: the direction of the segment the point lies on.
  const double step = 1e-3;
  const Point2 before = path.point_at(std::max(0.0, arc - step));
  const Point2 after = path.point_at(std::min(path.length_m(), arc + step));
  const double heading = std::atan2(after.y - before.y, after.x - before.x);
  Pose2Config pose;
  pose.x = at.x + kidnap.dx_m;
  pose.y = at.y + kidnap.dy_m;
  pose.yaw_deg = heading * 180.0 / std::numbers::pi + kidnap.dyaw_deg;
  return pose;
}

void check_placements(const Scenario& scenario, const PlacementChecker& checker) {
  const char* const kExpected =
      "expected a pose on the world's floor with the robot clear of walls and furniture";
  if (scenario.teach.waypoints.size() >= 2) {
    const Pose2Config teach = teach_start_pose(scenario.teach);
    const std::string problem = checker.problem_at(teach.x, teach.y, radians(teach.yaw_deg));
    if (!problem.empty()) {
      throw InputError(
          where_what(location(scenario, {"teach.waypoints"}),
                     "teach.waypoints: the teach starts on waypoint 0 at " + pose_text(teach) +
                         ", but " + with_cause(checker, teach, problem) + " (" + kExpected + ")"));
    }
  }
  const Pose2Config start = repeat_start_pose(scenario.repeat);
  const std::string problem = checker.problem_at(start.x, start.y, radians(start.yaw_deg));
  if (!problem.empty()) {
    const bool given = std::any_of(
        scenario.sources.where.begin(), scenario.sources.where.end(), [](const auto& entry) {
          return entry.first == "repeat.start" || entry.first.rfind("repeat.start.", 0) == 0;
        });
    std::string what = "repeat.start: the repeat starts at " + pose_text(start);
    if (!given)
      what += " (the taught start)";
    what += ", but " + with_cause(checker, start, problem) + " (" + kExpected + ")";
    throw InputError(
        where_what(location(scenario, {"repeat.start_offset", "repeat.start", "repeat"}), what));
  }
  for (std::size_t i = 0; i < scenario.repeat.faults.size(); ++i) {
    const FaultConfig& f = scenario.repeat.faults[i];
    if (f.type != FaultType::kKidnap)
      continue;
    const Pose2Config put_down = expected_kidnap_pose(scenario, f);
    const std::string why = checker.problem_at(put_down.x, put_down.y, radians(put_down.yaw_deg));
    if (why.empty())
      continue;
    const std::string item = "repeat.faults." + std::to_string(i);
    throw InputError(where_what(
        scenario.sources.at(item),
        item + ": the kidnap is expected to put the robot down at " + pose_text(put_down) +
            " (the taught path at repeat.speed_mps after start_s, moved by dx_m, dy_m and "
            "dyaw_deg), but " +
            with_cause(checker, put_down, why) +
            " (expected a displacement that puts the robot down on the floor, clear of "
            "walls and furniture)"));
  }
}

}  // namespace minav::engine
