// The zoom compensation of the ω heading (MiComparatorOptions::zoom_compensation): a key image
// ahead sees the scene magnified; with texture on one side only, the translation-only MI maximum
// follows that side's expansion and reads as a heading error that is not there.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "navigation/control/omega_law.hpp"
#include "navigation/memory/mi_comparator.hpp"
#include "tests/navigation/photo_pairs.hpp"

namespace minav::navigation {
namespace {

constexpr double kZoom = 1.15;  // the key image 13 % closer to a fronto-parallel scene

struct ZoomPair {
  cv::Mat key;
  cv::Mat current;
};

// A 736 x 552 photograph whose left 45 % is a flat gray: the key image is its central 640 x 480
// window, the current image the whole photograph seen from farther back (scaled to 640 x 480).
// Both look straight ahead: the true heading offset is zero.
ZoomPair zoom_pair(const std::string& photo) {
  cv::Mat scene = test::load_photo(photo);
  EXPECT_EQ(scene.cols, 736);
  EXPECT_EQ(scene.rows, 552);
  const int flat = static_cast<int>(0.45 * scene.cols);
  scene(cv::Rect(0, 0, flat, scene.rows)).setTo(cv::mean(scene)[0]);
  ZoomPair p;
  p.key = scene(cv::Rect((scene.cols - 640) / 2, (scene.rows - 480) / 2, 640, 480)).clone();
  cv::resize(scene, p.current, cv::Size(640, 480), 0.0, 0.0, cv::INTER_AREA);
  return p;
}

// The heading step of eq. (25) toward the key image after `frames` frames of the same view (the
// zoom estimate moves by zoom_step per frame at most), registering `neighbours` neighbouring
// zooms per frame.
double heading_step(const ZoomPair& p, bool compensate, int frames, int neighbours = 1) {
  MiComparatorOptions options;
  options.zoom_compensation = compensate;
  options.zoom_neighbours = neighbours;
  const CameraIntrinsics camera = CameraIntrinsics::from_hfov(640, 480, 60.0);
  MiComparator comparator(camera, options);
  comparator.add_reference(p.key);
  double step = 0.0;
  for (int f = 0; f < frames; ++f) {
    comparator.set_current(p.current);
    (void)comparator.compare(0, RegistrationMode::kCoarse);
    const OmegaDerivatives d = comparator.omega_derivatives(0);
    EXPECT_TRUE(has_maximum(d));
    step = newton_step(d);
  }
  return step;
}

TEST(ZoomHeading, CompensationRemovesTheBiasOfOneSidedTexture) {
  // Measured: coffee 0.023 rad -> 0.0005, astronaut 0.042 -> 0.0003; the right part of the
  // rocket photo is about symmetric (0.0018 -> 0), so it only has to stay unbiased.
  // Both with one neighbouring zoom per frame (the default) and with both.
  for (const std::string& photo : test::photo_names()) {
    const ZoomPair p = zoom_pair(photo);
    const double biased = heading_step(p, false, 12);
    for (const int neighbours : {1, 2}) {
      const double compensated = heading_step(p, true, 12, neighbours);
      if (photo != "photo_rocket.png") {
        // Without it the one-sided texture expands to the right: a heading error of a degree or
        // two.
        EXPECT_GT(std::abs(biased), 0.015) << photo;
        EXPECT_LT(std::abs(compensated), 0.1 * std::abs(biased)) << photo << ", " << neighbours;
      }
      EXPECT_LT(std::abs(compensated), 0.002)
          << photo << ", " << neighbours;  // a tenth of a degree
    }
  }
}

TEST(ZoomHeading, NoZoomLeavesTheHeadingAsItWas) {
  // The current image is the key image: the zoom stays at 1 (the lower bound) and the step is
  // the translation-only one.
  const cv::Mat key = test::window(test::load_photo("photo_coffee.png"), 40.0, 30.0);
  const ZoomPair same{key, key};
  // The zoom path registers again (from another start), so the translation may differ in its
  // last digits: 1e-5 rad is 0.0006 degrees.
  EXPECT_NEAR(heading_step(same, true, 5), heading_step(same, false, 5), 1e-5);
}

TEST(ZoomHeading, NeighboursPerFrameAreOneOrTwo) {
  const CameraIntrinsics camera = CameraIntrinsics::from_hfov(640, 480, 60.0);
  for (const int neighbours : {0, 3}) {
    MiComparatorOptions options;
    options.zoom_neighbours = neighbours;
    EXPECT_THROW(MiComparator(camera, options), InputError) << neighbours;
  }
}

}  // namespace
}  // namespace minav::navigation
