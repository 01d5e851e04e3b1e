#include "navigation/localization/initial_localization.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "tests/navigation/fake_comparator.hpp"

namespace minav::navigation {
namespace {

using testing::FakeComparator;

TEST(BracketFromMi, NeighbourWithTheSecondHighestMiFixesThePair) {
  auto r = bracket_from_mi({0.1, 0.5, 0.9, 0.7, 0.2});
  EXPECT_EQ(r.best, 2u);
  EXPECT_EQ(r.previous, 2u);
  EXPECT_EQ(r.next, 3u);
  r = bracket_from_mi({0.1, 0.8, 0.9, 0.7, 0.2});
  EXPECT_EQ(r.previous, 1u);
  EXPECT_EQ(r.next, 2u);
  EXPECT_EQ(r.mi.size(), 5u);
}

TEST(BracketFromMi, EndsOfTheMemory) {
  auto r = bracket_from_mi({0.9, 0.5, 0.1});
  EXPECT_EQ(r.previous, 0u);
  EXPECT_EQ(r.next, 1u);
  r = bracket_from_mi({0.1, 0.5, 0.9});
  EXPECT_EQ(r.previous, 1u);
  EXPECT_EQ(r.next, 2u);
  r = bracket_from_mi({0.2, 0.3});
  EXPECT_EQ(r.previous, 0u);
  EXPECT_EQ(r.next, 1u);
}

TEST(BracketFromMi, FailedRegistrationsNeverWin) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto r = bracket_from_mi({nan, 0.2, 0.6, nan});
  EXPECT_EQ(r.best, 2u);
  EXPECT_EQ(r.previous, 1u);
  EXPECT_EQ(r.next, 2u);
  EXPECT_THROW((void)bracket_from_mi({0.3}), std::invalid_argument);
}

TEST(InitialLocalization, FromAnyPlaceOnThePathPicksTheBracketingKeyImages) {
  // Key images every metre; a camera anywhere between two of them must land between them.
  FakeComparator fake;
  const int keys = 6;
  for (int k = 0; k < keys; ++k)
    fake.add_reference(fake.image_of({1.0 * k, 0.0}));
  for (double s = 0.05; s < keys - 1; s += 0.3) {
    fake.set_current(fake.image_of({s, 0.02}));
    const InitialLocalization r = localize_initially(fake);
    const auto expected_previous = static_cast<std::size_t>(s);
    EXPECT_EQ(r.previous, expected_previous) << "s = " << s;
    EXPECT_EQ(r.next, expected_previous + 1) << "s = " << s;
    ASSERT_EQ(r.mi.size(), static_cast<std::size_t>(keys));
    ASSERT_EQ(r.nmi.size(), static_cast<std::size_t>(keys));
  }
  EXPECT_EQ(fake.coarse_calls(), 0);  // initial localization registers finely
  EXPECT_GT(fake.fine_calls(), 0);
}

TEST(InitialLocalization, KeyToKeyRatioFindsTheSideWhereThePapersRuleCannot) {
  // Key images at 0, 1.0 and 1.1 m; the camera at 0.6 m is between the first two, but the third
  // is closer to it than the first: the second-highest MI points to the wrong side.
  FakeComparator fake;
  for (double s : {0.0, 1.0, 1.1})
    fake.add_reference(fake.image_of({s, 0.0}));
  fake.set_current(fake.image_of({0.6, 0.0}));
  const InitialLocalization paper = localize_initially(fake, BracketRule::kSecondHighestMi);
  EXPECT_EQ(paper.best, 1u);
  EXPECT_EQ(paper.previous, 1u);
  EXPECT_EQ(paper.next, 2u);
  const InitialLocalization ratio = localize_initially(fake, BracketRule::kKeyToKeyRatio);
  EXPECT_EQ(ratio.best, 1u);
  EXPECT_EQ(ratio.previous, 0u);
  EXPECT_EQ(ratio.next, 1u);
  // And it agrees with the paper's rule on evenly spaced key images.
  fake.set_current(fake.image_of({1.07, 0.0}));
  EXPECT_EQ(localize_initially(fake, BracketRule::kKeyToKeyRatio).previous, 1u);
}

TEST(BracketFromMiRatio, PicksTheNeighbourThatTheImageIsCloserToThanTheBestKeyImageIs) {
  // mi with I_a: 0.5, 0.9, 0.6; key 1 with key 0: 0.4, with key 2: 0.8.
  const auto r = bracket_from_mi_ratio({0.5, 0.9, 0.6}, 0.4, 0.8);
  EXPECT_EQ(r.previous, 0u);  // 0.5 / 0.4 > 0.6 / 0.8
  EXPECT_EQ(bracket_from_mi_ratio({0.5, 0.9, 0.6}, 0.6, 0.5).previous, 1u);
}

}  // namespace
}  // namespace minav::navigation
