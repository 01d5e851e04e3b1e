#include "engine/scenario/drift.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "engine/scenario/polyline.hpp"

namespace {

using minav::engine::DriftOptions;
using minav::engine::DriftResult;
using minav::engine::Point2;
using minav::engine::Polyline;
using minav::engine::score_lateral_drift;

std::vector<double> times_of(std::size_t n) {
  std::vector<double> t;
  for (std::size_t i = 0; i < n; ++i)
    t.push_back(0.5 * static_cast<double>(i));
  return t;
}

DriftResult score(const std::vector<Point2>& taught, const std::vector<Point2>& repeat,
                  const DriftOptions& options = {}) {
  return score_lateral_drift(taught, repeat, times_of(repeat.size()), options);
}

TEST(Quantile, InterpolatesBetweenOrderStatistics) {
  EXPECT_DOUBLE_EQ(minav::engine::quantile({5, 1, 4, 2, 3}, 0.95), 4.8);
  EXPECT_DOUBLE_EQ(minav::engine::quantile({5, 1, 4, 2, 3}, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(minav::engine::quantile({3}, 0.95), 3.0);
  EXPECT_DOUBLE_EQ(minav::engine::quantile({}, 0.95), 0.0);
}

TEST(LateralDrift, ConstantOffsetLeftIsPositive) {
  const DriftResult r = score({{0, 0}, {10, 0}}, {{0, 0.05}, {2, 0.05}, {4, 0.05}});
  ASSERT_EQ(r.samples.size(), 3u);
  for (const auto& s : r.samples)
    EXPECT_DOUBLE_EQ(s.lateral_m, 0.05);
  EXPECT_DOUBLE_EQ(r.stats.max_m, 0.05);
  EXPECT_DOUBLE_EQ(r.stats.rms_m, 0.05);
  EXPECT_DOUBLE_EQ(r.stats.mean_m, 0.05);
  EXPECT_DOUBLE_EQ(r.stats.p95_m, 0.05);
  EXPECT_DOUBLE_EQ(r.stats.final_m, 0.05);
  EXPECT_DOUBLE_EQ(r.samples[2].along_m, 4.0);
  EXPECT_DOUBLE_EQ(r.samples[2].travelled_m, 4.0);
  EXPECT_DOUBLE_EQ(r.samples[2].t_s, 1.0);
  EXPECT_FALSE(r.reached_end);
}

TEST(LateralDrift, StatisticsOfKnownOffsets) {
  // Taught along -y (heading -90 deg): left of it is +x.
  const DriftResult r =
      score({{0, 0}, {0, -10}}, {{0.1, 0}, {-0.2, -1}, {0.0, -2}, {0.3, -3}, {-0.1, -4}});
  EXPECT_NEAR(r.samples[0].lateral_m, 0.1, 1e-15);
  EXPECT_NEAR(r.samples[1].lateral_m, -0.2, 1e-15);
  EXPECT_NEAR(r.stats.max_m, 0.3, 1e-15);
  EXPECT_NEAR(r.stats.mean_m, 0.02, 1e-15);
  EXPECT_NEAR(r.stats.rms_m, std::sqrt(0.03), 1e-15);
  EXPECT_NEAR(r.stats.p95_m, 0.28, 1e-15);
  EXPECT_NEAR(r.stats.final_m, -0.1, 1e-15);
}

TEST(LateralDrift, CornerSignsAndDistances) {
  // A left turn at (5, 0). Outside the corner is the right side; inside is the left side.
  const DriftResult outside = score({{0, 0}, {5, 0}, {5, 5}}, {{4.0, 0.0}, {5.1, -0.1}});
  EXPECT_NEAR(outside.samples[1].lateral_m, -std::sqrt(0.02), 1e-12);
  EXPECT_NEAR(outside.samples[1].along_m, 5.0, 1e-12);
  const DriftResult inside = score({{0, 0}, {5, 0}, {5, 5}}, {{4.0, 0.0}, {4.9, 0.1}, {4.95, 1.0}});
  EXPECT_NEAR(inside.samples[1].lateral_m, 0.1, 1e-12);
  EXPECT_NEAR(inside.samples[2].lateral_m, 0.05, 1e-12);
  EXPECT_NEAR(inside.samples[2].along_m, 6.0, 1e-12);
}

TEST(LateralDrift, MatchingByArcLengthDoesNotJumpToAPathComingBack) {
  // A hairpin: out along y = 0, back along y = 0.4. The repeat drifts to y = 0.3 on the way
  // out, nearer the way back (0.1) than the way out (0.3): it must still be scored on the way out.
  const std::vector<Point2> taught{{0, 0}, {4, 0}, {4, 0.4}, {0, 0.4}};
  std::vector<Point2> repeat;
  for (int i = 0; i <= 20; ++i)
    repeat.push_back({0.1 * i, 0.05});
  repeat.push_back({2.05, 0.3});
  const DriftResult r = score(taught, repeat);
  EXPECT_NEAR(r.samples.back().lateral_m, 0.3, 1e-12);
  EXPECT_NEAR(r.samples.back().along_m, 2.05, 1e-12);
  // The same point alone is matched over the whole path: the way back is nearer.
  const DriftResult alone = score(taught, {{2.05, 0.3}});
  EXPECT_NEAR(alone.samples[0].lateral_m, 0.1, 1e-12);
  EXPECT_NEAR(alone.samples[0].along_m, 4.0 + 0.4 + 1.95, 1e-12);
}

TEST(LateralDrift, APathEndingWhereItStartsIsScoredFromItsStart) {
  // A closed circuit whose last segment comes in at a slant: extended past the end it passes
  // 2.6 cm from a repeat start 5 cm right of the taught start. The repeat is still matched from
  // the start of the path.
  const std::vector<Point2> taught{{0, 0}, {3, 0}, {3, 3}, {-0.5, 3}, {-0.5, 0.2}, {-0.05, 0}};
  std::vector<Point2> repeat;
  for (int i = 0; i <= 20; ++i)
    repeat.push_back({0.1 * i, -0.05});
  const DriftResult r = score(taught, repeat);
  EXPECT_NEAR(r.samples.front().along_m, 0.0, 1e-12);
  for (const auto& sample : r.samples)
    EXPECT_NEAR(sample.lateral_m, -0.05, 1e-12);
  EXPECT_FALSE(r.reached_end);
  // Without the preference the first position is matched past the end.
  DriftOptions off;
  off.start_preference_m = 0.0;
  const DriftResult wrong = score_lateral_drift(taught, repeat, times_of(repeat.size()), off);
  EXPECT_GT(wrong.samples.front().along_m, Polyline(taught).length_m());
}

TEST(LateralDrift, PastTheEndIsLateralToTheExtendedLastSegment) {
  const DriftResult r = score({{0, 0}, {10, 0}}, {{9.0, 0.0}, {10.2, -0.03}});
  EXPECT_NEAR(r.samples[1].lateral_m, -0.03, 1e-15);
  EXPECT_NEAR(r.samples[1].along_m, 10.2, 1e-12);
  EXPECT_TRUE(r.reached_end);
  EXPECT_NEAR(r.end_distance_m, std::hypot(0.2, 0.03), 1e-12);
}

TEST(LateralDrift, EndReachedOnlyNearTheEndOfTheArc) {
  // A loop that ends near its start: standing at the start is not reaching the end.
  const std::vector<Point2> loop{{0, 0}, {3, 0}, {3, 3}, {0, 3}, {0, 0.2}};
  EXPECT_FALSE(score(loop, {{0, 0}, {0.01, 0}}).reached_end);
  DriftOptions tight;
  tight.end_tolerance_m = 0.05;
  EXPECT_FALSE(score({{0, 0}, {10, 0}},
                     {{0, 0},
                      {1, 0},
                      {2, 0},
                      {3, 0},
                      {4, 0},
                      {5, 0},
                      {6, 0},
                      {7, 0},
                      {8, 0},
                      {9, 0},
                      {9.9, 0}},
                     tight)
                   .reached_end);
}

TEST(LateralDrift, TumOverloadUsesPositionsAndTimes) {
  std::vector<minav::engine::StampedPose> taught(2);
  taught[1].position_m = {4, 0, 0};
  std::vector<minav::engine::StampedPose> repeat(2);
  repeat[0].t_s = 3.5;
  repeat[0].position_m = {1, -0.02, 0};
  repeat[1].t_s = 4.0;
  repeat[1].position_m = {2, 0.04, 0};
  const DriftResult r = score_lateral_drift(taught, repeat);
  EXPECT_EQ(r.samples[0].t_s, 3.5);
  EXPECT_NEAR(r.samples[1].lateral_m, 0.04, 1e-15);
  EXPECT_NEAR(r.stats.max_m, 0.04, 1e-15);
}

TEST(LateralDrift, DegeneratePathIsAnInputError) {
  EXPECT_THROW((void)score({{1, 1}, {1, 1}}, {{0, 0}}), minav::InputError);
}

TEST(JudgeRun, ReportsEveryFailedThreshold) {
  minav::engine::PassConfig pass;
  pass.max_lateral_drift_m = 0.07;
  pass.rms_lateral_drift_m = 0.05;
  const DriftResult good = score({{0, 0}, {2, 0}}, {{0, 0.01}, {1, 0.02}, {2, 0.0}});
  EXPECT_TRUE(judge_run(pass, good, 0).passed);
  EXPECT_TRUE(judge_run(pass, good, 0).failures.empty());

  const DriftResult bad = score({{0, 0}, {4, 0}}, {{0, 0.06}, {1, 0.08}, {2, 0.06}});
  const auto verdict = judge_run(pass, bad, 2);
  EXPECT_FALSE(verdict.passed);
  ASSERT_EQ(verdict.failures.size(), 4u);
  EXPECT_EQ(verdict.failures[0], "max lateral drift 0.080 m > 0.070 m");
  EXPECT_EQ(verdict.failures[1], "rms lateral drift 0.067 m > 0.050 m");
  EXPECT_EQ(verdict.failures[2],
            "end not reached (the repeat never got near the end of the taught path)");
  EXPECT_EQ(verdict.failures[3], "2 collisions (0 allowed)");

  pass.reach_end = false;
  pass.max_lateral_drift_m = 0.1;
  pass.rms_lateral_drift_m = 0.1;
  pass.max_collisions = 2;
  EXPECT_TRUE(judge_run(pass, bad, 2).passed);
  EXPECT_FALSE(judge_run(pass, DriftResult{}, 0).passed);  // no samples
}

}  // namespace
