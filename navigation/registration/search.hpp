#pragma once
// Internal: the exhaustive integer-translation search that starts a fine registration (a coarse
// pyramid level, about 80 px wide). Shared by registration.cpp and the tests.

#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "navigation/mi/mutual_information.hpp"

namespace minav::navigation::internal {

/// Gray levels of the search's joint histogram: the reference codes and the current image of the
/// search level are quantized to this many levels, pairs of levels are counted per shift, and the
/// Parzen window of eq. (13) spreads the kSearchLevels^2 counts over the bins afterwards. The
/// quantization (about a quarter of a bin at 8 bins) only blurs the MI it ranks the shifts by.
inline constexpr int kSearchLevels = 32;

/// Buffers of the search, sized on first use.
struct SearchScratch {
  std::vector<uint16_t> ref_q;   ///< kSearchLevels x quantized reference code per pixel.
  std::vector<uint8_t> cur_q;    ///< Quantized current intensity per pixel.
  std::vector<uint32_t> counts;  ///< kSearchLevels^2 pair counts.
  std::vector<double> spread;    ///< Counts spread over the current bins (kSearchLevels x padded).
  std::vector<double> mi;        ///< MI per shift of the grid, row-major.
};

/// The best integer shift of the grid and a sub-pixel estimate around it.
struct SearchResult {
  double tx = 0.0;  ///< Pixels of the searched level (sub-pixel: parabola through the neighbours).
  double ty = 0.0;
  double mi = -1.0;  ///< The (quantized) MI at the best integer shift; -1 if no shift qualified.
};

/// MI of ref(x) and cur(x - t) for every integer t in [cx - rx, cx + rx] x [cy - ry, cy + ry] of a
/// level (`cur_scaled`: the current image at that level, CV_32F scaled intensities, same size),
/// over the overlap only; shifts whose overlap is below a quarter of the image do not qualify (a
/// sliver cannot win by chance). Returns the best shift, refined by a parabola through its
/// neighbours' MI along each axis (clamped to half a pixel). No allocation after the first call.
SearchResult search_integer_shifts(const ReferenceImage::Level& ref, int bins,
                                   const cv::Mat& cur_scaled, int cx, int cy, int rx, int ry,
                                   SearchScratch& scratch);

}  // namespace minav::navigation::internal
