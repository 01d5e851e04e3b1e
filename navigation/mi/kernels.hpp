#pragma once
// Internal evaluation kernels: joint histograms of a prepared reference level against a current
// image, with first and second derivative histograms. Used by mutual_information.cpp and
// registration.cpp; exposed for the tests.

#include <vector>

#include "navigation/mi/mutual_information.hpp"
#include "navigation/mi/parzen.hpp"

namespace minav::navigation::internal {

/// Histogram buffers reused across evaluations (sized once for a number of bins).
struct HistogramScratch {
  std::vector<float> row;     ///< Per-row float partial sums (cells x stride).
  std::vector<double> total;  ///< Double totals.
  void ensure(int bins, int stride);
};

/// Result of one evaluation with K = 2 parameters (translation) or K = 1 (rotation).
struct Evaluation {
  double mi = 0.0;
  double gradient[2] = {0.0, 0.0};
  double hessian[4] = {0.0, 0.0, 0.0, 0.0};  ///< Row-major K x K.
  double count = 0.0;                        ///< Valid samples.
};

/// What an evaluation computes.
enum class Order { kValue = 0, kGradient = 1, kHessian = 2 };

/// MI of `ref` (a prepared level) against a current image `cur` of the same size, given as scaled
/// intensities (float, row-major, v in [0, bins - 1]), the current content moved by (tx, ty)
/// pixels of that level (sampled bilinearly at x - t). With order > kValue also the derivatives
/// w.r.t. delta of MI(cur(x - t), ref(x + delta)) at delta = 0. `row_step` > 1 uses every
/// row_step-th row only (a subsampled, cheaper evaluation).
void evaluate_translation(const ReferenceImage::Level& ref, int bins, const float* cur, double tx,
                          double ty, Order order, int row_step, HistogramScratch& scratch,
                          Evaluation& out);

/// MI of `ref` against `cur` (scaled intensities, same size) and its derivatives w.r.t. the
/// robot rotation theta with the key warped by -theta (eq. 22-23; see mutual_information.hpp).
/// fx, fy are the focal lengths of that level; ref.xn / ref.yn hold the normalized coordinates.
void evaluate_rotation(const ReferenceImage::Level& ref, int bins, const float* cur, double fx,
                       double fy, HistogramScratch& scratch, Evaluation& out);

/// MI of two scaled-intensity arrays (n samples; a sample counts where mask is null or nonzero).
/// Used by the finite-difference tests as "the MI itself", with no image model.
/// Computed in double precision from scratch (no tables, no float partial sums).
double mi_of_values(const double* ref, const double* cur, const unsigned char* mask, int n,
                    int bins);

/// Converts an 8-bit image to scaled float intensities v = I (bins - 1) / 255 (eq. 7).
void scale_image(const cv::Mat& gray8, int bins, cv::Mat& scaled);

/// Throws std::invalid_argument unless `image` is a non-empty CV_8UC1 image.
void check_gray8(const cv::Mat& image, const char* name);

/// Throws std::invalid_argument unless bins is in [2, 64].
void check_bins(int bins);

}  // namespace minav::navigation::internal
