#include "core/camera_intrinsics.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "core/error.hpp"

namespace minav {

CameraIntrinsics CameraIntrinsics::from_hfov(int width, int height, double hfov_deg) {
  if (!(hfov_deg > 0.0 && hfov_deg < 180.0)) {
    throw InputError("hfov_deg: expected a value in (0, 180), got " + number_text(hfov_deg));
  }
  CameraIntrinsics k;
  k.width = width;
  k.height = height;
  k.fx = 0.5 * width / std::tan(0.5 * hfov_deg * std::numbers::pi / 180.0);
  k.fy = k.fx;
  // Pixel centres are at integer coordinates, so the image centre is at (w - 1) / 2.
  k.cx = 0.5 * (width - 1);
  k.cy = 0.5 * (height - 1);
  k.validate();
  return k;
}

CameraIntrinsics CameraIntrinsics::scaled(double factor) const {
  CameraIntrinsics k = *this;
  k.width = static_cast<int>(std::lround(width * factor));
  k.height = static_cast<int>(std::lround(height * factor));
  k.fx = fx * factor;
  k.fy = fy * factor;
  // Keep pixel-centre conventions consistent: centre (c + 0.5) scales, then shift back.
  k.cx = (cx + 0.5) * factor - 0.5;
  k.cy = (cy + 0.5) * factor - 0.5;
  return k;
}

void CameraIntrinsics::validate() const {
  if (width <= 0 || height <= 0 || width > 8192 || height > 8192) {
    throw InputError("camera: expected a width and height in [1, 8192], got " +
                     std::to_string(width) + " x " + std::to_string(height));
  }
  // 0.07 px is a 16 px wide image with a 179 degree field of view, the widest a scenario has.
  if (!(fx >= 0.01 && fx <= 1e6) || !(fy >= 0.01 && fy <= 1e6)) {
    throw InputError("camera: expected focal lengths fx, fy in [0.01, 1e6] pixels, got " +
                     number_text(fx) + ", " + number_text(fy));
  }
  if (!(cx >= 0.0 && cx <= width) || !(cy >= 0.0 && cy <= height)) {
    throw InputError(
        "camera: expected the principal point cx, cy inside the image (0..width, 0..height), "
        "got " +
        number_text(cx) + ", " + number_text(cy));
  }
}

}  // namespace minav
