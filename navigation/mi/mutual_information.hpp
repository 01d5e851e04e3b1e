#pragma once
// Mutual information of two 8-bit gray images with Parzen (cubic B-spline) histograms, and its
// analytic derivatives (paper section II.B and II.F, eq. 1-7 and 11-17, 22-23).
//
// Conventions used everywhere in navigation/mi and navigation/registration:
// - Intensities are scaled to `bins` levels, v = I * (bins - 1) / 255 (eq. 7), and each sample is
//   spread over 4 neighbouring bins by the cubic B-spline (the paper's "fourth order" spline).
//   The histogram is padded (bins + 3 entries per axis) so pixels at the first or last level keep
//   their full kernel support; probabilities are normalized by the number of valid (in-image)
//   samples; log terms are skipped where a probability is zero.
// - Derivatives are carried by the REFERENCE (key) image, inverse-compositional style: its
//   gradients and second derivatives are precomputed once (ReferenceImage) and reused against
//   every camera frame. Only the current image is re-binned at each call.
// - Rotation sign: theta (or omega) is a rotation of the robot about its z axis (up), positive to
//   the left. Turning left moves image content to the RIGHT. The derivatives returned by
//   ReferenceImage::rotation_derivatives() are those of MI(I_cur after the robot turns by theta,
//   I_key) at theta = 0, computed inverse-compositionally as MI(I_cur, I_key warped by -theta).
//   So omega = -lambda * gradient / hessian (eq. 25) turns the robot toward the MI maximum when
//   hessian < 0 (the caller must check the sign of hessian).

#include <Eigen/Core>
#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <opencv2/core/mat.hpp>
#include <span>
#include <vector>

#include "navigation/camera_intrinsics.hpp"
#include "navigation/mi/arena.hpp"

namespace minav::navigation {

/// Default number of histogram bins N_c (the paper uses 8).
inline constexpr int kDefaultBins = 8;

/// MI value of `current` and `reference` (eq. 1-6 with the Parzen window of eq. 13), in nats.
/// Both must be 8-bit single-channel images of equal size; throws std::invalid_argument otherwise.
/// `bins` must be in [2, 64].
[[nodiscard]] double mutual_information(const cv::Mat& current, const cv::Mat& reference,
                                        int bins = kDefaultBins);

/// MI of `current` translated by (tx, ty) pixels against `reference`: the current image is
/// sampled at x - t by cubic convolution (Keys), i.e. its content moved by +t (right, down), and
/// only pixels whose sample lies inside the current image count (normalization by valid samples).
/// With the registration sign convention, MI is maximal at the t returned by
/// register_translation(current, reference).
[[nodiscard]] double mutual_information_shifted(const cv::Mat& current, const cv::Mat& reference,
                                                double tx, double ty, int bins = kDefaultBins);

/// MI(I, I) with the same Parzen joint histogram as mutual_information(), so that
/// normalized_mutual_information(I, I) == 1 exactly. Because the kernel spreads the diagonal of the
/// joint histogram, it is slightly below the Parzen entropy H(I) (see entropy()).
[[nodiscard]] double self_mutual_information(const cv::Mat& image, int bins = kDefaultBins);

/// Parzen entropy H(I) of eq. (2) and (5), in nats.
[[nodiscard]] double entropy(const cv::Mat& image, int bins = kDefaultBins);

/// Normalized MI used by the switching rule: MI(current, reference) / MI(current, current), in
/// [0, ~1]. Returns 0 for a constant current image (MI(I, I) = 0).
[[nodiscard]] double normalized_mutual_information(const cv::Mat& current, const cv::Mat& reference,
                                                   int bins = kDefaultBins);

/// MI and its derivatives with respect to the robot's rotation (a scalar).
struct RotationDerivatives {
  double mi = 0.0;        ///< MI(current, key) in nats.
  double gradient = 0.0;  ///< L_MIw of eq. (11) with eq. (22): dMI/dtheta, per radian.
  double hessian = 0.0;   ///< H_MIw of eq. (12) with eq. (22-23): d2MI/dtheta2, per rad^2.
  /// The Hessian at alignment, d2 MI(key, key warped by theta)/dtheta2 at 0 (precomputed, always
  /// < 0 on a textured key). The exact `hessian` is negative only within about a pixel of the
  /// maximum at that level (MI peaks are cusp-like on natural images); farther away it turns
  /// positive while `gradient` still points to the maximum. omega = -lambda gradient /
  /// reference_hessian (the constant interaction matrix at the desired pose, as in classical
  /// IBVS) keeps the right sign over the whole basin of the gradient.
  double reference_hessian = 0.0;
};

/// MI and its derivatives with respect to a 2-D translation (pixels).
struct TranslationDerivatives {
  double mi = 0.0;
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();  ///< dMI/dt, t = (tx, ty) in pixels.
  Eigen::Matrix2d hessian = Eigen::Matrix2d::Zero();   ///< d2MI/dt2, per pixel^2.
};

/// Parameters of a prepared reference image (immutable once built).
struct ReferenceOptions {
  int bins = kDefaultBins;  ///< Histogram bins N_c, in [2, 64].
  int levels = 3;           ///< Pyramid levels (level 0 = full resolution), in [1, 8].
  /// The only pyramid level that stores the per-pixel ω derivatives of eq. (16-17) (8 bytes per
  /// pixel), where rotation_derivatives() can then be evaluated; kAllLevels: every level,
  /// kNoLevel: none.
  int rotation_level = kAllLevels;
  /// A level in [0, levels) whose five derivative arrays (20 bytes per pixel) are made on first
  /// use and dropped by ReferenceImage::release_transient_derivatives(), to be made again when
  /// needed: a key image that registrations read at that level only for a while (the newest key
  /// image of the mapping, the initial localization, the key images ahead of the robot in the
  /// repeat) then holds them only meanwhile. At level 0 it replaces the made-once-on-first-use
  /// arrays of level(). kNoLevel: none. Ignored where the arrays could not be rebuilt from the
  /// codes alone (see ReferenceImage::level()) or where the level is the rotation level.
  int transient_level = kNoLevel;
  static constexpr int kAllLevels = -1;
  static constexpr int kNoLevel = -2;
};

/// A reference (key) image with everything that does not depend on the current image
/// precomputed once per pyramid level: scaled intensities, bin indices, first and second image
/// derivatives, and (when intrinsics are given) the normalized coordinates for eq. (22-23).
/// Build it once per key image and reuse it against every camera frame; it is immutable and may be
/// shared between threads. Level l has size ceil(w / 2^l) x ceil(h / 2^l) (cv::pyrDown).
class ReferenceImage {
 public:
  /// Prepares `reference` (8-bit, 1 channel). `intrinsics` describe level 0 (its width and height
  /// must match the image); they are only needed by rotation_derivatives(). Throws
  /// std::invalid_argument for an empty or non-8-bit image or out-of-range options.
  ReferenceImage(const cv::Mat& reference, const ReferenceOptions& options = {});
  ReferenceImage(const cv::Mat& reference, const CameraIntrinsics& intrinsics,
                 const ReferenceOptions& options = {});

  [[nodiscard]] int width() const;
  [[nodiscard]] int height() const;
  [[nodiscard]] const ReferenceOptions& options() const { return options_; }
  [[nodiscard]] bool has_intrinsics() const { return has_intrinsics_; }

  /// MI(reference, reference) at full resolution (cached at construction).
  [[nodiscard]] double self_mi() const { return self_mi_; }

  /// MI of `current` (same size as the reference) with this reference, its content moved by t
  /// as in mutual_information_shifted(), evaluated at pyramid `level`.
  [[nodiscard]] double mi(const cv::Mat& current, double tx = 0.0, double ty = 0.0,
                          int level = 0) const;

  /// MI, gradient and Hessian w.r.t. the robot rotation theta (eq. 11-17 with L and H of
  /// eq. 22-23, x and y normalized by the intrinsics of `level`), see the header comment for the
  /// sign. All Hessian terms are kept (exact second derivative of the Parzen MI, checked against
  /// finite differences): the term sum_ij L_p^T L_p / p_ij - sum_i L_pi^T L_pi / p_i (the
  /// Gauss-Newton-like part, written L_p^T L_p (1/p_ij - 1/p_i) in eq. 12) is positive
  /// semi-definite (Cauchy-Schwarz) and alone would give the wrong sign; the negative curvature
  /// at the maximum comes from the H_p term, which includes the second image derivatives.
  /// Evaluating at a coarser `level` widens the basin of the omega law. Needs intrinsics.
  /// `current` is either full resolution or already the size of `level`.
  [[nodiscard]] RotationDerivatives rotation_derivatives(const cv::Mat& current,
                                                         int level = 0) const;

  /// MI, gradient and Hessian of delta -> MI(current shifted by t, reference shifted by -delta)
  /// at delta = 0, i.e. the derivatives of MI w.r.t. the translation t (first order exact,
  /// inverse compositional), at pyramid `level` (t in pixels of that level).
  [[nodiscard]] TranslationDerivatives translation_derivatives(const cv::Mat& current, double tx,
                                                               double ty, int level = 0) const;

  /// Implementation data of one pyramid level (public for the registration code and tests). The
  /// per-pixel arrays live in the reference's one block of memory (internal::PixelArena).
  struct Level {
    int width = 0;
    int height = 0;
    /// Gray code of each pixel: the intensity scaled to [0, bins - 1] (v) rounded to the nearest
    /// of 256 levels, c = v 255 / (bins - 1) (exact at level 0 for an 8-bit image); the
    /// histograms use it.
    std::span<uint8_t> code;
    /// The distinct codes of the level in increasing order (code_count of them), and each code's
    /// position in that list (code_rank[c], meaningful for the codes present): the histogram
    /// kernels keep one table row per code present instead of one per possible code.
    std::array<uint8_t, 256> code_list{};
    std::array<uint8_t, 256> code_rank{};
    int code_count = 0;
    std::span<float> gx, gy;         ///< dv/du, dv/dv (central differences, pixels).
    std::span<float> gxx, gxy, gyy;  ///< Second derivatives of v.
    std::vector<float> xn, yn;       ///< Normalized coordinates per column / row (intrinsics).
    /// Per pixel dv/dtheta = grad v . L and d2v/dtheta2 = L^T (Hessian of v) L + grad v . H
    /// (eq. 16-17 with L, H of eq. 22-23 in pixels of this level; intrinsics only, and only at
    /// ReferenceOptions::rotation_level when that is set).
    std::span<float> rot_j, rot_s;
  };
  /// Level l with every array it stores. Level 0's derivative arrays (gx ... gyy, 20 of its 21
  /// bytes per pixel) are computed on the first call that needs them (from any thread), unless
  /// level 0 is the rotation level (or its codes are not the intensities, which no bin count in
  /// [2, 64] gives): MI values need only the codes, and a comparator whose registrations end at a
  /// coarser level never computes them. The transient level's arrays (transient_level, which may
  /// be level 0) are made here whenever they do not exist.
  [[nodiscard]] const Level& level(int l) const;
  /// Level l's size and codes only: its derivative spans may still be empty (level 0, see
  /// level()). For MI values and the exhaustive search, which read nothing else.
  [[nodiscard]] const Level& level_codes(int l) const { return levels_.at(static_cast<size_t>(l)); }
  /// Whether level 0's derivative arrays exist now (they are made on first use, see level()).
  [[nodiscard]] bool full_resolution_derivatives_ready() const;
  /// The transient level (ReferenceOptions::transient_level) in effect, or kNoLevel.
  [[nodiscard]] int transient_level() const {
    return transient_ ? options_.transient_level : ReferenceOptions::kNoLevel;
  }
  /// Whether the transient level's derivative arrays exist now.
  [[nodiscard]] bool transient_derivatives_ready() const;
  /// Drops the transient level's derivative arrays (their memory goes back to the arena cache,
  /// for the next reference); level() makes them again, the same values. Not while another thread
  /// uses this reference: a Level it holds would lose its arrays.
  void release_transient_derivatives() const;
  /// Hessian at alignment of MI(ref, ref(x + delta)) w.r.t. delta (pixels of level l), both
  /// sides binned from the gray codes (exact at level 0 of an 8-bit image). Computed on the
  /// first call for a level (from any thread), then kept: the registration needs it only where
  /// the exact Hessian is not negative definite, so most references never compute it.
  [[nodiscard]] const Eigen::Matrix2d& self_translation_hessian(int l) const;
  /// Hessian at alignment w.r.t. theta at level l (gray codes on both sides as above; 0 at a
  /// level without the ω derivatives), see RotationDerivatives. Computed like the above.
  [[nodiscard]] double self_rotation_hessian(int l) const;
  /// Levels stored: options().levels, plus coarser ones down to about 96 px wide that serve the
  /// registration's exhaustive search (the mi() and derivative functions accept any of them).
  [[nodiscard]] int stored_levels() const { return static_cast<int>(levels_.size()); }
  /// The coarsest stored level (where the registration search runs).
  [[nodiscard]] int search_level() const { return search_level_; }
  /// How many levels a reference `width` pixels wide stores with `levels` pyramid levels.
  [[nodiscard]] static int stored_levels_for(int width, int levels);

 private:
  void build(const cv::Mat& reference);
  ReferenceOptions options_;
  CameraIntrinsics intrinsics_;
  bool has_intrinsics_ = false;
  internal::PixelArena arena_;  // the per-pixel arrays of every level
  std::vector<Level> levels_;
  // The Hessians at alignment of each level, computed on first use.
  struct AlignmentHessians {
    std::once_flag once;
    Eigen::Matrix2d translation = Eigen::Matrix2d::Zero();
    double rotation = 0.0;
  };
  const AlignmentHessians& alignment(int l) const;
  std::unique_ptr<AlignmentHessians[]> alignment_;
  // Level 0's derivative arrays when they are made on first use (null: made with the others).
  struct DeferredDerivatives {
    std::once_flag once;
    std::atomic<bool> ready{false};
    internal::PixelArena arena;
  };
  std::unique_ptr<DeferredDerivatives> deferred_;
  // The transient level's derivative arrays while they exist (null: no transient level).
  struct TransientDerivatives {
    std::mutex mutex;
    bool ready = false;
    internal::PixelArena arena;
  };
  std::unique_ptr<TransientDerivatives> transient_;
  void make_transient_derivatives() const;  // with transient_->mutex held
  // Level l's five derivative arrays made again from level 0's codes, in a new block.
  [[nodiscard]] internal::PixelArena rebuild_derivatives(int l) const;
  double self_mi_ = 0.0;
  int search_level_ = 0;
};

/// One-shot helper: rotation derivatives of MI(current, key) (prepares the key; for repeated use
/// build a ReferenceImage once instead).
[[nodiscard]] RotationDerivatives rotation_derivatives(const cv::Mat& current, const cv::Mat& key,
                                                       const CameraIntrinsics& intrinsics,
                                                       int bins = kDefaultBins);

}  // namespace minav::navigation
