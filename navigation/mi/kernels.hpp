#pragma once
// Internal evaluation kernels: joint histograms of a prepared reference level against a current
// image, with first and second derivative histograms. Used by mutual_information.cpp and
// registration.cpp; exposed for the tests.

#include <cstdint>
#include <vector>

#include "navigation/mi/mutual_information.hpp"
#include "navigation/mi/parzen.hpp"

namespace minav::navigation::internal {

/// Histogram buffers reused across evaluations (sized once for a number of bins).
struct HistogramScratch {
  std::vector<float> table;          ///< (reference code rank, current bin) table, float sums.
  std::vector<double> table_d;       ///< The same table, double totals.
  std::vector<double> total;         ///< Padded joint histogram and derivatives (cells x stride).
  std::vector<double> columns;       ///< The same, laid out row x stride x column (expansion).
  std::vector<float> column_weight;  ///< Border weight per column.
  std::vector<float> row_tmp;        ///< Vertically interpolated row (width + 3).
  std::vector<int> row_cells;        ///< Table offsets of its pixels.
  std::vector<float> row_weights;    ///< Its 4 B-spline weights per pixel.
  /// Sizes the buffers (first use only) for `stride` values per histogram cell and `values` per
  /// table entry, and zeroes the histogram `total`. `table` stays zero between evaluations (each
  /// kernel clears what it used); each kernel overwrites `table_d`.
  void ensure(int bins, int stride, int values);
  /// Sizes the row buffers for rows of `width` pixels (first use only).
  void ensure_rows(int width);
};

/// Parzen weights of the reference per gray code c (v = c (bins - 1) / 255, eq. 7): base bin a0
/// and the 4 cubic B-spline weights with their first and second derivatives (eq. 13-15).
struct CodeTable {
  int a0[256];
  double w[256][4], d[256][4], d2[256][4];
  explicit CodeTable(int bins);
};

/// The table for `bins` (built once per thread).
const CodeTable& code_table(int bins);

/// Result of one evaluation with K = 2 parameters (translation) or K = 1 (rotation).
struct Evaluation {
  double mi = 0.0;
  double gradient[2] = {0.0, 0.0};
  double hessian[4] = {0.0, 0.0, 0.0, 0.0};  ///< Row-major K x K.
  double count = 0.0;                        ///< Valid samples.
};

/// What an evaluation computes.
enum class Order {
  kValue = 0,
  kGradient = 1,
  kHessian = 2,
  /// The Hessian with its second-order histograms (eq. 12's H_p terms and L_p^T L_p's phi''
  /// part) from every other row, scaled to all samples; MI, gradient and the marginals from all
  /// rows. About the cost of a gradient plus half a Hessian: for the Newton metric at full
  /// resolution, where the fixed point (zero gradient) stays that of all pixels.
  kHessianHalfRows = 3,
};

/// Width of the soft border, in pixels of a level: a sample whose position s in the current image
/// lies outside [0, size - 1] by d < kTaperPx still counts, with weight smoothstep(1 - d /
/// kTaperPx) (its taps read the replicated border). So the MI of a shifted image varies
/// continuously with the shift, and at integer shifts only true pixels count.
inline constexpr float kTaperPx = 3.0f;
/// Replicated border around a current image, enough for the taps of the soft border.
inline constexpr int kPadPx = 6;

/// Border weight of a sample at coordinate s of an axis with `size` pixels (1 inside).
float border_weight(float s, int size);

/// A scaled current image with kPadPx of replicated border on each side.
struct PaddedImage {
  cv::Mat buffer;  ///< CV_32F, (rows + 2 pad) x (cols + 2 pad).
  [[nodiscard]] const float* origin() const { return buffer.ptr<float>(kPadPx) + kPadPx; }
  [[nodiscard]] ptrdiff_t stride() const { return static_cast<ptrdiff_t>(buffer.step1()); }
};

/// Pads a scaled (CV_32F) image by kPadPx with replicated borders (reuses out's buffer).
void pad_image(const cv::Mat& scaled, PaddedImage& out);

/// MI of `ref` (a prepared level) against a current image `cur` of the same size (scaled
/// intensities, padded), the current content moved by (tx, ty) pixels of that level: sampled at
/// x - t by cubic convolution, samples weighted by border_weight(). With order > kValue also the
/// derivatives w.r.t. delta of MI(cur(x - t), ref(x + delta)) at delta = 0 (the change of the
/// sample domain is not differentiated). `row_step` > 1 uses every row_step-th row only.
void evaluate_translation(const ReferenceImage::Level& ref, int bins, const PaddedImage& cur,
                          double tx, double ty, Order order, int row_step,
                          HistogramScratch& scratch, Evaluation& out);

/// MI of `ref` against `cur` (scaled intensities, same size) and its derivatives w.r.t. the
/// robot rotation theta with the key warped by -theta (eq. 22-23; see mutual_information.hpp),
/// from the per-pixel terms ref.rot_j / ref.rot_s. The current image is either `cur8` (8-bit,
/// when not null) or `cur` (scaled float intensities).
void evaluate_rotation(const ReferenceImage::Level& ref, int bins, const float* cur,
                       const uint8_t* cur8, HistogramScratch& scratch, Evaluation& out);

/// Hessians at alignment of a prepared level against itself, both sides taken from the gray
/// codes (exact at level 0 of an 8-bit image): d2 MI(ref, ref(x + delta)) / d delta2 at 0
/// (row-major 2 x 2 into `translation`), and when `rotation` is not null and ref.rot_j / rot_s
/// are filled, d2 MI(ref, ref warped by -theta) / d theta2 at 0. Per gray code sums, then the
/// Parzen spreading (no per-pixel histogram work).
void alignment_hessians(const ReferenceImage::Level& ref, int bins, double* translation,
                        double* rotation);

/// MI of two scaled-intensity arrays of n samples, sample i weighted by weight[i] (all 1 when
/// weight is null). Used by the finite-difference tests as "the MI itself", with no image model.
/// Computed in double precision from scratch (no tables, no float partial sums).
double mi_of_values(const double* ref, const double* cur, const double* weight, int n, int bins);

/// Converts an 8-bit image to scaled float intensities v = I (bins - 1) / 255 (eq. 7).
void scale_image(const cv::Mat& gray8, int bins, cv::Mat& scaled);

/// Throws std::invalid_argument unless `image` is a non-empty CV_8UC1 image.
void check_gray8(const cv::Mat& image, const char* name);

/// Throws std::invalid_argument unless bins is in [2, 64].
void check_bins(int bins);

}  // namespace minav::navigation::internal
