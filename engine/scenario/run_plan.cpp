#include "engine/scenario/run_plan.hpp"

#include <cassert>
#include <cmath>
#include <cstdio>

namespace minav::engine {

FrameClock::FrameClock(double dt_s, double rate_hz) : dt_s_(dt_s), rate_hz_(rate_hz) {
  assert(dt_s > 0.0 && rate_hz > 0.0);
}

std::int64_t FrameClock::frames_through(std::int64_t step) const {
  if (step < 0)
    return 0;
  // Frames k with k / rate <= step * dt, i.e. k <= step * dt * rate (with a tolerance).
  return static_cast<std::int64_t>(
             std::floor(static_cast<double>(step) * dt_s_ * rate_hz_ + 1e-9)) +
         1;
}

bool FrameClock::is_frame_step(std::int64_t step) const {
  return frames_through(step) > frames_through(step - 1);
}

std::int64_t FrameClock::steps_for(double time_s) const {
  return static_cast<std::int64_t>(std::ceil(time_s / dt_s_ - 1e-9));
}

std::filesystem::path RunPaths::key_image_file(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "key_%04d.png", index);
  return std::filesystem::path("keyimages") / name;
}

RunPaths run_paths(const Scenario& scenario, const std::filesystem::path& out) {
  return RunPaths{out.empty() ? std::filesystem::path("runs") / scenario.name : out};
}

RunScore score_run(const Scenario& scenario, const std::vector<StampedPose>& teach,
                   const std::vector<StampedPose>& repeat, int collisions) {
  RunScore score;
  score.drift = score_lateral_drift(teach, repeat, drift_options(scenario.pass));
  score.verdict = judge_run(scenario.pass, score.drift, collisions);
  return score;
}

void fill_metrics(RunMetrics& metrics, const Scenario& scenario, const RunScore& score,
                  int collisions) {
  metrics.scenario = scenario.name;
  metrics.seed = scenario.seed;
  metrics.passed = score.verdict.passed;
  metrics.failures = score.verdict.failures;
  metrics.reached_end = score.drift.reached_end;
  metrics.lateral_drift = score.drift.stats;
  metrics.collisions = collisions;
  metrics.thresholds = scenario.pass;
}

}  // namespace minav::engine
