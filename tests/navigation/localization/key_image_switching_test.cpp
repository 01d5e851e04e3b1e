#include "navigation/localization/key_image_switching.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace minav::navigation {
namespace {

Comparison with(double mi, double nmi) {
  Comparison c;
  c.mi = mi;
  c.nmi = nmi;
  c.converged = true;
  return c;
}

TEST(KeyImageSwitching, MiOrderMustHoldForTwoConsecutiveFrames) {
  KeyImageSwitcher s(SwitchingParameters{}, 5, 0);
  EXPECT_EQ(s.next(), 1u);
  EXPECT_EQ(s.next_next(), 2u);
  EXPECT_EQ(s.update(with(1.0, 0.5), with(0.8, 0.4)), SwitchDecision::kKeep);
  // A single frame where I_NN wins is not enough.
  EXPECT_EQ(s.update(with(0.9, 0.45), with(1.0, 0.5)), SwitchDecision::kKeep);
  EXPECT_EQ(s.update(with(1.0, 0.5), with(0.8, 0.4)), SwitchDecision::kKeep);
  EXPECT_EQ(s.previous(), 0u);
  EXPECT_EQ(s.update(with(0.9, 0.45), with(1.0, 0.5)), SwitchDecision::kKeep);
  EXPECT_EQ(s.update(with(0.8, 0.4), with(1.1, 0.55)), SwitchDecision::kSwitchMi);
  // I_N became I_P and I_NN became I_N.
  EXPECT_EQ(s.previous(), 1u);
  EXPECT_EQ(s.next(), 2u);
  EXPECT_EQ(s.next_next(), 3u);
  // The evidence starts again after a switch.
  EXPECT_EQ(s.update(with(0.8, 0.4), with(1.1, 0.55)), SwitchDecision::kKeep);
}

TEST(KeyImageSwitching, HoldFramesIsAParameter) {
  SwitchingParameters p;
  p.hold_frames = 1;
  KeyImageSwitcher s(p, 4, 0);
  EXPECT_EQ(s.update(with(0.9, 0.45), with(1.0, 0.5)), SwitchDecision::kSwitchMi);
  p.hold_frames = 0;
  EXPECT_THROW(KeyImageSwitcher(p, 4, 0), InputError);
}

TEST(KeyImageSwitching, BothNormalizedBelowEpsilonSwitchesOnceUntilMiRecovers) {
  KeyImageSwitcher s(SwitchingParameters{}, 6, 0);
  EXPECT_EQ(s.update(with(0.3, 0.14), with(0.2, 0.10)), SwitchDecision::kKeep);
  EXPECT_EQ(s.update(with(0.3, 0.14), with(0.2, 0.10)), SwitchDecision::kSwitchBothLow);
  EXPECT_EQ(s.previous(), 1u);
  // Still blind: no cascade through the memory.
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(s.update(with(0.3, 0.14), with(0.2, 0.10)), SwitchDecision::kKeep);
  }
  EXPECT_EQ(s.previous(), 1u);
  // One frame where a key image is recognized again re-arms the rule.
  EXPECT_EQ(s.update(with(0.5, 0.2), with(0.2, 0.10)), SwitchDecision::kKeep);
  EXPECT_EQ(s.update(with(0.3, 0.14), with(0.2, 0.10)), SwitchDecision::kKeep);
  EXPECT_EQ(s.update(with(0.3, 0.14), with(0.2, 0.10)), SwitchDecision::kSwitchBothLow);
  EXPECT_EQ(s.previous(), 2u);
}

TEST(KeyImageSwitching, OneLowValueIsNotEnough) {
  KeyImageSwitcher s(SwitchingParameters{}, 4, 0);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(s.update(with(0.4, 0.2), with(0.2, 0.1)), SwitchDecision::kKeep);
  }
}

TEST(KeyImageSwitching, StopsAfterPassingTheLastKeyImage) {
  KeyImageSwitcher s(SwitchingParameters{}, 3, 1);
  EXPECT_FALSE(s.next_next().has_value());
  // Approaching the last image: MI rises.
  for (double mi : {0.6, 0.8, 1.0, 1.2, 1.25}) {
    EXPECT_EQ(s.update(with(mi, mi / 2), std::nullopt), SwitchDecision::kKeep) << mi;
  }
  // At the place and just past it: within 3 % of the peak.
  EXPECT_EQ(s.update(with(1.24, 0.62), std::nullopt), SwitchDecision::kKeep);
  EXPECT_EQ(s.update(with(1.20, 0.60), std::nullopt), SwitchDecision::kKeep);  // 4 % below
  EXPECT_EQ(s.update(with(1.23, 0.61), std::nullopt), SwitchDecision::kKeep);  // back up
  EXPECT_EQ(s.update(with(1.19, 0.60), std::nullopt), SwitchDecision::kKeep);
  EXPECT_EQ(s.update(with(1.15, 0.58), std::nullopt), SwitchDecision::kEnd);
}

TEST(KeyImageSwitching, JitterFarFromTheLastKeyImageIsNotArrival) {
  // As measured half a metre before the last key image of the room: M̂I hovers around 0.32 with
  // a few percent of jitter. The drops below the running maximum are not an arrival, because the
  // maximum never rose above where M̂I started.
  KeyImageSwitcher s(SwitchingParameters{}, 3, 1);
  for (double mi : {0.315, 0.325, 0.311, 0.3148, 0.309, 0.322, 0.310, 0.308}) {
    EXPECT_EQ(s.update(with(mi, 2.0 * mi), std::nullopt), SwitchDecision::kKeep) << mi;
  }
  // The robot then approaches the place: M̂I rises by a third, and drops once past it.
  for (double mi : {0.33, 0.36, 0.40, 0.42}) {
    EXPECT_EQ(s.update(with(mi, 2.0 * mi), std::nullopt), SwitchDecision::kKeep) << mi;
  }
  EXPECT_EQ(s.update(with(0.40, 0.8), std::nullopt), SwitchDecision::kKeep);
  EXPECT_EQ(s.update(with(0.39, 0.78), std::nullopt), SwitchDecision::kEnd);
}

TEST(KeyImageSwitching, JitterIsNotAPassedKeyImage) {
  // The passed-maximum rule needs the same rise: the MI order keeps deciding meanwhile.
  KeyImageSwitcher s(SwitchingParameters{}, 5, 0);
  for (double mi : {0.4636, 0.469, 0.4725, 0.4486, 0.4480, 0.4470}) {
    EXPECT_EQ(s.update(with(mi, 1.6 * mi), with(0.33, 0.6)), SwitchDecision::kKeep) << mi;
  }
  EXPECT_EQ(s.previous(), 0u);
  for (double mi : {0.5, 0.55, 0.56}) {
    EXPECT_EQ(s.update(with(mi, 1.6 * mi), with(0.33, 0.6)), SwitchDecision::kKeep) << mi;
  }
  EXPECT_EQ(s.update(with(0.52, 0.83), with(0.33, 0.6)), SwitchDecision::kKeep);
  EXPECT_EQ(s.update(with(0.51, 0.82), with(0.33, 0.6)), SwitchDecision::kSwitchPassed);
  EXPECT_EQ(s.previous(), 1u);
}

TEST(KeyImageSwitching, AMatchedViewCountsAsArrivalWithoutARise) {
  // The last key image 11 cm after the one before: its M̂I starts near the maximum (+8 %), but
  // the normalized value reached 1: the robot was there, and the drop after it is the arrival.
  KeyImageSwitcher s(SwitchingParameters{}, 3, 1);
  EXPECT_EQ(s.update(with(0.4848, 0.93), std::nullopt), SwitchDecision::kKeep);
  EXPECT_EQ(s.update(with(0.5235, 1.0), std::nullopt), SwitchDecision::kKeep);
  EXPECT_EQ(s.update(with(0.4757, 0.925), std::nullopt), SwitchDecision::kKeep);
  EXPECT_EQ(s.update(with(0.4527, 0.875), std::nullopt), SwitchDecision::kEnd);
}

TEST(KeyImageSwitching, AFallWithoutARiseIsArrival) {
  // As measured at the end of a circuit closing in a curve (320 x 240): the last key image became
  // the target 5 cm from the one before, at its place, with M̂I at its maximum; then M̂I only
  // fell. A fall of 20 % below the maximum, held for two frames, is the arrival.
  KeyImageSwitcher s(SwitchingParameters{}, 3, 1);
  for (double mi : {0.580, 0.560, 0.530, 0.500, 0.470}) {
    EXPECT_EQ(s.update(with(mi, 1.5 * mi), std::nullopt), SwitchDecision::kKeep) << mi;
  }
  EXPECT_EQ(s.update(with(0.460, 0.69), std::nullopt), SwitchDecision::kKeep);  // 20.7 % below
  EXPECT_EQ(s.update(with(0.450, 0.68), std::nullopt), SwitchDecision::kEnd);
  // Disabled, the same values do not end the memory.
  SwitchingParameters off;
  off.end_mi_fall_fraction = 0.0;
  KeyImageSwitcher t(off, 3, 1);
  for (double mi : {0.580, 0.560, 0.530, 0.500, 0.470, 0.460, 0.450, 0.40}) {
    EXPECT_EQ(t.update(with(mi, 1.5 * mi), std::nullopt), SwitchDecision::kKeep) << mi;
  }
  SwitchingParameters bad;
  bad.end_mi_fall_fraction = 1.0;
  EXPECT_THROW(bad.validate(), InputError);
}

TEST(KeyImageSwitching, StopsWhenTheLastKeyImageIsOutOfSight) {
  KeyImageSwitcher s(SwitchingParameters{}, 2, 0);
  EXPECT_EQ(s.update(with(0.2, 0.1), std::nullopt), SwitchDecision::kKeep);
  EXPECT_EQ(s.update(with(0.2, 0.1), std::nullopt), SwitchDecision::kEnd);
}

TEST(KeyImageSwitching, RefusesAPositionWithoutSuccessor) {
  EXPECT_THROW(KeyImageSwitcher(SwitchingParameters{}, 3, 2), std::invalid_argument);
  EXPECT_THROW(KeyImageSwitcher(SwitchingParameters{}, 1, 0), std::invalid_argument);
}

}  // namespace
}  // namespace minav::navigation
