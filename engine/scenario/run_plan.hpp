#pragma once

// What a run needs from a scenario that depends on no simulator part: when camera frames are
// taken, where the outputs go, and how a finished run is scored.

#include <cstdint>
#include <filesystem>
#include <vector>

#include "engine/io/tum.hpp"
#include "engine/scenario/drift.hpp"
#include "engine/scenario/run_outputs.hpp"
#include "engine/scenario/scenario.hpp"

namespace minav::engine {

/// Which fixed physics steps take a camera frame, from the step index alone (no accumulated
/// floating-point time, so two runs agree bit for bit). Frame k (k = 0, 1, ...) is taken at the
/// first step n >= 0 with n * dt_s >= k / rate_hz (within 1e-9 of a frame period, so a rate that
/// divides the physics rate gives evenly spaced frames).
class FrameClock {
 public:
  /// Requires dt_s > 0 and rate_hz > 0 (asserted: the scenario loader checks both).
  FrameClock(double dt_s, double rate_hz);
  /// Whether step n takes a frame (step 0 always does).
  [[nodiscard]] bool is_frame_step(std::int64_t step) const;
  /// Number of frames taken in steps 0..step.
  [[nodiscard]] std::int64_t frames_through(std::int64_t step) const;
  /// Number of steps that cover time_s (ceil(time_s / dt_s)): the step budget of a timeout.
  [[nodiscard]] std::int64_t steps_for(double time_s) const;
  [[nodiscard]] double dt_s() const { return dt_s_; }

 private:
  double dt_s_;
  double rate_hz_;
};

/// The files of a run folder (`--out DIR`, default runs/<name>/).
struct RunPaths {
  std::filesystem::path dir;
  [[nodiscard]] std::filesystem::path metrics() const { return dir / "metrics.json"; }
  [[nodiscard]] std::filesystem::path resolved_scenario() const {
    return dir / "scenario.resolved.yaml";
  }
  [[nodiscard]] std::filesystem::path teach_tum() const { return dir / "teach.tum"; }
  [[nodiscard]] std::filesystem::path repeat_tum() const { return dir / "repeat.tum"; }
  [[nodiscard]] std::filesystem::path repeat_odom_tum() const { return dir / "repeat_odom.tum"; }
  [[nodiscard]] std::filesystem::path events() const { return dir / "events.csv"; }
  [[nodiscard]] std::filesystem::path keyimages_csv() const { return dir / "keyimages.csv"; }
  [[nodiscard]] std::filesystem::path keyimages_dir() const { return dir / "keyimages"; }
  [[nodiscard]] std::filesystem::path localization() const { return dir / "localization.csv"; }
  [[nodiscard]] std::filesystem::path navigation() const { return dir / "navigation.csv"; }
  [[nodiscard]] std::filesystem::path walkers() const { return dir / "walkers.csv"; }
  [[nodiscard]] std::filesystem::path drift() const { return dir / "drift.csv"; }
  /// keyimages/key_0007.png for key image 7 (relative to the run folder, as in keyimages.csv; the
  /// names the map folder of navigation/memory uses).
  [[nodiscard]] static std::filesystem::path key_image_file(int index);
};

/// The run folder of a scenario: `out` when given, else runs/<name>.
[[nodiscard]] RunPaths run_paths(const Scenario& scenario, const std::filesystem::path& out = {});

/// The score of a finished run: drift against the taught ground truth and the verdict.
struct RunScore {
  DriftResult drift;
  PassVerdict verdict;
};

/// Scores a repeat against its teach (ground-truth TUM trajectories) with the scenario's pass
/// block. Throws minav::InputError when the teach trajectory has fewer than 2 distinct points.
[[nodiscard]] RunScore score_run(const Scenario& scenario, const std::vector<StampedPose>& teach,
                                 const std::vector<StampedPose>& repeat, int collisions);

/// Fills the fields of metrics.json that come from the scenario and the score (scenario, seed,
/// passed, failures, reached_end, lateral_drift, collisions, thresholds); the runner fills the
/// counts, timings, end_reason and lost_frames.
void fill_metrics(RunMetrics& metrics, const Scenario& scenario, const RunScore& score,
                  int collisions);

}  // namespace minav::engine
