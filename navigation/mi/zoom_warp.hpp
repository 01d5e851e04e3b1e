#pragma once

#include <opencv2/core.hpp>

namespace minav::navigation::internal {

/// cv::warpAffine(src, dst, m, src.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE), the same
/// bytes, for a map without rotation or shear (m(0, 1) = m(1, 0) = 0: a zoom and a shift, what the
/// key-image tracking warps with) on an 8-bit one-channel image, about three times faster at
/// 160 x 120 (bench_mi BM_ZoomWarp).
///
/// Why it can be exact: OpenCV inverts m, rounds each destination pixel's source position to
/// 1/32 pixel in fixed point, and blends the four neighbours with integer weights that are the
/// products of the two axes' 1/32 weights (times 32; the one exception, the weights of a source
/// position on a pixel, gives that pixel's value all the same), with indices clamped at the border.
/// Without rotation or shear the column position depends on x only and the row position on y
/// only, so each row is a blend of two source rows followed by a blend of two columns, in
/// integers, with no rounding before the last shift. Any other map or image type goes to
/// cv::warpAffine itself. `dst` must not share memory with `src`.
void warp_axis_aligned(const cv::Mat& src, cv::Mat& dst, const cv::Matx23d& m);

/// The affine map of a zoom by `zoom` about (cx, cy) followed by a shift (tx, ty): content at p in
/// the source lands at zoom (p - c) + c + t.
inline cv::Matx23d zoom_shift(double zoom, double cx, double cy, double tx, double ty) {
  return cv::Matx23d(zoom, 0.0, (1.0 - zoom) * cx + tx, 0.0, zoom, (1.0 - zoom) * cy + ty);
}

}  // namespace minav::navigation::internal
