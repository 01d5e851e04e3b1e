#include "navigation/registration/registration.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "navigation/mi/kernels.hpp"

namespace minav::navigation {

namespace {

using internal::Evaluation;
using internal::Order;

// Longest Newton step per iteration, in pixels of the current level: a trust region that keeps a
// badly conditioned Hessian from throwing the estimate out of the basin.
constexpr double kMaxStepPx = 2.0;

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

// Ascent step d = gain (A + lambda max_eig I)^-1 g with A = -hessian positive definite: the
// exact Newton step where the exact Hessian is negative definite (near the maximum); farther away
// MI is convex along the cusp-like flanks of its peak, and the Hessian at alignment (negative
// definite, precomputed on the reference) sets the direction and metric while `gain` adapts the
// length. Steps are capped at kMaxStepPx.
Eigen::Vector2d ascent_step(const Eigen::Vector2d& g, const Eigen::Matrix2d& hessian, double lambda,
                            double gain) {
  const Eigen::Matrix2d a = -hessian;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(a);
  const double max_eig = std::max(std::abs(eig.eigenvalues()(1)), 1e-300);
  Eigen::Vector2d ev = eig.eigenvalues().cwiseMax(1e-3 * max_eig);
  ev.array() += lambda * max_eig;
  const Eigen::Matrix2d& v = eig.eigenvectors();
  Eigen::Vector2d d = gain * (v * (v.transpose() * g).cwiseQuotient(ev));
  const double norm = d.norm();
  if (norm > kMaxStepPx)
    d *= kMaxStepPx / norm;
  return d;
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

  // Exhaustive search over integer translations of the search level around the initial guess.
  if (search) {
    const double s = std::ldexp(1.0, search_level);
    const int rx = static_cast<int>(std::ceil(options.search_x_px / s));
    const int ry = static_cast<int>(std::ceil(options.search_y_px / s));
    const ReferenceImage::Level& lvl = reference.level(search_level);
    const internal::PaddedImage& cur = ws.padded[static_cast<size_t>(search_level)];
    const double cx = std::round(tx / s);
    const double cy = std::round(ty / s);
    double best = -1.0;
    double bx = cx;
    double by = cy;
    for (int j = -ry; j <= ry; ++j) {
      for (int i = -rx; i <= rx; ++i) {
        internal::evaluate_translation(lvl, options.bins, cur, cx + i, cy + j, Order::kValue, 1,
                                       ws.scratch, e);
        // Require enough overlap (a quarter of the image) so a sliver cannot win by chance.
        if (e.count < 0.25 * lvl.width * lvl.height)
          continue;
        if (e.mi > best) {
          best = e.mi;
          bx = cx + i;
          by = cy + j;
        }
      }
    }
    tx = bx * s;
    ty = by * s;
  }

  RegistrationResult result;
  for (int l = top; l >= 0; --l) {
    const double s = std::ldexp(1.0, l);
    const ReferenceImage::Level& lvl = reference.level(l);
    const internal::PaddedImage& cur = ws.padded[static_cast<size_t>(l)];
    double lx = tx / s;
    double ly = ty / s;
    internal::evaluate_translation(lvl, options.bins, cur, lx, ly, Order::kHessian, 1, ws.scratch,
                                   e);
    double lambda = 0.0;  // Levenberg-Marquardt damping of the exact Newton step
    double gain = 1.0;    // length factor of the fallback step
    bool converged = false;
    int it = 0;
    // The exact Hessian is computed once per level, at its starting point, and kept for the
    // following steps (it changes little over the sub-pixel steps of one level; a full-resolution
    // Hessian costs twice a gradient). Trial points only need MI and its gradient.
    Eigen::Matrix2d hessian;
    hessian << e.hessian[0], e.hessian[1], e.hessian[2], e.hessian[3];
    const bool exact = exact_is_concave(e);
    if (!exact)
      hessian = lvl.self_translation_hessian;
    while (it < options.max_iterations) {
      const Eigen::Vector2d d = ascent_step(Eigen::Vector2d(e.gradient[0], e.gradient[1]), hessian,
                                            exact ? lambda : 0.0, exact ? 1.0 : gain);
      ++it;
      // A step this short means the maximum is reached (or, after rejections shrank it, that no
      // nearby point has a larger MI).
      if (d.norm() * s < options.tolerance_px) {
        converged = true;
        break;
      }
      Evaluation trial;
      internal::evaluate_translation(lvl, options.bins, cur, lx + d(0), ly + d(1), Order::kGradient,
                                     1, ws.scratch, trial);
      if (trial.mi >= e.mi) {
        lx += d(0);
        ly += d(1);
        e = trial;
        lambda *= 0.25;
        if (!exact)
          gain = std::min(2.0 * gain, 64.0);
      } else {
        // MI went down: reject the step, damp / shorten.
        if (exact) {
          lambda = std::max(4.0 * lambda, 0.5);
        } else {
          gain *= 0.25;
        }
      }
    }
    result.iterations += it;
    tx = lx * s;
    ty = ly * s;
    if (l == 0) {
      result.converged = converged;
      result.mi = e.mi;
    }
  }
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
