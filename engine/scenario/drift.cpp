#include "engine/scenario/drift.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/error.hpp"
#include "engine/scenario/polyline.hpp"

namespace minav::engine {
namespace {

std::string metres(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f m", v);
  return buffer;
}

}  // namespace

double quantile(std::vector<double> values, double q) {
  if (values.empty())
    return 0.0;
  std::sort(values.begin(), values.end());
  const double rank = std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  const double frac = rank - static_cast<double>(lo);
  return values[lo] + frac * (values[hi] - values[lo]);
}

DriftResult score_lateral_drift(const std::vector<Point2>& taught,
                                const std::vector<Point2>& repeat,
                                const std::vector<double>& repeat_times_s,
                                const DriftOptions& options) {
  const Polyline path(taught);
  DriftResult result;
  result.taught_length_m = path.length_m();
  if (repeat.empty())
    return result;

  double matched = 0.0;
  double travelled = 0.0;
  result.max_along_m = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < repeat.size(); ++k) {
    PolylineProjection p;
    if (k == 0) {
      p = path.project(repeat[k]);
      const PolylineProjection at_start =
          path.project(repeat[k], -std::numeric_limits<double>::infinity(), options.window_m);
      if (std::abs(at_start.lateral_m) <= std::abs(p.lateral_m) + options.start_preference_m)
        p = at_start;
    } else {
      const double step = std::hypot(repeat[k].x - repeat[k - 1].x, repeat[k].y - repeat[k - 1].y);
      travelled += step;
      p = path.project(repeat[k], matched - options.window_m, matched + options.window_m + step);
    }
    matched = p.arc_m;
    result.max_along_m = std::max(result.max_along_m, matched);
    DriftSample s;
    s.t_s = k < repeat_times_s.size() ? repeat_times_s[k] : static_cast<double>(k);
    s.travelled_m = travelled;
    s.along_m = matched;
    s.lateral_m = p.lateral_m;
    result.samples.push_back(s);
  }

  std::vector<double> magnitudes;
  double sum = 0.0;
  double sum_sq = 0.0;
  for (const DriftSample& s : result.samples) {
    magnitudes.push_back(std::abs(s.lateral_m));
    sum += s.lateral_m;
    sum_sq += s.lateral_m * s.lateral_m;
  }
  const auto n = static_cast<double>(result.samples.size());
  result.stats.max_m = *std::max_element(magnitudes.begin(), magnitudes.end());
  result.stats.rms_m = std::sqrt(sum_sq / n);
  result.stats.mean_m = sum / n;
  result.stats.p95_m = quantile(magnitudes, 0.95);
  result.stats.final_m = result.samples.back().lateral_m;

  // Reached: some sample matched within the tolerance of the taught length came within the
  // tolerance of the end point (an overshoot still counts; a path ending near its start does
  // not count at the start).
  const Point2 end = path.points().back();
  result.end_distance_m = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < repeat.size(); ++k) {
    if (result.samples[k].along_m < path.length_m() - options.end_tolerance_m)
      continue;
    result.end_distance_m =
        std::min(result.end_distance_m, std::hypot(repeat[k].x - end.x, repeat[k].y - end.y));
  }
  result.reached_end = result.end_distance_m <= options.end_tolerance_m;
  return result;
}

DriftResult score_lateral_drift(const std::vector<StampedPose>& taught,
                                const std::vector<StampedPose>& repeat,
                                const DriftOptions& options) {
  std::vector<Point2> taught_xy;
  std::vector<Point2> repeat_xy;
  std::vector<double> times;
  for (const StampedPose& p : taught)
    taught_xy.push_back({p.position_m.x(), p.position_m.y()});
  for (const StampedPose& p : repeat) {
    repeat_xy.push_back({p.position_m.x(), p.position_m.y()});
    times.push_back(p.t_s);
  }
  return score_lateral_drift(taught_xy, repeat_xy, times, options);
}

PassVerdict judge_run(const PassConfig& pass, const DriftResult& drift, int collisions) {
  PassVerdict verdict;
  auto& f = verdict.failures;
  if (drift.samples.empty())
    f.emplace_back("no repeat samples");
  if (drift.stats.max_m > pass.max_lateral_drift_m) {
    f.push_back("max lateral drift " + metres(drift.stats.max_m) + " > " +
                metres(pass.max_lateral_drift_m));
  }
  if (drift.stats.rms_m > pass.rms_lateral_drift_m) {
    f.push_back("rms lateral drift " + metres(drift.stats.rms_m) + " > " +
                metres(pass.rms_lateral_drift_m));
  }
  if (pass.reach_end && !drift.reached_end) {
    f.push_back(std::isfinite(drift.end_distance_m)
                    ? "end not reached (closest " + metres(drift.end_distance_m) +
                          " from the taught end, tolerance " + metres(pass.end_tolerance_m) + ")"
                    : "end not reached (the repeat never got near the end of the taught path)");
  }
  if (collisions > pass.max_collisions) {
    f.push_back(std::to_string(collisions) + " collisions (" + std::to_string(pass.max_collisions) +
                " allowed)");
  }
  verdict.passed = f.empty();
  return verdict;
}

}  // namespace minav::engine
