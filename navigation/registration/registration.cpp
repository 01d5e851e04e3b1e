#include "navigation/registration/registration.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "navigation/mi/kernels.hpp"
#include "navigation/registration/search.hpp"

namespace minav::navigation {

namespace {

using internal::Evaluation;
using internal::Order;

// Longest Newton step per iteration, in pixels of the current level: a trust region that keeps a
// badly conditioned Hessian from throwing the estimate out of the basin.
constexpr double kMaxStepPx = 2.0;

// Convergence tolerance at the coarse levels, in pixels of the level.
constexpr double kCoarseTolerancePx = 0.05;

// A converged registration needs images that share information: a reference with MI(B, B) of at
// least kMinReferenceMiNats, and M̂I of at least kMinInformativeMiFraction of MI(B, B). With a
// uniform image the gradient is zero everywhere and the first step already meets the tolerance;
// M̂I there is a residue of the soft border (at most 5e-5 nats in magnitude), and MI(B, B) of a
// uniform reference is zero. Real pairs stay far above: in room_corridor's repeat MI(I, I) of the
// camera images was 0.057 to 0.8 nats at the coarse level, the least M̂I 0.032 nats on the path
// and 0.006 nats against key images across the world (the initial localization).
constexpr double kMinReferenceMiNats = 1e-3;
constexpr double kMinInformativeMiFraction = 1e-3;

// Shortest retry after a rejected step, in pixels of the level: a shorter one ends the level.
// Derivatives are taken on the reference (inverse compositional), so near the maximum the zero of
// the gradient and the maximum of the sampled MI that accepts the steps differ by a few hundredths
// of a pixel (more on low-texture pairs under an illumination change): retries that short along
// the gradient's direction keep lowering MI, and each costs a full-resolution evaluation.
constexpr double kMinRetryPx = 0.05;

// Builds the scaled float pyramid of the current image into the workspace (no reallocation when
// the sizes repeat).
void build_pyramid(const cv::Mat& current, int bins, int levels, RegistrationWorkspace& ws) {
  if (static_cast<int>(ws.pyramid.size()) < levels)
    ws.pyramid.resize(static_cast<size_t>(levels));
  if (static_cast<int>(ws.padded.size()) < levels)
    ws.padded.resize(static_cast<size_t>(levels));
  internal::scale_image(current, bins, ws.pyramid[0]);
  for (int l = 1; l < levels; ++l) {
    cv::pyrDown(ws.pyramid[static_cast<size_t>(l - 1)], ws.pyramid[static_cast<size_t>(l)]);
  }
  for (int l = 0; l < levels; ++l) {
    internal::pad_image(ws.pyramid[static_cast<size_t>(l)], ws.padded[static_cast<size_t>(l)]);
  }
}

// The exact Hessian, when it is negative definite (near the maximum).
bool exact_is_concave(const Evaluation& e) {
  return -e.hessian[0] > 0.0 && e.hessian[0] * e.hessian[3] - e.hessian[1] * e.hessian[2] > 0.0;
}

// Ascent step d = gain A^-1 g with A = -hessian positive definite (eigenvalues floored at 1e-3 of
// the largest): the exact Newton step where the exact Hessian is negative definite (near the
// maximum); farther away MI is convex along the cusp-like flanks of its peak, and the Hessian at
// alignment (negative definite, precomputed on the reference) sets the direction and metric while
// `gain` adapts the length. Steps are capped at kMaxStepPx.
Eigen::Vector2d ascent_step(const Eigen::Vector2d& g, const Eigen::Matrix2d& hessian, double gain) {
  const Eigen::Matrix2d a = -hessian;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(a);
  const double max_eig = std::max(std::abs(eig.eigenvalues()(1)), 1e-300);
  const Eigen::Vector2d ev = eig.eigenvalues().cwiseMax(1e-3 * max_eig);
  const Eigen::Matrix2d& v = eig.eigenvectors();
  Eigen::Vector2d d = gain * (v * (v.transpose() * g).cwiseQuotient(ev));
  const double norm = d.norm();
  if (norm > kMaxStepPx)
    d *= kMaxStepPx / norm;
  return d;
}

// BFGS update of a kept Hessian from an accepted step d and the change of the gradient dg, so that
// it matches the curvature along d: near the maximum MI's peak is sharper than at the level's
// start, and the start's Hessian alone makes the steps oscillate about the maximum. Skipped
// unless MI is concave along d (the update then keeps the Hessian negative definite).
void secant_update(Eigen::Matrix2d& hessian, const Eigen::Vector2d& d, const Eigen::Vector2d& dg) {
  const Eigen::Matrix2d a = -hessian;  // positive definite
  const Eigen::Vector2d y = -dg;
  const double yd = y.dot(d);
  const Eigen::Vector2d ad = a * d;
  const double dad = d.dot(ad);
  if (!(yd > 1e-12 * dad) || !(dad > 0.0))
    return;
  hessian = -(a - ad * ad.transpose() / dad + y * y.transpose() / yd);
}

}  // namespace

RegistrationOptions RegistrationOptions::fine() {
  return RegistrationOptions{};
}

RegistrationOptions RegistrationOptions::coarse() {
  RegistrationOptions o;
  o.max_iterations = 4;
  o.tolerance_px = 0.05;
  o.search_x_px = 0.0;
  o.search_y_px = 0.0;
  return o;
}

void RegistrationOptions::validate() const {
  internal::check_bins(bins);
  if (levels < 1 || levels > 8) {
    throw std::invalid_argument("levels: expected a value in [1, 8], got " +
                                std::to_string(levels));
  }
  if (max_iterations < 1) {
    throw std::invalid_argument("max_iterations: expected >= 1, got " +
                                std::to_string(max_iterations));
  }
  if (finest_level < 0 || finest_level >= levels) {
    throw std::invalid_argument(
        "finest_level: expected a value in [0, levels - 1 = " + std::to_string(levels - 1) +
        "], got " + std::to_string(finest_level));
  }
  if (!(tolerance_px > 0.0))
    throw std::invalid_argument("tolerance_px: expected > 0");
  if (!(search_x_px >= 0.0) || !(search_y_px >= 0.0)) {
    throw std::invalid_argument("search_x_px, search_y_px: expected >= 0");
  }
}

RegistrationResult register_translation(const cv::Mat& current, const ReferenceImage& reference,
                                        const RegistrationOptions& options,
                                        const Translation& initial_guess,
                                        RegistrationWorkspace* workspace) {
  options.validate();
  internal::check_gray8(current, "current image");
  if (options.bins != reference.options().bins) {
    throw std::invalid_argument("bins: the reference was prepared with " +
                                std::to_string(reference.options().bins) + " bins, options ask " +
                                std::to_string(options.bins));
  }
  if (options.levels > reference.options().levels) {
    throw std::invalid_argument("levels: the reference was prepared with " +
                                std::to_string(reference.options().levels) +
                                " levels, options ask " + std::to_string(options.levels));
  }
  if (current.cols != reference.width() || current.rows != reference.height()) {
    throw std::invalid_argument("current image: size " + std::to_string(current.cols) + "x" +
                                std::to_string(current.rows) + " differs from the reference " +
                                std::to_string(reference.width()) + "x" +
                                std::to_string(reference.height()));
  }
  RegistrationWorkspace local;
  RegistrationWorkspace& ws = workspace != nullptr ? *workspace : local;
  const bool search = options.search_x_px > 0.0 || options.search_y_px > 0.0;
  const int top = options.levels - 1;
  const int search_level = search ? std::max(top, reference.search_level()) : top;
  build_pyramid(current, options.bins, search_level + 1, ws);

  double tx = initial_guess.tx;  // full-resolution pixels
  double ty = initial_guess.ty;
  Evaluation e;

  // Exhaustive search over integer translations of the search level around the initial guess,
  // on a cheap quantized MI, then a parabola through the best shift's neighbours.
  if (search) {
    const double s = std::ldexp(1.0, search_level);
    const int rx = static_cast<int>(std::ceil(options.search_x_px / s));
    const int ry = static_cast<int>(std::ceil(options.search_y_px / s));
    const internal::SearchResult best = internal::search_integer_shifts(
        reference.level_codes(search_level), options.bins,
        ws.pyramid[static_cast<size_t>(search_level)], static_cast<int>(std::round(tx / s)),
        static_cast<int>(std::round(ty / s)), rx, ry, ws.search);
    tx = best.tx * s;
    ty = best.ty * s;
  }

  RegistrationResult result;
  const int finest = options.finest_level;
  for (int l = search_level; l >= finest; --l) {
    const double s = std::ldexp(1.0, l);
    const ReferenceImage::Level& lvl = reference.level(l);
    const internal::PaddedImage& cur = ws.padded[static_cast<size_t>(l)];
    double lx = tx / s;
    double ly = ty / s;
    // On the two finest levels the start's Hessian is only the metric of the steps (BFGS corrects
    // it): its second-order histograms from half the rows suffice.
    internal::evaluate_translation(lvl, options.bins, cur, lx, ly,
                                   l <= 1 ? Order::kHessianHalfRows : Order::kHessian, 1,
                                   ws.scratch, e);
    // Coarse levels only need to hand the next level a start well inside its basin: a twentieth
    // of a pixel of that level; the final tolerance applies at full resolution.
    const double level_tolerance =
        l == 0 ? options.tolerance_px : std::max(options.tolerance_px / s, kCoarseTolerancePx);
    double gain = 1.0;           // length factor of the fallback step
    double radius = kMaxStepPx;  // trust radius of the exact Newton step (pixels of the level)
    bool converged = false;
    bool retry = false;  // the last trial was rejected (fallback steps)
    int it = 0;
    // Coarse levels are cheap: every trial point there brings a fresh exact Hessian (true Newton
    // steps). On the two finest levels a Hessian costs about twice a gradient, so the one
    // computed at the level's start is kept and corrected by BFGS updates (the start is within a
    // fraction of a pixel of the maximum, where it changes little). Where the exact Hessian is not
    // concave (the start is on a flank of the peak) the Hessian at alignment serves, with an
    // adaptive gain, until a short step shows the peak is near: that trial point brings a fresh
    // exact Hessian.
    Eigen::Matrix2d hessian;
    hessian << e.hessian[0], e.hessian[1], e.hessian[2], e.hessian[3];
    bool exact = exact_is_concave(e);
    if (!exact)
      hessian = reference.self_translation_hessian(l);
    while (it < options.max_iterations) {
      const Eigen::Vector2d g(e.gradient[0], e.gradient[1]);
      const Eigen::Vector2d natural = ascent_step(g, hessian, 1.0);
      Eigen::Vector2d d = exact ? natural : ascent_step(g, hessian, gain);
      if (exact && d.norm() > radius)
        d *= radius / d.norm();
      ++it;
      // Converged: the Newton step (or the fallback step at unit gain) is this short, or the
      // trust radius fell below twice this length (and below kMinRetryPx) after rejected steps
      // (no nearby point along the Newton direction has a larger MI: on natural images the peak
      // is noisy at that scale), or a fallback step after a rejected one would be shorter than
      // kMinRetryPx.
      if (natural.norm() < level_tolerance ||
          (exact && radius < std::max(2.0 * level_tolerance, kMinRetryPx)) ||
          (!exact && (gain < 1.0 / 256.0 || (retry && d.norm() < kMinRetryPx)))) {
        converged = true;
        break;
      }
      const bool refresh = l > 1 || (!exact && d.norm() < 0.5);
      Evaluation trial;
      internal::evaluate_translation(lvl, options.bins, cur, lx + d(0), ly + d(1),
                                     refresh ? Order::kHessian : Order::kGradient, 1, ws.scratch,
                                     trial);
      if (trial.mi >= e.mi) {
        lx += d(0);
        ly += d(1);
        e = trial;
        radius = std::min(kMaxStepPx, std::max(radius, 2.0 * d.norm()));
        if (!exact)
          gain = std::min(2.0 * gain, 64.0);
        retry = false;
        if (refresh && exact_is_concave(trial)) {
          exact = true;
          hessian << trial.hessian[0], trial.hessian[1], trial.hessian[2], trial.hessian[3];
        } else if (exact && !refresh) {
          secant_update(hessian, d, Eigen::Vector2d(trial.gradient[0], trial.gradient[1]) - g);
        }
      } else if (exact) {
        // MI went down: reject the step and shorten it to the maximum of the parabola through
        // MI and its slope at the start and MI at the rejected point (at most half of it).
        const double slope = g.dot(d);
        const double curvature = trial.mi - e.mi - slope;  // < -slope < 0
        const double alpha =
            curvature < 0.0 ? std::clamp(-slope / (2.0 * curvature), 0.1, 0.5) : 0.25;
        radius = alpha * d.norm();
      } else {
        gain *= 0.25;
        retry = true;
      }
    }
    result.iterations += it;
    tx = lx * s;
    ty = ly * s;
    if (l == finest) {
      result.converged = converged;
      result.mi = e.mi;
    }
  }
  // Refinement ended above full resolution: M̂I is still the full-resolution MI, at the
  // translation found.
  if (finest > 0) {
    internal::evaluate_translation(reference.level_codes(0), options.bins, ws.padded[0], tx, ty,
                                   Order::kValue, 1, ws.scratch, e);
    result.mi = e.mi;
  }
  if (!(reference.self_mi() >= kMinReferenceMiNats &&
        result.mi >= kMinInformativeMiFraction * reference.self_mi()))
    result.converged = false;
  result.tx = tx;
  result.ty = ty;
  return result;
}

RegistrationResult register_translation(const cv::Mat& current, const cv::Mat& reference,
                                        const RegistrationOptions& options,
                                        const Translation& initial_guess) {
  options.validate();
  const ReferenceImage prepared(reference, ReferenceOptions{options.bins, options.levels});
  return register_translation(current, prepared, options, initial_guess, nullptr);
}

}  // namespace minav::navigation
