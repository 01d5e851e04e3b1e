#include "engine/scenario/scenario.hpp"

#include <cmath>
#include <numbers>

namespace minav::engine {

const char* to_string(LightType type) {
  switch (type) {
    case LightType::kPoint:
      return "point";
    case LightType::kSpot:
      return "spot";
  }
  return "point";
}

Pose2Config teach_start_pose(const TeachConfig& teach) {
  Pose2Config pose;
  if (teach.waypoints.empty())
    return pose;
  pose.x = teach.waypoints[0].x;
  pose.y = teach.waypoints[0].y;
  if (teach.waypoints.size() >= 2) {
    const double dx = teach.waypoints[1].x - teach.waypoints[0].x;
    const double dy = teach.waypoints[1].y - teach.waypoints[0].y;
    pose.yaw_deg = std::atan2(dy, dx) * 180.0 / std::numbers::pi;
  }
  return pose;
}

}  // namespace minav::engine
