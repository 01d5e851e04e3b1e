#pragma once

#include <string>
#include <vector>

#include "engine/io/tum.hpp"
#include "engine/scenario/scenario.hpp"

namespace minav::engine {

/// How repeat positions are matched to the taught path.
struct DriftOptions {
  /// Each repeat position is projected onto the part of the taught path within this arc length
  /// of the arc matched at the previous position (forward: plus the distance moved since). The
  /// first position is projected onto the whole path. This keeps the match from jumping to a
  /// later (or earlier) part of a path that comes back near itself.
  double window_m = 1.0;
  /// ... unless the segments within window_m of the start are at most this much farther: a repeat
  /// starts at the beginning of a path that ends where it starts (whose last segment, extended
  /// past the end, can pass nearer the start than the first one).
  double start_preference_m = 0.1;
  /// "Reached the end": a repeat position whose matched arc length is within this distance of
  /// the taught length comes within this distance of the taught end point.
  double end_tolerance_m = 0.3;
};

/// The lateral drift at one repeat position.
struct DriftSample {
  double t_s = 0.0;          ///< Time of the repeat sample.
  double travelled_m = 0.0;  ///< Distance travelled along the repeat path so far.
  double along_m = 0.0;      ///< Matched arc length on the taught path.
  double lateral_m = 0.0;    ///< Signed lateral drift: positive = left of the taught path.
};

/// Statistics of the lateral drift over all repeat samples (uniform in time).
struct DriftStats {
  double max_m = 0.0;    ///< max |d|
  double rms_m = 0.0;    ///< sqrt(mean d^2)
  double mean_m = 0.0;   ///< mean d (signed: a bias to one side)
  double p95_m = 0.0;    ///< 95th percentile of |d| (linear interpolation between order statistics)
  double final_m = 0.0;  ///< d at the last sample (signed)
};

/// The score of a repeat against its taught path.
struct DriftResult {
  std::vector<DriftSample> samples;
  DriftStats stats;
  bool reached_end = false;
  /// Closest distance to the taught end point of the positions matched within end_tolerance_m of
  /// the taught length (infinity when none was).
  double end_distance_m = 0.0;
  double taught_length_m = 0.0;
  double max_along_m = 0.0;  ///< Largest matched arc length.
};

/// Scores repeat positions against the taught polyline (see DriftOptions for the matching).
/// Throws minav::InputError when the taught path has fewer than 2 distinct points.
[[nodiscard]] DriftResult score_lateral_drift(const std::vector<Point2>& taught,
                                              const std::vector<Point2>& repeat,
                                              const std::vector<double>& repeat_times_s,
                                              const DriftOptions& options = {});

/// The same on TUM trajectories (x, y of each pose; times from the repeat).
[[nodiscard]] DriftResult score_lateral_drift(const std::vector<StampedPose>& taught,
                                              const std::vector<StampedPose>& repeat,
                                              const DriftOptions& options = {});

/// The 95th percentile etc.: quantile q in [0, 1] of values, linear between order statistics
/// (numpy's default). Values need not be sorted; empty gives 0.
[[nodiscard]] double quantile(std::vector<double> values, double q);

/// Pass or fail of a run, with the reasons of a failure (one sentence each).
struct PassVerdict {
  bool passed = false;
  std::vector<std::string> failures;
};

/// Judges a run against its pass thresholds: drift max and RMS, end reached (when required),
/// collisions; a run without repeat samples fails.
[[nodiscard]] PassVerdict judge_run(const PassConfig& pass, const DriftResult& drift,
                                    int collisions);

}  // namespace minav::engine

namespace minav::engine {

/// The matching options a run uses: the end tolerance of its pass block.
[[nodiscard]] inline DriftOptions drift_options(const PassConfig& pass) {
  DriftOptions options;
  options.end_tolerance_m = pass.end_tolerance_m;
  return options;
}

}  // namespace minav::engine
