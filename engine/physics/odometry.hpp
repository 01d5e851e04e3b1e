#pragma once

#include <cstdint>

#include "engine/physics/drive_model.hpp"

namespace minav::engine {

/// A planar pose of the base frame in the world: position on the floor and heading about z.
struct Pose2D {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

/// An incremental wheel encoder: it accumulates the measured rotation of its wheel and reports
/// whole ticks, like a quadrature counter. The wheel starts half a tick from an edge (count =
/// floor(angle / tick + 1/2)), so that a parked wheel's micro-motion does not toggle the count.
class WheelEncoder {
 public:
  /// Adds one step's rotation as measured (true rotation times any noise factor).
  void add_rotation(double measured_rotation_rad) { measured_angle_rad_ += measured_rotation_rad; }

  /// The tick count of `ticks_per_rev` ticks per revolution.
  [[nodiscard]] std::int64_t ticks(int ticks_per_rev) const;

 private:
  double measured_angle_rad_ = 0.0;
};

/// Dead reckoning from the two encoders' tick counts, with the nominal wheel radius and track
/// of the parameters. Each update integrates the tick increments since the previous update along
/// an arc approximated at its mid heading: ds = (dR + dL) / 2, dyaw = (dR - dL) / track,
/// x += ds cos(yaw + dyaw / 2), y += ds sin(yaw + dyaw / 2). Because tick counts are cumulative,
/// quantization error does not accumulate in distance or heading.
class DeadReckoning {
 public:
  /// Starts at `start` with the given tick counts as the reference.
  void reset(const Pose2D& start, std::int64_t ticks_left, std::int64_t ticks_right);

  /// Integrates the motion since the last update.
  void update(const PioneerParams& params, std::int64_t ticks_left, std::int64_t ticks_right);

  [[nodiscard]] const Pose2D& pose() const { return pose_; }

 private:
  Pose2D pose_{};
  std::int64_t last_left_ = 0;
  std::int64_t last_right_ = 0;
};

}  // namespace minav::engine
