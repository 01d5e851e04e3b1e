#include "engine/world/walker.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "core/error.hpp"

namespace minav::world {

void validate(const WalkerSpec& spec) {
  const std::string where = "walker '" + spec.name + "'";
  if (spec.waypoints_m.empty())
    throw InputError(where_what(where, "needs at least one waypoint"));
  if (!(spec.speed_mps > 0.0)) {
    throw InputError(
        where_what(where, "speed_mps must be > 0, got " + std::to_string(spec.speed_mps)));
  }
  if (!(spec.stride_m > 0.0) || !(spec.height_m > 0.0) || !(spec.radius_m > 0.0)) {
    throw InputError(where_what(where, "stride_m, height_m and radius_m must be > 0"));
  }
}

Eigen::Isometry3d walker_pose(const WalkerSpec& spec, double t_s) {
  const auto& w = spec.waypoints_m;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (w.empty())
    return pose;
  // The closed path of a looping walker returns to the first waypoint.
  std::vector<Eigen::Vector2d> path = w;
  if (spec.loop && w.size() > 1)
    path.push_back(w.front());
  double total = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i)
    total += (path[i] - path[i - 1]).norm();

  double s = std::max(0.0, (t_s - spec.start_time_s) * spec.speed_mps);
  const bool moving = total > 0.0 && (spec.loop || s < total);
  if (total > 0.0)
    s = spec.loop ? std::fmod(s, total) : std::min(s, total);

  Eigen::Vector2d position = path.front();
  Eigen::Vector2d heading = Eigen::Vector2d::UnitX();
  double walked = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector2d d = path[i] - path[i - 1];
    const double length = d.norm();
    if (length <= 0.0)
      continue;
    heading = d / length;
    if (walked + length >= s) {
      position = path[i - 1] + heading * (s - walked);
      break;
    }
    walked += length;
    position = path[i];
  }
  // Two bobs per stride, zero while standing.
  const double bob = moving ? spec.bob_amplitude_m * 0.5 *
                                  (1.0 - std::cos(4.0 * std::numbers::pi * s / spec.stride_m))
                            : 0.0;
  pose.translation() = Eigen::Vector3d(position.x(), position.y(), bob);
  pose.linear() = Eigen::AngleAxisd(std::atan2(heading.y(), heading.x()), Eigen::Vector3d::UnitZ())
                      .toRotationMatrix();
  return pose;
}

}  // namespace minav::world
