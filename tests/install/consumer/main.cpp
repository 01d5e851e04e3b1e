// A robot's own software linking the navigation stack from an installed minav.
#include <cstdio>

#include "navigation/camera_intrinsics.hpp"

int main() {
  const auto k = minav::navigation::CameraIntrinsics::from_hfov(640, 480, 60.0);
  if (!(k.fx > 554.0 && k.fx < 555.0)) {
    std::printf("unexpected focal length %f\n", k.fx);
    return 1;
  }
  std::printf("consumer ok\n");
  return 0;
}
