// The zoom warp of the key-image tracking gives cv::warpAffine's bytes.
#include "navigation/mi/zoom_warp.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>
#include <sstream>
#include <string>

namespace {

using minav::navigation::internal::warp_axis_aligned;
using minav::navigation::internal::zoom_shift;  // the map the comparator warps with

cv::Mat reference_warp(const cv::Mat& src, const cv::Matx23d& m) {
  cv::Mat out;
  cv::warpAffine(src, out, m, src.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return out;
}

// The first differing pixel, or "" when the images are equal.
std::string first_difference(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type())
    return "size or type differs";
  for (int y = 0; y < a.rows; ++y) {
    for (int x = 0; x < a.cols; ++x) {
      if (a.at<uchar>(y, x) != b.at<uchar>(y, x)) {
        std::ostringstream s;
        s << "(" << x << ", " << y << "): " << int{a.at<uchar>(y, x)} << " vs "
          << int{b.at<uchar>(y, x)};
        return s.str();
      }
    }
  }
  return "";
}

cv::Mat noise(int w, int h, unsigned seed) {
  cv::Mat image(h, w, CV_8UC1);
  cv::RNG rng(seed);
  rng.fill(image, cv::RNG::UNIFORM, 0, 256);
  return image;
}

TEST(ZoomWarp, EqualsWarpAffineOnTheTrackingZooms) {
  // The zooms the tracking uses (1.02^k in [1, 2]) and the shifts of a registration, on the
  // reduced and the omega-level image sizes.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> shift(-30.0, 30.0);
  for (const cv::Size size : {cv::Size(160, 120), cv::Size(80, 60), cv::Size(161, 121)}) {
    const cv::Mat src = noise(size.width, size.height, 11);
    const double cx = 0.5 * (size.width - 1);
    const double cy = 0.5 * (size.height - 1);
    for (int k = 0; k <= 36; ++k) {
      const double zoom = std::pow(1.02, k);
      for (int trial = 0; trial < 4; ++trial) {
        const double tx = trial == 0 ? 0.0 : shift(rng);
        const double ty = trial == 0 ? 0.0 : shift(rng) / 3.0;
        const cv::Matx23d m = zoom_shift(zoom, cx, cy, tx, ty);
        cv::Mat out;
        warp_axis_aligned(src, out, m);
        ASSERT_EQ(first_difference(out, reference_warp(src, m)), "")
            << size << " zoom " << zoom << " shift " << tx << ", " << ty;
      }
    }
  }
}

TEST(ZoomWarp, EqualsWarpAffineForEverySubpixelPhaseAndFarOutside) {
  // Pure shifts by i/32 and j/32 of a pixel reach every pair of fixed-point weights, including
  // the one on a pixel; shifts past the image edge take the replicated border alone.
  const cv::Mat src = noise(37, 23, 5);
  for (int i = 0; i < 32; ++i) {
    for (int j = 0; j < 32; ++j) {
      for (const double far : {0.0, 3.0, -41.0, 60.0}) {
        const cv::Matx23d m(1.0, 0.0, i / 32.0 + far, 0.0, 1.0, -j / 32.0 - far / 2.0);
        cv::Mat out;
        warp_axis_aligned(src, out, m);
        ASSERT_EQ(first_difference(out, reference_warp(src, m)), "")
            << "phase " << i << ", " << j << " offset " << far;
      }
    }
  }
}

TEST(ZoomWarp, EqualsWarpAffineForOtherScalesAndTinyImages) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> scale(0.3, 3.0);
  std::uniform_real_distribution<double> offset(-20.0, 20.0);
  for (const cv::Size size : {cv::Size(1, 1), cv::Size(2, 1), cv::Size(1, 3), cv::Size(2, 2),
                              cv::Size(9, 7), cv::Size(64, 48)}) {
    const cv::Mat src = noise(size.width, size.height, 17);
    for (int trial = 0; trial < 50; ++trial) {
      const double sx = scale(rng) * (trial % 7 == 3 ? -1.0 : 1.0);  // mirrored now and then
      const cv::Matx23d m(sx, 0.0, offset(rng), 0.0, scale(rng), offset(rng));
      cv::Mat out;
      warp_axis_aligned(src, out, m);
      ASSERT_EQ(first_difference(out, reference_warp(src, m)), "") << size << " trial " << trial;
    }
  }
}

TEST(ZoomWarp, OtherMapsAndTypesGoToWarpAffine) {
  const cv::Mat src = noise(40, 30, 9);
  const cv::Matx23d rotation(0.99, -0.05, 1.0, 0.05, 0.99, -2.0);
  cv::Mat out;
  warp_axis_aligned(src, out, rotation);
  EXPECT_EQ(first_difference(out, reference_warp(src, rotation)), "");
  cv::Mat color;
  cv::cvtColor(src, color, cv::COLOR_GRAY2BGR);
  const cv::Matx23d zoom = zoom_shift(1.1, 19.5, 14.5, 0.4, -0.7);
  warp_axis_aligned(color, out, zoom);
  cv::Mat expected;
  cv::warpAffine(color, expected, zoom, color.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  EXPECT_EQ(cv::norm(out, expected, cv::NORM_INF), 0.0);
}

}  // namespace
