// The whole navigator in a closed loop with the real MI: a robot moving through views cut from a
// photograph along a taught path with a 60 degree turn.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "navigation/navigator.hpp"
#include "tests/navigation/panorama_map.hpp"

namespace minav::navigation {
namespace {

using testing::PanoramaPath;
using testing::PanoramaViews;

constexpr double kDeg = PanoramaPath::kDeg;
// The teach run moved one frame per 0.016 m (0.08 m/s at 5 Hz).
constexpr double kFramesPerMetre = 1.0 / 0.016;
constexpr double kDt_s = 0.2;

struct Outcome {
  NavigationCommand last;
  double p = 0.0;
  double heading_error_rad = 0.0;
  double max_error_rad = 0.0;
  int lost_frames = 0;
  int switches = 0;
};

// The navigator's parameters for these views: consecutive key images of the turn are 1-2 degrees
// apart and M̂I(I_a, I_N) falls as the lagging robot passes it without first rising 10 %, so
// the rise guard of the passed-maximum rule is off (with it the robot drives past the turn).
NavigatorParameters panorama_parameters() {
  NavigatorParameters p;
  p.switching.passed_min_rise_fraction = 0.0;
  return p;
}

Outcome drive(const PanoramaViews& views, const KeyImageMap& map, double start_p,
              double start_offset_rad,
              const NavigatorParameters& parameters = panorama_parameters(),
              const std::vector<std::shared_ptr<const PreparedKeyImage>>& prepared = {}) {
  const PanoramaPath path;
  Navigator navigator(map, parameters, prepared);
  Outcome o;
  o.p = start_p;
  double heading = PanoramaPath::heading_rad(start_p) + start_offset_rad;
  for (int step = 0; step < 400; ++step) {
    const double offset = heading - PanoramaPath::heading_rad(o.p);
    o.last = navigator.step(testing::path_view(views, path, o.p, offset), step * kDt_s);
    if (o.last.state == NavigatorState::kFinished)
      break;
    if (o.last.state == NavigatorState::kLost)
      ++o.lost_frames;
    if (o.last.switched)
      ++o.switches;
    if (step > 15)
      o.max_error_rad = std::max(o.max_error_rad, std::abs(offset));
    o.p += o.last.v_mps * kDt_s * kFramesPerMetre;
    heading += o.last.omega_radps * kDt_s;
  }
  o.heading_error_rad = heading - PanoramaPath::heading_rad(o.p);
  return o;
}

TEST(PanoramaNavigator, FollowsTheTurnAndStopsAtTheEnd) {
  const PanoramaViews views;
  const KeyImageMap map = testing::map_panorama_path(views);
  for (double offset_deg : {3.0, -3.0}) {
    const Outcome o = drive(views, map, 1.0, offset_deg * kDeg);
    std::printf(
        "start %+.0f deg: state %s at frame %.1f of %d, heading error %.2f deg (max %.2f), "
        "%d switches over %zu key images, %d lost frames\n",
        offset_deg, to_string(o.last.state), o.p, PanoramaPath::kFrames - 1,
        o.heading_error_rad / kDeg, o.max_error_rad / kDeg, o.switches, map.key_images.size(),
        o.lost_frames);
    EXPECT_EQ(o.last.state, NavigatorState::kFinished);
    EXPECT_EQ(o.last.next, static_cast<int>(map.key_images.size()) - 1);
    EXPECT_NEAR(o.p, PanoramaPath::kFrames - 1, 4.0);
    EXPECT_LT(std::abs(o.heading_error_rad), 2.0 * kDeg);
    EXPECT_LT(o.max_error_rad, 12.0 * kDeg);  // the lag of λ = 1 at 5 Hz in a 5 deg/s turn
    EXPECT_EQ(o.lost_frames, 0);
  }
}

TEST(PanoramaNavigator, KeyImagesPreparedByTheMappingGiveTheSameRun) {
  const PanoramaViews views;
  std::vector<std::shared_ptr<const PreparedKeyImage>> prepared;
  const KeyImageMap map = testing::map_panorama_path(views, {}, nullptr, &prepared);
  ASSERT_EQ(prepared.size(), map.key_images.size());
  const Outcome own = drive(views, map, 1.0, 3.0 * kDeg);
  const Outcome shared = drive(views, map, 1.0, 3.0 * kDeg, panorama_parameters(), prepared);
  EXPECT_EQ(shared.p, own.p);
  EXPECT_EQ(shared.heading_error_rad, own.heading_error_rad);
  EXPECT_EQ(shared.switches, own.switches);
  EXPECT_EQ(shared.last.state, NavigatorState::kFinished);

  // Key images prepared for other options are prepared again, not used.
  MiComparatorOptions other;
  other.bins = 16;
  MiComparator sixteen(views.camera(), other);
  std::vector<std::shared_ptr<const PreparedKeyImage>> mismatched;
  for (const KeyImage& key : map.key_images)
    mismatched.push_back(sixteen.prepare(key.image));
  const Outcome again = drive(views, map, 1.0, 3.0 * kDeg, panorama_parameters(), mismatched);
  EXPECT_EQ(again.p, own.p);
  EXPECT_EQ(again.heading_error_rad, own.heading_error_rad);
  MiComparator eight(views.camera());
  EXPECT_FALSE(eight.accepts(*mismatched.front()));
  EXPECT_TRUE(eight.accepts(*prepared.front()));
  EXPECT_THROW(eight.add_reference(mismatched.front()), std::invalid_argument);
  // One per key image, or none.
  prepared.pop_back();
  EXPECT_THROW(Navigator(map, panorama_parameters(), prepared), std::invalid_argument);
}

TEST(PanoramaNavigator, WithoutThePassedCriterionTheRobotDrivesPastTheTurn) {
  // The paper's two switching criteria alone: lagging in the turn, the robot keeps matching I_N's
  // heading better than I_NN's, the MI order never flips, and it leaves the path.
  const PanoramaViews views;
  const KeyImageMap map = testing::map_panorama_path(views);
  NavigatorParameters paper = panorama_parameters();
  paper.switching.passed_mi_drop_fraction = 0.0;
  const Outcome o = drive(views, map, 1.0, 3.0 * kDeg, paper);
  std::printf("paper's criteria only: state %s at frame %.1f, heading error %.2f deg\n",
              to_string(o.last.state), o.p, o.heading_error_rad / kDeg);
  // It does not stop at the end of the path (it may stop elsewhere once the last key image is
  // out of sight).
  EXPECT_GT(std::abs(o.p - (PanoramaPath::kFrames - 1)), 10.0);
  EXPECT_GT(std::abs(o.heading_error_rad), 20.0 * kDeg);
}

}  // namespace
}  // namespace minav::navigation
