// Initial localization with the real MI on views cut from a photograph.
#include <gtest/gtest.h>

#include "navigation/localization/initial_localization.hpp"
#include "tests/navigation/panorama_map.hpp"

namespace minav::navigation {
namespace {

using testing::PanoramaPath;
using testing::PanoramaViews;

TEST(PanoramaLocalization, FromAnyFramePicksTheBracketingKeyImages) {
  const PanoramaViews views;
  const PanoramaPath path;
  const KeyImageMap map = testing::map_panorama_path(views);
  const auto frames = map.key_frames();
  int checked = 0;
  for (double p = 0.5; p < PanoramaPath::kFrames - 1; p += 6.5) {
    MiComparator comparator(views.camera());
    for (const KeyImage& key : map.key_images)
      comparator.add_reference(key.image);
    // Between taught frames, and 1 degree off the taught heading.
    comparator.set_current(testing::path_view(views, path, p, 1.0 * PanoramaPath::kDeg));
    const InitialLocalization found = localize_initially(comparator);
    ASSERT_EQ(found.mi.size(), frames.size());
    // The bracket is known to the resolution of the learning sequence: within a taught frame of
    // a key image either side of it is right.
    EXPECT_LE(static_cast<double>(frames[found.previous]), p + 1.0) << "frame " << p;
    EXPECT_GE(static_cast<double>(frames[found.next]), p - 1.0) << "frame " << p;
    // The best key image is one of the two nearest.
    EXPECT_TRUE(found.best == found.previous || found.best == found.next);
    ++checked;
  }
  EXPECT_EQ(checked, 16);
}

}  // namespace
}  // namespace minav::navigation
