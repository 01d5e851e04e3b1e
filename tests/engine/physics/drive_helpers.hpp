#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "engine/physics/physics_world.hpp"

namespace minav::engine::testing {

/// One segment of a drive: a constant command held for a duration.
struct Segment {
  double v_mps = 0.0;
  double omega_radps = 0.0;
  double duration_s = 0.0;
};

/// Runs a fresh world with the robot spawned at the origin and returns the state after every
/// step, with the initial state first.
inline std::vector<RobotState> drive(const std::vector<Segment>& segments,
                                     const PioneerParams& params = {}, std::uint64_t seed = 1) {
  std::mt19937_64 rng(seed);
  PhysicsWorld world(params, rng);
  world.spawn_robot(0.0, 0.0, 0.0);
  std::vector<RobotState> states{world.robot_state()};
  for (const Segment& segment : segments) {
    world.set_command(segment.v_mps, segment.omega_radps);
    const auto steps = std::lround(segment.duration_s / params.time_step_s);
    for (long i = 0; i < steps; ++i) {
      world.step();
      states.push_back(world.robot_state());
    }
  }
  return states;
}

/// Index of the first state at or after time t.
inline std::size_t index_at(const std::vector<RobotState>& states, double t_s) {
  std::size_t i = 0;
  while (i + 1 < states.size() && states[i].t_s < t_s - 1e-9)
    ++i;
  return i;
}

/// Tilt of the base frame: the angle between its z axis and the world's z axis.
inline double tilt_rad(const RobotState& s) {
  const Eigen::Vector3d z = s.ground_truth.orientation * Eigen::Vector3d::UnitZ();
  return std::acos(std::clamp(z.z(), -1.0, 1.0));
}

/// Largest tilt over a drive.
inline double max_tilt_rad(const std::vector<RobotState>& states) {
  double tilt = 0.0;
  for (const RobotState& s : states)
    tilt = std::max(tilt, tilt_rad(s));
  return tilt;
}

/// Heading unwrapped along the drive (ground truth).
inline std::vector<double> unwrapped_yaw(const std::vector<RobotState>& states) {
  std::vector<double> yaw;
  yaw.reserve(states.size());
  double previous = 0.0;
  double total = 0.0;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const double y = states[i].ground_truth_2d.yaw_rad;
    if (i == 0) {
      total = y;
    } else {
      total += std::remainder(y - previous, 2.0 * std::numbers::pi);
    }
    previous = y;
    yaw.push_back(total);
  }
  return yaw;
}

}  // namespace minav::engine::testing
