#pragma once
// A ViSP-free interface to ViSP's MI template tracker, so the ViSP headers (which do not compile
// as C++20) stay in one C++17 translation unit.

namespace minav::bench {

struct VispResult {
  double tx = 0.0;  ///< Template (image a) point x maps to x + (tx, ty) in image b.
  double ty = 0.0;
};

/// vpTemplateTrackerMIInverseCompositional with vpTemplateTrackerWarpTranslation: template = a
/// inside a 24 px margin, tracked into b from p = 0; cubic B-spline (BSPLINE_FOURTH_ORDER), `bins`
/// bins, `levels` pyramid levels down to full resolution, sampling 1 x 1.
VispResult visp_register(const unsigned char* a, const unsigned char* b, int width, int height,
                         int bins, int levels);

}  // namespace minav::bench
