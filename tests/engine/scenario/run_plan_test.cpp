#include "engine/scenario/run_plan.hpp"

#include <gtest/gtest.h>

namespace {

using namespace minav::engine;

TEST(FrameClock, FramesAtTheCameraRateFromStepIndices) {
  const FrameClock clock(1.0 / 240.0, 15.0);  // 16 steps per frame
  std::vector<std::int64_t> frames;
  for (std::int64_t n = 0; n < 240; ++n) {
    if (clock.is_frame_step(n))
      frames.push_back(n);
  }
  ASSERT_EQ(frames.size(), 15u);
  for (std::size_t k = 0; k < frames.size(); ++k)
    EXPECT_EQ(frames[k], static_cast<std::int64_t>(16 * k));
  EXPECT_EQ(clock.frames_through(239), 15);
  EXPECT_EQ(clock.frames_through(240), 16);
  EXPECT_EQ(clock.steps_for(900.0), 216000);
}

TEST(FrameClock, RatesThatDoNotDivideThePhysicsRate) {
  const FrameClock clock(1.0 / 240.0, 7.0);
  std::int64_t count = 0;
  std::int64_t last = -1;
  for (std::int64_t n = 0; n < 240 * 10; ++n) {
    if (!clock.is_frame_step(n))
      continue;
    ++count;
    if (last >= 0) {
      EXPECT_TRUE(n - last == 34 || n - last == 35) << n - last;  // 240 / 7 = 34.3
    }
    last = n;
  }
  EXPECT_EQ(count, 70);
}

TEST(RunPaths, DefaultFolderAndFileNames) {
  Scenario s;
  s.name = "room";
  const RunPaths p = run_paths(s);
  EXPECT_EQ(p.dir, std::filesystem::path("runs/room"));
  EXPECT_EQ(p.metrics(), std::filesystem::path("runs/room/metrics.json"));
  EXPECT_EQ(run_paths(s, "/tmp/x").repeat_tum(), std::filesystem::path("/tmp/x/repeat.tum"));
  EXPECT_EQ(RunPaths::key_image_file(7), std::filesystem::path("keyimages/key_0007.png"));
}

TEST(ScoreRun, UsesThePassBlockOfTheScenario) {
  Scenario s;
  s.name = "line";
  s.seed = 9;
  s.pass.max_lateral_drift_m = 0.05;
  s.pass.rms_lateral_drift_m = 0.05;
  s.pass.end_tolerance_m = 0.1;
  std::vector<StampedPose> teach(2);
  teach[1].position_m = {2, 0, 0};
  std::vector<StampedPose> repeat(3);
  repeat[1].position_m = {1, 0.06, 0};
  repeat[2].position_m = {1.95, 0.0, 0};
  const RunScore score = score_run(s, teach, repeat, 0);
  EXPECT_TRUE(score.drift.reached_end);
  EXPECT_FALSE(score.verdict.passed);
  ASSERT_EQ(score.verdict.failures.size(), 1u);
  EXPECT_EQ(score.verdict.failures[0], "max lateral drift 0.060 m > 0.050 m");
  RunMetrics m;
  fill_metrics(m, s, score, 0);
  EXPECT_EQ(m.scenario, "line");
  EXPECT_EQ(m.seed, 9u);
  EXPECT_FALSE(m.passed);
  EXPECT_EQ(m.lateral_drift.max_m, score.drift.stats.max_m);
  EXPECT_EQ(m.thresholds, s.pass);
  s.pass.end_tolerance_m = 0.01;
  EXPECT_FALSE(score_run(s, teach, repeat, 0).drift.reached_end);
}

}  // namespace
