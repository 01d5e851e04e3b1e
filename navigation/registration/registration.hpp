#pragma once
// Multi-scale registration of two images by maximization of mutual information over a 2-D
// translation (paper eq. 8-9).
//
// Sign convention: if image B is image A with its content moved by (+dx, +dy) pixels (right,
// down), i.e. B(u, v) = A(u - dx, v - dy), then register_translation(A, B) returns
// tx = +dx, ty = +dy. The first argument is the current image, the second the reference (key).
//
// Method: a pyramid of `levels` levels (cv::pyrDown; the last refinement is always at full
// resolution). First an optional exhaustive search over integer translations of a coarse level
// (about 80 px wide, below the Newton levels if need be) within +-search_x_px, +-search_y_px of
// the initial guess picks the start: it is what gives the +-64 px convergence domain (plain Newton
// reaches about +-16 px from zero at 2-4 levels). The search ranks the shifts by a cheap MI (the
// intensities of that level quantized to 32 levels, pair counts per shift, then the Parzen
// spreading) and refines the best one by a parabola through its neighbours. Then, from the
// search level (or the top level without search) down to full resolution, Newton steps on the
// exact Hessian of the Parzen MI (derivatives on the reference, inverse compositional, see
// navigation/mi/mutual_information.hpp): on the coarse levels the Hessian is recomputed at every
// trial point; on the two finest it is computed at the level's start and corrected by BFGS
// updates from the gradients of accepted steps (a full-resolution Hessian costs about twice a
// gradient). Where the exact Hessian is not negative definite (far from the maximum MI is convex
// along the cusp-like flanks of its peak), the reference's Hessian at alignment with an adaptive
// step gain serves instead, until the peak is near. A step that lowers MI is rejected and
// shortened to the maximum of the parabola through MI and its slope along the step. Steps are
// capped at 2 px of the level. Coarse levels stop at 0.05 px of their resolution; converged means
// the last level stopped on `tolerance_px` (full-resolution pixels: the Newton step is that short,
// or steps shortened below twice that length, and below 0.05 px of the level, still lowered MI)
// before max_iterations, at a point where the images share information: MI(reference,
// reference) at least 1e-3 nats and M̂I at least 0.1 % of it. A uniform image has no MI maximum to
// find (the steps vanish at once), so a registration with one never converges. The current image is
// sampled by cubic convolution, with a 3 px soft border so MI is continuous in the translation.

#include <opencv2/core/mat.hpp>
#include <vector>

#include "navigation/mi/kernels.hpp"
#include "navigation/mi/mutual_information.hpp"
#include "navigation/registration/search.hpp"

namespace minav::navigation {

/// Registration parameters. Use fine() for initial localization, coarse() for key-image
/// switching (a few iterations per level, no wide search: the previous frame's result is the
/// initial guess).
struct RegistrationOptions {
  int bins = kDefaultBins;     ///< Histogram bins N_c, in [2, 64].
  int levels = 3;              ///< Pyramid levels, in [1, 8]; refinement ends at full resolution.
  int max_iterations = 20;     ///< Newton iterations per level at most (>= 1).
  double tolerance_px = 0.01;  ///< Stop when a step is shorter (full-resolution pixels).
  /// The finest pyramid level refined, in [0, levels - 1]; 0 = full resolution. Above 0 the
  /// translation is that level's maximum (it stops at max(tolerance_px / 2^level, 0.05) px of
  /// the level) and `mi` is still taken at full resolution there: about a fifth of the cost of a
  /// full-resolution refinement, for uses that need M̂I but not a sub-pixel translation.
  int finest_level = 0;
  /// Half width of the exhaustive search at the top level, in full-resolution pixels around the
  /// initial guess (0 disables it). Horizontal and vertical.
  double search_x_px = 64.0;
  double search_y_px = 16.0;

  /// Localization: up to 20 iterations per level, search +-64 px horizontally, +-16 vertically.
  [[nodiscard]] static RegistrationOptions fine();
  /// Switching: up to 4 iterations per level, no search (start from the initial guess).
  [[nodiscard]] static RegistrationOptions coarse();
  /// Throws std::invalid_argument when a field is out of range.
  void validate() const;
};

/// A translation in full-resolution pixels (the registration sign convention above).
struct Translation {
  double tx = 0.0;
  double ty = 0.0;
};

/// Result of one registration.
struct RegistrationResult {
  double tx = 0.0;     ///< Pixels, content of `current` moved right to match the reference.
  double ty = 0.0;     ///< Pixels, down.
  double mi = 0.0;     ///< MI at (tx, ty) at full resolution, the M^I of eq. (9), nats.
  int iterations = 0;  ///< Newton iterations over all levels (search not counted).
  /// Last level stopped on tolerance_px before max_iterations, with MI(B, B) >= 1e-3 nats and M̂I
  /// at least 0.1 % of it (false with a uniform image: no maximum to find).
  bool converged = false;
};

/// Reusable scratch buffers (current-image pyramid, warped samples). Keep one per thread and pass
/// it to every call to avoid allocations; registration never allocates inside its iteration loop.
class RegistrationWorkspace {
 public:
  RegistrationWorkspace() = default;

  // Implementation detail: buffers sized on first use and reused.
  std::vector<cv::Mat> pyramid;               ///< Scaled float pyramid of the current image.
  std::vector<internal::PaddedImage> padded;  ///< The same levels with a replicated border.
  internal::HistogramScratch scratch;         ///< Joint and derivative histograms.
  internal::SearchScratch search;             ///< The exhaustive search's buffers.
};

/// Registers `current` (8-bit gray, same size as the reference) to a prepared `reference`.
/// options.bins and options.levels must not exceed what the reference was prepared with
/// (bins equal, levels <= reference levels); throws std::invalid_argument otherwise or when the
/// sizes differ. `initial_guess` is in full-resolution pixels.
[[nodiscard]] RegistrationResult register_translation(const cv::Mat& current,
                                                      const ReferenceImage& reference,
                                                      const RegistrationOptions& options = {},
                                                      const Translation& initial_guess = {},
                                                      RegistrationWorkspace* workspace = nullptr);

/// One-shot overload: prepares the reference, then registers.
[[nodiscard]] RegistrationResult register_translation(const cv::Mat& current,
                                                      const cv::Mat& reference,
                                                      const RegistrationOptions& options = {},
                                                      const Translation& initial_guess = {});

}  // namespace minav::navigation
