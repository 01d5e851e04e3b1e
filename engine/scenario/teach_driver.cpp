#include "engine/scenario/teach_driver.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace minav::engine {

PurePursuitParams PurePursuitParams::from(const TeachConfig& teach) {
  PurePursuitParams p;
  p.speed_mps = teach.speed_mps;
  p.corner_speed_mps = teach.corner_speed_mps;
  p.lookahead_m = teach.lookahead_m;
  p.min_lookahead_m = teach.min_lookahead_m;
  p.max_angular_speed_radps = teach.max_angular_speed_radps;
  p.max_accel_mps2 = teach.max_accel_mps2;
  p.goal_tolerance_m = teach.goal_tolerance_m;
  return p;
}

namespace {

double lookahead_for(const PurePursuitParams& p, double v) {
  return std::clamp(p.lookahead_m * v / p.speed_mps, p.min_lookahead_m, p.lookahead_m);
}

/// The highest speed allowed at the current progress by the corners ahead and by the end.
double speed_limit(const PurePursuitParams& p, const Polyline& path, double progress) {
  double limit = p.speed_mps;
  const int vertices = static_cast<int>(path.points().size());
  for (int i = 1; i + 1 < vertices; ++i) {
    const double turn = std::abs(path.turn_at_vertex(i));
    if (turn < 1e-6)
      continue;
    const double v_corner =
        std::min(p.speed_mps, p.corner_speed_mps * (std::numbers::pi / 2) / turn);
    const double l_corner = lookahead_for(p, v_corner);
    const double arc = path.arc_at_vertex(i);
    // Keep the corner speed from when the lookahead reaches the corner until the corner is one
    // lookahead behind (the turn is then done).
    if (progress < arc - l_corner) {
      const double d = arc - l_corner - progress;
      limit = std::min(limit, std::sqrt(v_corner * v_corner + 2.0 * p.max_accel_mps2 * d));
    } else if (progress <= arc + l_corner) {
      limit = std::min(limit, v_corner);
    }
  }
  const double to_end = path.length_m() - progress - p.goal_tolerance_m;
  const double v_end = std::sqrt(2.0 * p.max_accel_mps2 * std::max(0.0, to_end));
  return std::clamp(std::min(limit, v_end), p.creep_speed_mps, p.speed_mps);
}

}  // namespace

DriveCommand pure_pursuit_step(const PurePursuitParams& params, const Polyline& path,
                               PurePursuitState& state, const Pose2D& pose, double dt_s) {
  if (state.finished)
    return {};
  const Point2 here{pose.x_m, pose.y_m};
  // Match near the progress so far; never go back.
  const double window = params.lookahead_m + params.speed_mps * dt_s + 0.5;
  const Point2 heading{std::cos(pose.yaw_rad), std::sin(pose.yaw_rad)};
  const PolylineProjection proj =
      path.project(here, state.progress_m - window, state.progress_m + window, &heading);
  state.progress_m = std::max(state.progress_m, proj.arc_m);

  // The end point counts only once the progress is within the matching window of the end: a
  // path that returns to its start (a round trip, a circuit) is not finished at the start.
  const Point2 end = path.points().back();
  const double to_goal = std::hypot(end.x - pose.x_m, end.y - pose.y_m);
  const bool near_end = state.progress_m >= path.length_m() - window;
  if ((near_end && to_goal <= params.goal_tolerance_m) || state.progress_m >= path.length_m()) {
    state.finished = true;
    state.v_mps = 0.0;
    return {};
  }

  double v = std::min(speed_limit(params, path, state.progress_m),
                      state.v_mps + params.max_accel_mps2 * dt_s);
  v = std::max(v, std::min(params.creep_speed_mps, params.speed_mps));

  // Pure pursuit of the point one lookahead ahead (past the end on the last segment's line).
  const double lookahead = lookahead_for(params, v);
  const Point2 target = path.point_at(state.progress_m + lookahead);
  const double dx = target.x - pose.x_m;
  const double dy = target.y - pose.y_m;
  const double c = std::cos(pose.yaw_rad);
  const double s = std::sin(pose.yaw_rad);
  const double x_r = c * dx + s * dy;
  const double y_r = -s * dx + c * dy;
  // A target behind the robot (a turn of more than 90 degrees, e.g. a round trip's turnaround):
  // the pursuit arc would run away from the path (straight on for a target right behind), so
  // the robot stops and turns on the spot towards it, as a person with a joystick would.
  if (x_r <= 0.0) {
    state.v_mps = 0.0;
    return {0.0, std::copysign(params.max_angular_speed_radps, y_r)};
  }
  const double d2 = std::max(x_r * x_r + y_r * y_r, 1e-12);
  const double curvature = 2.0 * y_r / d2;

  double omega = v * curvature;
  if (std::abs(omega) > params.max_angular_speed_radps) {
    omega = std::copysign(params.max_angular_speed_radps, omega);
    v = params.max_angular_speed_radps / std::abs(curvature);
  }
  state.v_mps = v;
  return {v, omega};
}

}  // namespace minav::engine
