// I_N and I_NN compared on two threads give the same bits as one after the other.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <utility>

#include "tests/navigation/panorama_map.hpp"

namespace minav::navigation {
namespace {

using testing::PanoramaPath;
using testing::PanoramaViews;

void expect_same(const Comparison& a, const Comparison& b, int frame) {
  EXPECT_EQ(a.mi, b.mi) << "frame " << frame;
  EXPECT_EQ(a.nmi, b.nmi) << "frame " << frame;
  EXPECT_EQ(a.tx_px, b.tx_px) << "frame " << frame;
  EXPECT_EQ(a.ty_px, b.ty_px) << "frame " << frame;
  EXPECT_EQ(a.converged, b.converged) << "frame " << frame;
}

void expect_same(const OmegaDerivatives& a, const OmegaDerivatives& b, int frame) {
  EXPECT_EQ(a.mi, b.mi) << "frame " << frame;
  EXPECT_EQ(a.gradient, b.gradient) << "frame " << frame;
  EXPECT_EQ(a.hessian, b.hessian) << "frame " << frame;
  EXPECT_EQ(a.offset_rad, b.offset_rad) << "frame " << frame;
}

// Two comparators holding the map's key images: one with parallel_pairs, one without.
std::pair<std::unique_ptr<MiComparator>, std::unique_ptr<MiComparator>> two_and_one_thread(
    const PanoramaViews& views, const KeyImageMap& map, MiComparatorOptions options) {
  options.parallel_pairs = true;
  auto two = std::make_unique<MiComparator>(views.camera(), options);
  options.parallel_pairs = false;
  auto one = std::make_unique<MiComparator>(views.camera(), options);
  for (const KeyImage& key : map.key_images) {
    two->add_reference(key.image);
    one->add_reference(key.image);
  }
  return {std::move(two), std::move(one)};
}

TEST(MiComparatorPairs, TwoThreadsGiveTheBitsOfOne) {
  const PanoramaViews views;
  const PanoramaPath path;
  const KeyImageMap map = testing::map_panorama_path(views);
  ASSERT_GE(map.key_images.size(), 4u);
  auto [two, one] = two_and_one_thread(views, map, MiComparatorOptions{});
  // The pair moves along the memory as a navigator's would: a new I_NN every few frames (its
  // start is composed through I_N: compared after it), a key image far away now and then (no
  // warm start at all), and the last key image alone->
  std::size_t next = 0;
  for (int frame = 0; frame < PanoramaPath::kFrames; frame += 2) {
    const cv::Mat image = testing::path_view(views, path, frame, 0.01 * (frame % 5 - 2));
    two->set_current(image);
    one->set_current(image);
    while (next + 1 < map.key_images.size() &&
           map.key_images[next + 1].source_frame <= static_cast<std::size_t>(frame)) {
      ++next;
    }
    std::optional<std::size_t> next_next;
    if (next + 1 < map.key_images.size())
      next_next = next + 1;
    if (frame % 14 == 6 && next + 3 < map.key_images.size())
      next_next = next + 3;
    const auto [c2, cc2] = two->compare_pair(next, next_next, RegistrationMode::kCoarse);
    const auto [c1, cc1] = one->compare_pair(next, next_next, RegistrationMode::kCoarse);
    expect_same(c2, c1, frame);
    ASSERT_EQ(cc2.has_value(), cc1.has_value());
    if (cc2)
      expect_same(*cc2, *cc1, frame);
    // After a switch the derivatives of a key image not yet registered on this frame.
    std::optional<std::size_t> omega_nn = next_next;
    if (frame % 10 == 4 && next + 2 < map.key_images.size())
      omega_nn = next + 2;
    const auto [d2, dd2] = two->omega_derivatives_pair(next, omega_nn);
    const auto [d1, dd1] = one->omega_derivatives_pair(next, omega_nn);
    expect_same(d2, d1, frame);
    ASSERT_EQ(dd2.has_value(), dd1.has_value());
    if (dd2)
      expect_same(*dd2, *dd1, frame);
  }
}

TEST(MiComparatorPairs, AllKeyImagesOnTwoThreadsGiveTheBitsOfOne) {
  const PanoramaViews views;
  const KeyImageMap map = testing::map_panorama_path(views);
  auto [two, one] = two_and_one_thread(views, map, MiComparatorOptions{});
  for (const int frame : {7, 8, 40}) {
    const cv::Mat image = testing::path_view(views, PanoramaPath{}, frame, 0.02);
    two->set_current(image);
    one->set_current(image);
    for (const RegistrationMode mode : {RegistrationMode::kFine, RegistrationMode::kCoarse}) {
      const std::vector<Comparison> a = two->compare_all(mode);
      std::vector<Comparison> b;
      for (std::size_t k = 0; k < map.key_images.size(); ++k)
        b.push_back(one->compare(k, mode));
      ASSERT_EQ(a.size(), b.size());
      for (std::size_t k = 0; k < a.size(); ++k)
        expect_same(a[k], b[k], frame);
    }
  }
}

// Key-image selection over the panorama path, frame by frame or two frames at a time.
KeyImageMap select_on_path(const PanoramaViews& views, const MiComparatorOptions& options,
                           bool in_pairs, std::vector<SelectionRecord>& records) {
  const PanoramaPath path;
  MiComparator comparator(views.camera(), options);
  KeyImageSelector selector(MappingParameters{}, views.camera(), comparator);
  int i = 0;
  for (; in_pairs && i + 1 < PanoramaPath::kFrames; i += 2) {
    (void)selector.add_frames(testing::path_view(views, path, i), std::nullopt,
                              testing::path_view(views, path, i + 1), std::nullopt);
  }
  for (; i < PanoramaPath::kFrames; ++i)
    (void)selector.add_frame(testing::path_view(views, path, i));
  KeyImageMap map = selector.finish();
  records = selector.records();
  return map;
}

TEST(MiComparatorPairs, TheRepeatDropsTheReducedArraysOfTheKeyImagesBehind) {
  // The coarse registrations of the repeat end on the reduced key images' level 0, whose arrays
  // are made on use: those of the key images behind both targets go back to the arena, and a key
  // image compared again makes them again. At 640 x 480 (reduced key images at 160 x 120).
  const PanoramaViews views(640, 480, 60.0, 1.5);
  const PanoramaPath path;
  const KeyImageMap map = testing::map_panorama_path(views);
  ASSERT_GE(map.key_images.size(), 4u);
  MiComparator comparator(views.camera());
  for (const KeyImage& key : map.key_images)
    comparator.add_reference(key.image);
  const auto holds = [&](std::size_t k) {
    return comparator.prepared(k)->reduced->transient_derivatives_ready();
  };
  for (std::size_t k = 0; k < map.key_images.size(); ++k) {
    ASSERT_TRUE(comparator.prepared(k)->reduced);
    EXPECT_EQ(comparator.prepared(k)->reduced->transient_level(), 0);
    EXPECT_FALSE(holds(k)) << "key image " << k;
  }
  const std::size_t last = map.key_images.size() - 1;
  for (std::size_t next = 0; next < last; ++next) {
    comparator.set_current(testing::path_view(views, path, static_cast<int>(next) * 4));
    (void)comparator.compare_pair(next, next + 1, RegistrationMode::kCoarse);
    (void)comparator.omega_derivatives_pair(next, next + 1);
    for (std::size_t k = 0; k < next; ++k)
      EXPECT_FALSE(holds(k)) << "key image " << k << " behind " << next;
    EXPECT_TRUE(holds(next)) << "target " << next;
    EXPECT_TRUE(holds(next + 1)) << "target " << next + 1;
  }
  comparator.set_current(testing::path_view(views, path, 0));
  (void)comparator.compare_pair(0, 1, RegistrationMode::kCoarse);
  EXPECT_TRUE(holds(0));
  EXPECT_TRUE(holds(1));
}

TEST(MiComparatorPairs, MappingInPairsSelectsTheSameKeyImages) {
  const PanoramaViews views;
  std::vector<SelectionRecord> single, paired;
  const KeyImageMap one = select_on_path(views, MiComparatorOptions{}, false, single);
  const KeyImageMap two = select_on_path(views, MiComparatorOptions{}, true, paired);
  EXPECT_EQ(two.key_frames(), one.key_frames());
  ASSERT_EQ(paired.size(), single.size());
  // The second frame of a pair starts from the registration of the frame before the pair: the
  // same maximum, reached along another path.
  for (std::size_t k = 0; k < single.size(); ++k)
    EXPECT_NEAR(paired[k].nmi, single[k].nmi, 1e-3) << "frame " << k;
}

TEST(MiComparatorPairs, ASleepingWorkerGivesTheBitsOfAPollingOne) {
  // The teach's mapping runs its second thread without polling (worker_spin 0).
  const PanoramaViews views;
  std::vector<SelectionRecord> polling, sleeping;
  MiComparatorOptions options;
  options.worker_spin = std::chrono::microseconds{0};
  const KeyImageMap a = select_on_path(views, MiComparatorOptions{}, true, polling);
  const KeyImageMap b = select_on_path(views, options, true, sleeping);
  EXPECT_EQ(b.key_frames(), a.key_frames());
  ASSERT_EQ(sleeping.size(), polling.size());
  for (std::size_t k = 0; k < polling.size(); ++k) {
    EXPECT_EQ(sleeping[k].nmi, polling[k].nmi) << "frame " << k;
    EXPECT_EQ(sleeping[k].heading_change_deg, polling[k].heading_change_deg) << "frame " << k;
  }
}

TEST(MiComparatorPairs, RegistrationsEndingAtHalfResolutionMeasureTheSameMi) {
  // At 640 x 480 the tracking and fine registrations of the mapping end their Newton steps at
  // half resolution (M̂I at full resolution). Against the same key image, a frame gets the M̂I of
  // a full-resolution refinement to within a hundredth, and the selection about as many key
  // images.
  const PanoramaViews views(640, 480, 60.0, 1.5);
  MiComparatorOptions full;
  full.track_min_width_px = 640;
  full.fine_min_width_px = 640;
  std::vector<SelectionRecord> exact, half;
  const KeyImageMap a = select_on_path(views, full, false, exact);
  const KeyImageMap b = select_on_path(views, MiComparatorOptions{}, true, half);
  const double count = static_cast<double>(a.key_images.size());
  EXPECT_NEAR(static_cast<double>(b.key_images.size()), count, 0.1 * count);
  ASSERT_EQ(half.size(), exact.size());
  double worst = 0.0;
  int compared = 0;
  for (std::size_t k = 1; k < exact.size(); ++k) {
    const std::size_t from_a = a.key_images.at(exact[k].key_reference).source_frame;
    const std::size_t from_b = b.key_images.at(half[k].key_reference).source_frame;
    if (from_a != from_b)
      continue;
    ++compared;
    worst = std::max(worst, std::abs(half[k].nmi - exact[k].nmi));
    EXPECT_NEAR(half[k].nmi, exact[k].nmi, 0.01) << "frame " << k;
  }
  EXPECT_GT(compared, static_cast<int>(exact.size()) / 2);
  std::printf("%d frames against the same key image; largest normalized-MI difference %.4f\n",
              compared, worst);
}

TEST(MiComparatorPairs, LocalizationEndingAtHalfResolutionRanksKeyImagesAlike) {
  // The fine comparisons of the initial localization at 640 x 480 end at half resolution: the
  // normalized M̂I of each key image that shares the view is within a hundredth of a
  // full-resolution refinement's, the best key image is the same, and neither the mapping nor
  // the localization builds a key image's full-resolution derivative arrays.
  const PanoramaViews views(640, 480, 60.0, 1.5);
  std::vector<std::shared_ptr<const PreparedKeyImage>> prepared;
  const KeyImageMap map = testing::map_panorama_path(views, {}, nullptr, &prepared);
  ASSERT_GE(map.key_images.size(), 4u);
  ASSERT_EQ(prepared.size(), map.key_images.size());
  for (std::size_t k = 0; k < prepared.size(); ++k) {
    EXPECT_FALSE(prepared[k]->reference.full_resolution_derivatives_ready())
        << "mapping, key image " << k;
    // Half resolution, where the mapping's registrations end, is a transient level: a key image
    // holds its arrays while it is the newest, and the last one, stored at the end of the path,
    // is never registered to.
    EXPECT_EQ(prepared[k]->reference.transient_level(), 1);
    EXPECT_FALSE(prepared[k]->reference.transient_derivatives_ready())
        << "mapping, key image " << k;
  }
  MiComparatorOptions full_options;
  full_options.fine_min_width_px = 640;
  MiComparator half(views.camera());
  MiComparator full(views.camera(), full_options);
  for (std::size_t k = 0; k < prepared.size(); ++k) {
    half.add_reference(prepared[k]);
    full.add_reference(map.key_images[k].image);
  }
  PanoramaPath path;
  for (const int frame : {7, 23, 41}) {
    const cv::Mat image = testing::path_view(views, path, frame);
    half.set_current(image);
    full.set_current(image);
    const std::vector<Comparison> a = half.compare_all(RegistrationMode::kFine);
    const std::vector<Comparison> b = full.compare_all(RegistrationMode::kFine);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      // Key images sharing the view; on the others (normalized M̂I below 0.2 here) MI has no
      // clear maximum and the two refinements end on different ones (up to 0.025 apart).
      if (b[k].nmi >= 0.25) {
        EXPECT_NEAR(a[k].nmi, b[k].nmi, 0.01) << "frame " << frame << ", key image " << k;
      }
    }
    const auto best = [](const std::vector<Comparison>& c) {
      return std::max_element(
                 c.begin(), c.end(),
                 [](const Comparison& x, const Comparison& y) { return x.mi < y.mi; }) -
             c.begin();
    };
    EXPECT_EQ(best(a), best(b)) << "frame " << frame;
  }
  for (std::size_t k = 0; k < prepared.size(); ++k) {
    EXPECT_FALSE(prepared[k]->reference.full_resolution_derivatives_ready())
        << "localization, key image " << k;
    EXPECT_FALSE(prepared[k]->reference.transient_derivatives_ready())
        << "localization, key image " << k;
  }
}

TEST(MiComparatorPairs, MatchTheSingleCalls) {
  const PanoramaViews views;
  const KeyImageMap map = testing::map_panorama_path(views);
  MiComparator pairs(views.camera());
  MiComparator single(views.camera());
  for (const KeyImage& key : map.key_images) {
    pairs.add_reference(key.image);
    single.add_reference(key.image);
  }
  const cv::Mat image = testing::path_view(views, PanoramaPath{}, 3);
  pairs.set_current(image);
  single.set_current(image);
  const auto [a, b] = pairs.compare_pair(0, 1, RegistrationMode::kCoarse);
  expect_same(a, single.compare(0, RegistrationMode::kCoarse), 3);
  ASSERT_TRUE(b.has_value());
  expect_same(*b, single.compare(1, RegistrationMode::kCoarse), 3);
  const auto [d, none] = pairs.omega_derivatives_pair(0, std::nullopt);
  expect_same(d, single.omega_derivatives(0), 3);
  EXPECT_FALSE(none.has_value());
  EXPECT_THROW((void)pairs.compare_pair(0, map.key_images.size(), RegistrationMode::kCoarse),
               std::out_of_range);
}

}  // namespace
}  // namespace minav::navigation
