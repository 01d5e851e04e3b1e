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

const char* to_string(NavigationPreset preset) {
  return preset == NavigationPreset::kPaper ? "paper" : "none";
}

NavigationConfig paper_navigation() {
  NavigationConfig paper;
  paper.bins = 8;
  paper.levels = 3;
  paper.epsilon = 0.15;
  paper.lambda = 1.0;
  paper.h1 = 0.7;
  paper.h2 = 0.3;
  paper.switch_iterations = 4;
  paper.odometry = false;
  return paper;
}

const char* to_string(ExposureMode mode) {
  return mode == ExposureMode::kFixed ? "fixed" : "auto";
}

const char* to_string(WorldUpAxis axis) {
  return axis == WorldUpAxis::kZ ? "z" : "y";
}

const char* to_string(FaultType type) {
  switch (type) {
    case FaultType::kBlackout:
      return "blackout";
    case FaultType::kFrameDrop:
      return "frame_drop";
    case FaultType::kOcclusion:
      return "occlusion";
    case FaultType::kLightsOff:
      return "lights_off";
    case FaultType::kKidnap:
      return "kidnap";
    case FaultType::kSlip:
      return "slip";
    case FaultType::kWheelTorque:
      return "wheel_torque";
  }
  return "blackout";
}

const char* to_string(WheelSide wheel) {
  return wheel == WheelSide::kRight ? "right" : "left";
}

std::string SourceNotes::at(std::string path) const {
  while (true) {
    const auto it = where.find(path);
    if (it != where.end())
      return it->second;
    const auto dot = path.rfind('.');
    if (dot == std::string::npos)
      return file;
    path.resize(dot);
  }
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

Pose2Config repeat_start_pose(const RepeatConfig& repeat) {
  const double yaw = repeat.start.yaw_deg * std::numbers::pi / 180.0;
  const StartOffsetConfig& o = repeat.start_offset;
  Pose2Config pose = repeat.start;
  pose.x += o.forward_m * std::cos(yaw) - o.lateral_m * std::sin(yaw);
  pose.y += o.forward_m * std::sin(yaw) + o.lateral_m * std::cos(yaw);
  pose.yaw_deg += o.yaw_deg;
  return pose;
}

}  // namespace minav::engine
