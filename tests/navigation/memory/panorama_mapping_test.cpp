// Key-image selection with the real MI on views cut from a photograph.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <vector>

#include <opencv2/core.hpp>

#include "tests/navigation/panorama_map.hpp"

namespace minav::navigation {
namespace {

using testing::PanoramaPath;
using testing::PanoramaViews;

TEST(PanoramaMapping, KeyImagesAreOrderedAndDenserInTheTurn) {
  const PanoramaViews views;
  std::vector<SelectionRecord> records;
  const KeyImageMap map = testing::map_panorama_path(views, MappingParameters{}, &records);
  const auto frames = map.key_frames();
  ASSERT_GE(frames.size(), 4u);
  EXPECT_EQ(frames.front(), 0u);
  EXPECT_EQ(frames.back(), static_cast<std::size_t>(PanoramaPath::kFrames - 1));
  int turn_keys = 0;
  int straight_keys = 0;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    if (k > 0) {
      EXPECT_GT(frames[k], frames[k - 1]);
    }
    (PanoramaPath::in_turn(static_cast<double>(frames[k])) ? turn_keys : straight_keys)++;
  }
  const double turn_density = turn_keys / double(PanoramaPath::kTurnFrames);
  const double straight_density =
      straight_keys / double(PanoramaPath::kFrames - PanoramaPath::kTurnFrames);
  EXPECT_GT(turn_density, 1.5 * straight_density)
      << turn_keys << " key images in the turn, " << straight_keys << " on the straight parts";
  // In the turn the heading criterion is what fires: 1.4 degrees per frame, 3 degrees allowed.
  int large_transform = 0;
  for (const SelectionRecord& r : records) {
    if (r.reason == SelectionReason::kLargeTransform)
      ++large_transform;
    if (PanoramaPath::in_turn(static_cast<double>(r.frame)) && r.reason == SelectionReason::kNone &&
        r.frame > PanoramaPath::kStraight1 + 2) {
      EXPECT_LT(r.heading_change_deg, 3.0 + 1e-9) << "frame " << r.frame;
    }
  }
  EXPECT_GT(large_transform, 5);
}

TEST(PanoramaMapping, TheMapSharesThePreparedKeyImages) {
  // One copy of each key image's pixels: the map's is the prepared one's, with the frame's values.
  const PanoramaViews views;
  std::vector<std::shared_ptr<const PreparedKeyImage>> prepared;
  const KeyImageMap map =
      testing::map_panorama_path(views, MappingParameters{}, nullptr, &prepared);
  ASSERT_EQ(prepared.size(), map.key_images.size());
  const PanoramaPath path;
  for (std::size_t k = 0; k < map.key_images.size(); ++k) {
    const cv::Mat& image = map.key_images[k].image;
    EXPECT_EQ(image.data, prepared[k]->image.data) << "key image " << k;
    const cv::Mat frame = path_view(views, path, static_cast<int>(map.key_images[k].source_frame));
    EXPECT_EQ(cv::norm(image, frame, cv::NORM_INF), 0.0) << "key image " << k;
  }
}

TEST(PanoramaMapping, KeyImageCountFollowsTheThresholds) {
  const PanoramaViews views;
  std::size_t previous = 0;
  for (double nmi : {0.3, 0.45, 0.6}) {
    MappingParameters p;
    p.nmi_threshold = nmi;
    const std::size_t count = testing::map_panorama_path(views, p).key_images.size();
    std::printf("nmi_threshold %.2f, max_heading_change_deg %.1f: %zu key images\n", nmi,
                p.max_heading_change_deg, count);
    EXPECT_GE(count, previous);
    previous = count;
  }
  std::size_t dense = 0;
  std::size_t sparse = 0;
  for (double deg : {2.0, 6.0}) {
    MappingParameters p;
    p.max_heading_change_deg = deg;
    const std::size_t count = testing::map_panorama_path(views, p).key_images.size();
    std::printf("nmi_threshold %.2f, max_heading_change_deg %.1f: %zu key images\n",
                p.nmi_threshold, deg, count);
    (deg < 3.0 ? dense : sparse) = count;
  }
  EXPECT_GT(dense, sparse);
}

}  // namespace
}  // namespace minav::navigation
