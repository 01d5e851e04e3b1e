// A robot's own software linking the navigation stack from an installed minav.
#include <cstdio>
#include <opencv2/core.hpp>

#include "navigation/camera_intrinsics.hpp"
#include "navigation/mi/mutual_information.hpp"

int main() {
  const auto k = minav::navigation::CameraIntrinsics::from_hfov(640, 480, 60.0);
  if (!(k.fx > 554.0 && k.fx < 555.0)) {
    std::printf("unexpected focal length %f\n", k.fx);
    return 1;
  }
  // MI of an image with itself exceeds MI with an unrelated image.
  cv::Mat a(48, 64, CV_8UC1), b(48, 64, CV_8UC1);
  cv::randu(a, 0, 256);
  cv::randu(b, 0, 256);
  const double self = minav::navigation::mutual_information(a, a);
  const double other = minav::navigation::mutual_information(a, b);
  if (!(self > other)) {
    std::printf("MI(a, a) = %f is not above MI(a, b) = %f\n", self, other);
    return 1;
  }
  std::printf("consumer ok\n");
  return 0;
}
