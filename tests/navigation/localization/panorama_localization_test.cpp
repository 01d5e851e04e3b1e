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
  for (double p = 0.5; p < PanoramaPath::kFrames - 1; p += 2.5) {
    MiComparator comparator(views.camera());
    for (const KeyImage& key : map.key_images) comparator.add_reference(key.image);
    // Between taught frames, and 1 degree off the taught heading.
    comparator.set_current(testing::path_view(views, path, p, 1.0 * PanoramaPath::kDeg));
    const InitialLocalization found = localize_initially(comparator);
    ASSERT_EQ(found.mi.size(), frames.size());
    EXPECT_LE(static_cast<double>(frames[found.previous]), p) << "frame " << p;
    EXPECT_GE(static_cast<double>(frames[found.next]), p) << "frame " << p;
  }
}

}  // namespace
}  // namespace minav::navigation
