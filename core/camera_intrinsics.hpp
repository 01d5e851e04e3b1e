#pragma once

namespace minav {

/// Pinhole intrinsics in pixels, shared by the renderer and the navigation stack. Pixel (u, v) has
/// normalized coordinates x = (u - cx) / fx, y = (v - cy) / fy (u right, v down), the coordinates
/// the interaction matrices of eq. (22-23) use.
struct CameraIntrinsics {
  int width = 640;
  int height = 480;
  double fx = 0.0;
  double fy = 0.0;
  double cx = 0.0;
  double cy = 0.0;

  /// Square pixels, principal point at the image centre, horizontal field of view in degrees.
  [[nodiscard]] static CameraIntrinsics from_hfov(int width, int height, double hfov_deg);

  /// The same camera for an image scaled by `factor` (0.5 for one pyramid level down).
  [[nodiscard]] CameraIntrinsics scaled(double factor) const;

  /// Throws minav::InputError when the intrinsics are not usable (size outside [1, 8192],
  /// non-positive focal).
  void validate() const;

  friend bool operator==(const CameraIntrinsics&, const CameraIntrinsics&) = default;
};

}  // namespace minav
