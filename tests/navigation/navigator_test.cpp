#include "navigation/navigator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "core/error.hpp"
#include "navigation/memory/key_image_selection.hpp"
#include "tests/navigation/fake_comparator.hpp"
#include "tests/navigation/turn_path.hpp"

namespace minav::navigation {
namespace {

using testing::FakeComparator;
using testing::FakeView;

using testing::kDeg;
using testing::kPathLength_m;
using testing::path_heading;
using testing::Rig;

// Maps the path with the mapping rule itself, then hands the same fake to a navigator.
Rig make_navigator(const NavigatorParameters& parameters = {}) {
  auto fake = std::make_unique<FakeComparator>();
  KeyImageSelector selector(MappingParameters{}, FakeComparator::camera(), *fake);
  for (double s = 0.0; s <= kPathLength_m + 1e-9; s += 0.02) {
    selector.add_frame(fake->image_of({s, path_heading(s)}));
  }
  const KeyImageMap map = selector.finish();
  Rig setup;
  setup.fake = fake.get();
  setup.key_count = map.key_images.size();
  setup.navigator =
      std::make_unique<Navigator>(std::move(fake), FakeComparator::camera(), parameters);
  return setup;
}

TEST(Navigator, FirstFrameLocalizesWithoutMoving) {
  Rig setup = make_navigator();
  const NavigationCommand c =
      setup.navigator->step(setup.fake->image_of({1.7, path_heading(1.7)}), 0.0);
  EXPECT_EQ(c.state, NavigatorState::kLocalizing);
  EXPECT_EQ(c.v_mps, 0.0);
  EXPECT_EQ(c.omega_radps, 0.0);
  EXPECT_EQ(c.localization_mi.size(), setup.key_count);
  EXPECT_EQ(c.next, c.previous + 1);
  const FakeView& p = setup.fake->reference_view(static_cast<std::size_t>(c.previous));
  const FakeView& n = setup.fake->reference_view(static_cast<std::size_t>(c.next));
  EXPECT_LE(p.s_m, 1.7);
  EXPECT_GE(n.s_m, 1.7);
  const NavigationCommand second =
      setup.navigator->step(setup.fake->image_of({1.7, path_heading(1.7)}), 0.2);
  EXPECT_EQ(second.state, NavigatorState::kNavigating);
  EXPECT_GT(second.v_mps, 0.0);
  EXPECT_TRUE(second.localization_mi.empty());
}

TEST(Navigator, FollowsThePathThroughATurnAndStopsAtTheEnd) {
  Rig setup = make_navigator();
  // Start a little into the path, yawed 3 degrees left of it.
  double s = 0.1;
  double heading = 3.0 * kDeg;
  const double dt = 0.2;  // 5 Hz, as in the paper
  int last_previous = -1;
  double max_error = 0.0;
  NavigationCommand c;
  int step = 0;
  for (; step < 1000; ++step) {
    c = setup.navigator->step(setup.fake->image_of({s, heading}), step * dt);
    if (c.state == NavigatorState::kFinished)
      break;
    ASSERT_NE(c.state, NavigatorState::kLost) << "at s = " << s;
    EXPECT_GE(c.previous, last_previous);
    last_previous = c.previous;
    if (step > 20)
      max_error = std::max(max_error, std::abs(heading - path_heading(s)));
    s += c.v_mps * dt;
    heading += c.omega_radps * dt;
  }
  ASSERT_EQ(c.state, NavigatorState::kFinished);
  EXPECT_EQ(c.next, static_cast<int>(setup.key_count) - 1);
  EXPECT_NEAR(s, kPathLength_m, 0.15);
  EXPECT_NEAR(heading, 90.0 * kDeg, 3.0 * kDeg);
  EXPECT_LT(max_error, 8.0 * kDeg);
  // Finished is final: zero velocity from then on.
  const NavigationCommand after = setup.navigator->step(setup.fake->image_of({s, heading}), 1e4);
  EXPECT_EQ(after.state, NavigatorState::kFinished);
  EXPECT_EQ(after.v_mps, 0.0);
  EXPECT_EQ(after.omega_radps, 0.0);
}

// A circuit: the views go round and the last frame is the place of the first, 5 degrees off its
// heading. A robot put there, at the last frame's heading, matches the last key image best; the
// memory closes on itself, so it starts from the beginning instead of finishing at once.
TEST(Navigator, StartsAClosedMemoryFromItsBeginning) {
  for (const double closed_memory_nmi : {0.45, 0.0}) {
    auto fake = std::make_unique<FakeComparator>();
    KeyImageSelector selector(MappingParameters{}, FakeComparator::camera(), *fake);
    for (double s = 0.0; s < kPathLength_m - 1e-9; s += 0.02)
      selector.add_frame(fake->image_of({s, path_heading(s)}));
    selector.add_frame(fake->image_of({0.0, -5.0 * kDeg}));  // round: back at the start
    const KeyImageMap map = selector.finish();
    const std::size_t count = map.key_images.size();
    FakeComparator* views = fake.get();
    NavigatorParameters parameters;
    parameters.closed_memory_nmi = closed_memory_nmi;
    Navigator navigator(std::move(fake), FakeComparator::camera(), parameters);
    const NavigationCommand c = navigator.step(views->image_of({0.0, -5.0 * kDeg}), 0.0);
    ASSERT_EQ(c.state, NavigatorState::kLocalizing);
    const auto best = static_cast<std::size_t>(
        std::max_element(c.localization_mi.begin(), c.localization_mi.end()) -
        c.localization_mi.begin());
    EXPECT_EQ(best, count - 1) << "the last key image is the best match";
    if (closed_memory_nmi > 0.0) {
      EXPECT_EQ(c.previous, 0);
      EXPECT_EQ(c.next, 1);
      const NavigationCommand next = navigator.step(views->image_of({0.0, -5.0 * kDeg}), 0.2);
      EXPECT_EQ(next.state, NavigatorState::kNavigating);
    } else {
      EXPECT_EQ(c.previous, static_cast<int>(count) - 2);
    }
  }
  NavigatorParameters bad;
  bad.closed_memory_nmi = 1.0;
  EXPECT_THROW(bad.validate(), InputError);
}

TEST(Navigator, YawedLeftOfTheKeyImageTurnsRight) {
  Rig setup = make_navigator();
  (void)setup.navigator->step(setup.fake->image_of({0.3, 0.0}), 0.0);
  const NavigationCommand left =
      setup.navigator->step(setup.fake->image_of({0.3, 4.0 * kDeg}), 0.2);
  EXPECT_LT(left.omega_radps, 0.0);
  const NavigationCommand right =
      setup.navigator->step(setup.fake->image_of({0.3, -4.0 * kDeg}), 0.4);
  EXPECT_GT(right.omega_radps, 0.0);
}

TEST(Navigator, StopsWhenLostAndResumesWhenTheImagesRecover) {
  Rig setup = make_navigator();
  double t = 0.0;
  (void)setup.navigator->step(setup.fake->image_of({0.5, 0.0}), t);
  const NavigationCommand ok = setup.navigator->step(setup.fake->image_of({0.5, 0.0}), t += 0.2);
  ASSERT_EQ(ok.state, NavigatorState::kNavigating);
  const int next_before = ok.next;
  // Camera covered: two bad frames keep moving (straight), the third stops.
  for (int i = 0; i < 2; ++i) {
    const NavigationCommand c =
        setup.navigator->step(setup.fake->image_of({0.5, 0.0, true}), t += 0.2);
    EXPECT_EQ(c.state, NavigatorState::kNavigating);
    EXPECT_EQ(c.omega_radps, 0.0);
  }
  for (int i = 0; i < 10; ++i) {
    const NavigationCommand c =
        setup.navigator->step(setup.fake->image_of({0.5, 0.0, true}), t += 0.2);
    EXPECT_EQ(c.state, NavigatorState::kLost);
    EXPECT_EQ(c.v_mps, 0.0);
    EXPECT_EQ(c.omega_radps, 0.0);
  }
  // The memory did not run ahead while blind (at most the one blind switch of the ε rule).
  const NavigationCommand first_back =
      setup.navigator->step(setup.fake->image_of({0.5, 0.0}), t += 0.2);
  EXPECT_EQ(first_back.state, NavigatorState::kLost);
  EXPECT_LE(first_back.next, next_before + 1);
  const NavigationCommand resumed =
      setup.navigator->step(setup.fake->image_of({0.5, 0.0}), t += 0.2);
  EXPECT_EQ(resumed.state, NavigatorState::kNavigating);
  EXPECT_GT(resumed.v_mps, 0.0);
}

TEST(Navigator, RefusesBadFramesAndTimeGoingBack) {
  Rig setup = make_navigator();
  EXPECT_THROW(setup.navigator->step(cv::Mat(4, 4, CV_8UC1, cv::Scalar(0)), 0.0), InputError);
  (void)setup.navigator->step(setup.fake->image_of({0.5, 0.0}), 1.0);
  EXPECT_THROW(setup.navigator->step(setup.fake->image_of({0.5, 0.0}), 0.5), InputError);
}

}  // namespace
}  // namespace minav::navigation
