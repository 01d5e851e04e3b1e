#include "navigation/memory/key_image_selection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/error.hpp"
#include "tests/navigation/fake_comparator.hpp"

namespace minav::navigation {
namespace {

using testing::FakeComparator;
using testing::FakeView;

constexpr double kDeg = std::numbers::pi / 180.0;

KeyImageMap map_views(const std::vector<FakeView>& views, const MappingParameters& parameters,
                      std::vector<SelectionRecord>* records = nullptr) {
  FakeComparator fake;
  std::vector<cv::Mat> images;
  for (const FakeView& v : views)
    images.push_back(fake.image_of(v));
  KeyImageSelector selector(parameters, FakeComparator::camera(), fake);
  for (const cv::Mat& image : images)
    selector.add_frame(image);
  KeyImageMap map = selector.finish();
  if (records)
    *records = selector.records();
  return map;
}

std::vector<FakeView> straight(int frames, double step_m) {
  std::vector<FakeView> views;
  for (int i = 0; i < frames; ++i)
    views.push_back({i * step_m, 0.0});
  return views;
}

TEST(KeyImageSelection, LowMiTakesTheCurrentFrameAsKeyImage) {
  // Registered NMI = exp(-Δs / 0.5): below 0.5 once Δs > 0.347 m, i.e. every 4th 0.1 m frame.
  MappingParameters p;
  p.nmi_threshold = 0.5;
  std::vector<SelectionRecord> records;
  const KeyImageMap map = map_views(straight(22, 0.1), p, &records);
  EXPECT_EQ(map.key_frames(), (std::vector<std::size_t>{0, 4, 8, 12, 16, 20, 21}));
  EXPECT_EQ(map.frame_count, 22u);
  EXPECT_EQ(records[0].reason, SelectionReason::kFirst);
  EXPECT_EQ(records[4].reason, SelectionReason::kLowMi);
  EXPECT_EQ(records[5].key_reference, 1u);
  EXPECT_EQ(records[21].reason, SelectionReason::kLast);
  EXPECT_EQ(records[3].reason, SelectionReason::kNone);
}

// The same frames offered two at a time (the mapping thread's pairs) select the same key images
// with the same records; a pair whose first frame becomes a key image registers its second to it.
TEST(KeyImageSelection, FramesInPairsGiveTheSameSelection) {
  MappingParameters p;
  p.nmi_threshold = 0.5;
  std::vector<FakeView> views = straight(23, 0.1);
  for (int i = 10; i < 16; ++i)
    views[static_cast<std::size_t>(i)].heading_rad = (i - 9) * 2.0 * kDeg;  // a turn
  std::vector<SelectionRecord> single;
  const KeyImageMap one = map_views(views, p, &single);

  FakeComparator fake;
  std::vector<cv::Mat> images;
  for (const FakeView& v : views)
    images.push_back(fake.image_of(v));
  KeyImageSelector selector(p, FakeComparator::camera(), fake);
  std::size_t i = 0;
  int pairs_split_by_a_key = 0;
  for (; i + 1 < images.size(); i += 2) {
    const auto [a, b] = selector.add_frames(images[i], std::nullopt, images[i + 1], std::nullopt);
    if (a && i > 0)
      ++pairs_split_by_a_key;
    (void)b;
  }
  if (i < images.size())
    selector.add_frame(images[i]);
  const KeyImageMap two = selector.finish();
  EXPECT_EQ(two.key_frames(), one.key_frames());
  EXPECT_GT(pairs_split_by_a_key, 0);
  ASSERT_EQ(selector.records().size(), single.size());
  for (std::size_t k = 0; k < single.size(); ++k) {
    EXPECT_EQ(selector.records()[k].frame, single[k].frame);
    EXPECT_EQ(selector.records()[k].key_reference, single[k].key_reference) << "frame " << k;
    EXPECT_EQ(selector.records()[k].nmi, single[k].nmi) << "frame " << k;
    EXPECT_EQ(selector.records()[k].reason, single[k].reason) << "frame " << k;
  }
}

TEST(KeyImageSelection, LastFrameIsNotDuplicatedWhenAlreadyAKeyImage) {
  MappingParameters p;
  p.nmi_threshold = 0.5;
  const KeyImageMap map = map_views(straight(21, 0.1), p);
  EXPECT_EQ(map.key_frames(), (std::vector<std::size_t>{0, 4, 8, 12, 16, 20}));
}

TEST(KeyImageSelection, LargeHeadingChangeTakesAKeyImage) {
  // Turning on the spot by 1 degree per frame; the MI stays high (overlap 1 - 4/60) but the
  // registered translation passes 3 degrees of heading on every 4th frame.
  std::vector<FakeView> views;
  for (int i = 0; i < 13; ++i)
    views.push_back({0.0, i * 1.0 * kDeg});
  MappingParameters p;
  p.nmi_threshold = 0.5;
  p.max_heading_change_deg = 3.0;
  std::vector<SelectionRecord> records;
  const KeyImageMap map = map_views(views, p, &records);
  EXPECT_EQ(map.key_frames(), (std::vector<std::size_t>{0, 4, 8, 12}));
  EXPECT_EQ(records[4].reason, SelectionReason::kLargeTransform);
  EXPECT_NEAR(records[3].heading_change_deg, 3.0, 1e-9);
  EXPECT_NEAR(records[4].heading_change_deg, 4.0, 1e-9);
}

// A path: straight, a 90 degree left turn at 3 degrees per 0.05 m frame, straight again.
std::vector<FakeView> path_with_turn() {
  std::vector<FakeView> views;
  double s = 0.0;
  double heading = 0.0;
  for (int i = 0; i < 40; ++i, s += 0.05)
    views.push_back({s, heading});
  for (int i = 0; i < 30; ++i, s += 0.05, heading += 3.0 * kDeg)
    views.push_back({s, heading});
  for (int i = 0; i < 40; ++i, s += 0.05)
    views.push_back({s, heading});
  return views;
}

TEST(KeyImageSelection, KeyImagesAreOrderedAndDenserInTurns) {
  const KeyImageMap map = map_views(path_with_turn(), MappingParameters{});
  const auto frames = map.key_frames();
  ASSERT_GE(frames.size(), 3u);
  int straight_keys = 0;
  int turn_keys = 0;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    if (k > 0) {
      EXPECT_GT(frames[k], frames[k - 1]);
    }
    (frames[k] >= 40 && frames[k] < 70 ? turn_keys : straight_keys)++;
  }
  // Per frame, the turn (30 frames) holds more key images than the straight parts (80 frames).
  EXPECT_GT(turn_keys / 30.0, 2.0 * straight_keys / 80.0);
}

TEST(KeyImageSelection, KeyImageCountFollowsTheThresholds) {
  const auto views = path_with_turn();
  std::size_t previous = 0;
  for (double nmi : {0.3, 0.45, 0.6, 0.75}) {
    MappingParameters p;
    p.nmi_threshold = nmi;
    const std::size_t count = map_views(views, p).key_images.size();
    EXPECT_GE(count, previous) << "nmi_threshold " << nmi;
    previous = count;
  }
  previous = 1000;
  for (double deg : {1.0, 3.0, 6.0, 12.0}) {
    MappingParameters p;
    p.max_heading_change_deg = deg;
    const std::size_t count = map_views(views, p).key_images.size();
    EXPECT_LE(count, previous) << "max_heading_change_deg " << deg;
    previous = count;
  }
  MappingParameters dense;
  dense.max_heading_change_deg = 1.0;
  MappingParameters sparse;
  sparse.max_heading_change_deg = 12.0;
  EXPECT_GT(map_views(views, dense).key_images.size(), map_views(views, sparse).key_images.size());
}

TEST(KeyImageSelection, NeedsTwoFramesAndCameraSizedGrayImages) {
  FakeComparator fake;
  const cv::Mat image = fake.image_of({0.0, 0.0});
  {
    KeyImageSelector selector(MappingParameters{}, FakeComparator::camera(), fake);
    selector.add_frame(image);
    EXPECT_THROW((void)selector.finish(), InputError);
  }
  FakeComparator fake2;
  KeyImageSelector selector(MappingParameters{}, FakeComparator::camera(), fake2);
  EXPECT_THROW(selector.add_frame(cv::Mat(4, 4, CV_8UC1, cv::Scalar(0))), InputError);
  EXPECT_THROW(selector.add_frame(cv::Mat(8, 8, CV_8UC3, cv::Scalar(0))), InputError);
}

TEST(KeyImageSelection, RejectsThresholdsOutOfRange) {
  FakeComparator fake;
  MappingParameters p;
  p.nmi_threshold = 1.5;
  EXPECT_THROW(KeyImageSelector(p, FakeComparator::camera(), fake), InputError);
  p = {};
  p.max_heading_change_deg = 0.0;
  EXPECT_THROW(KeyImageSelector(p, FakeComparator::camera(), fake), InputError);
}

}  // namespace
}  // namespace minav::navigation
