#pragma once

#include <cstddef>
#include <limits>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <utility>
#include <vector>

namespace minav::navigation {

/// How hard a registration works: coarse (a few iterations, for key-image switching, section II.E)
/// or fine (to convergence, for mapping and the initial localization, sections II.C-II.D).
enum class RegistrationMode { kCoarse, kFine };

/// The outcome of registering the current image to one reference (key) image, eq. (8-9).
struct Comparison {
  double mi = 0.0;     ///< Registered mutual information M̂I(I_a, I_k), in nats.
  double nmi = 0.0;    ///< M̂I(I_a, I_k) / MI(I_a, I_a), the normalization of section II.E.
  double tx_px = 0.0;  ///< Registered translation in full-resolution pixels (content moved right).
  double ty_px = 0.0;  ///< Registered translation in full-resolution pixels (content moved down).
  bool converged = false;
};

/// MI between the current image and a reference image, and its first and second derivatives with
/// respect to the robot's rotation (positive = turn left, z up), eq. (11-12, 22-24), taken at a
/// heading `offset_rad` away from the current one. The Newton step of eq. (25) toward the MI
/// maximum is offset_rad - gradient / hessian (valid when hessian < 0).
struct OmegaDerivatives {
  double mi = 0.0;          ///< MI(I_a turned by offset_rad, I_k), in nats.
  double gradient = 0.0;    ///< L_MIω = dMI/dω at offset_rad.
  double hessian = 0.0;     ///< H_MIω = d²MI/dω² at offset_rad; negative near a maximum.
  double offset_rad = 0.0;  ///< Where the derivatives were taken (0 = the current heading).
};

/// The seam between the navigation rules (mapping, localization, switching, control) and the
/// image measurements (MI and registration). The rules only see this interface, so they are
/// tested with a fake whose answers are known; the real one is MiComparator.
///
/// References are numbered in the order they were added (key image k is reference k). The current
/// image is set once per camera frame; every query compares it with one reference.
class ImageComparator {
 public:
  virtual ~ImageComparator() = default;

  /// Number of references added so far.
  [[nodiscard]] virtual std::size_t reference_count() const = 0;

  /// Adds a reference image (8-bit gray, the size of every image compared with it); it becomes
  /// reference number reference_count() - 1. The comparator keeps its own copy.
  virtual void add_reference(const cv::Mat& image) = 0;

  /// The copy of reference `k` the comparator keeps, shared (a cv::Mat header on the same pixels,
  /// which must then stay unchanged), or an empty Mat when it keeps none it can share. Lets a
  /// caller that keeps the key image too (the key-image selection) do without a second copy.
  [[nodiscard]] virtual cv::Mat shared_reference(std::size_t k) const {
    (void)k;
    return {};
  }

  /// Sets the current image I_a for the following queries. The comparator keeps its own copy.
  virtual void set_current(const cv::Mat& image) = 0;

  /// Registers the current image to reference `reference` (eq. 8-9).
  [[nodiscard]] virtual Comparison compare(std::size_t reference, RegistrationMode mode) = 0;

  /// Registers reference `a` (as the current image) to reference `b`, fine mode. The current image
  /// is left as it was.
  [[nodiscard]] virtual Comparison compare_references(std::size_t a, std::size_t b) = 0;

  /// The heading (rad, positive = left) at which each reference was taken, from odometry, one
  /// per reference in order: a comparator may start the registration of a reference it has not
  /// registered lately from the neighbour's by their heading difference instead of by
  /// registering the two. The default ignores it.
  virtual void set_reference_headings(const std::vector<double>& heading_rad) { (void)heading_rad; }

  /// The next registration to reference k should start from a heading step of `step_rad` (the
  /// camera turned by it would see the reference; positive = left) rather than from where the
  /// last one ended: that one was found on a false maximum. The default ignores it.
  virtual void expect_step(std::size_t k, double step_rad) {
    (void)k;
    (void)step_rad;
  }

  /// MI(I_k, I_k) of reference k (nats): what it can say at all (near 0: a flat view).
  [[nodiscard]] virtual double reference_information(std::size_t k) {
    return compare_references(k, k).mi;
  }

  /// MI(I_a, I_a) of the current image (nats) as coarse comparisons normalize by it: what the
  /// current image can say at all, known before registering it to anything.
  [[nodiscard]] virtual double current_information() = 0;

  /// MI and its derivatives with respect to ω between the current image and `reference`.
  [[nodiscard]] virtual OmegaDerivatives omega_derivatives(std::size_t reference) = 0;

  /// compare(a, mode), then compare(*b, mode) when b is given (I_N and I_NN on one frame). An
  /// implementation may run the two at once where neither result depends on the other: the
  /// results are always those of the two calls in this order.
  [[nodiscard]] virtual std::pair<Comparison, std::optional<Comparison>> compare_pair(
      std::size_t a, std::optional<std::size_t> b, RegistrationMode mode) {
    const Comparison first = compare(a, mode);
    std::optional<Comparison> second;
    if (b)
      second = compare(*b, mode);
    return {first, second};
  }

  /// Two consecutive frames against one reference (key-image selection): set_current(first),
  /// compare(reference, mode), set_current(second), compare(reference, mode); `second` stays the
  /// current image. An implementation may register both at once, the second from the start the
  /// first had (not from the first's result): the results may then differ in the last bits from
  /// the calls one after the other, but they are the same on every run.
  [[nodiscard]] virtual std::pair<Comparison, Comparison> compare_frames(const cv::Mat& first,
                                                                         const cv::Mat& second,
                                                                         std::size_t reference,
                                                                         RegistrationMode mode) {
    set_current(first);
    const Comparison a = compare(reference, mode);
    set_current(second);
    const Comparison b = compare(reference, mode);
    return {a, b};
  }

  /// compare(k, mode) for every reference k in order (the initial localization), with the same
  /// freedom and the same guarantee as compare_pair().
  [[nodiscard]] virtual std::vector<Comparison> compare_all(RegistrationMode mode) {
    std::vector<Comparison> out;
    for (std::size_t k = 0; k < reference_count(); ++k)
      out.push_back(compare(k, mode));
    return out;
  }

  /// omega_derivatives(a), then omega_derivatives(*b) when b is given, with the same freedom and
  /// the same guarantee as compare_pair().
  [[nodiscard]] virtual std::pair<OmegaDerivatives, std::optional<OmegaDerivatives>>
  omega_derivatives_pair(std::size_t a, std::optional<std::size_t> b) {
    const OmegaDerivatives first = omega_derivatives(a);
    std::optional<OmegaDerivatives> second;
    if (b)
      second = omega_derivatives(*b);
    return {first, second};
  }
};

}  // namespace minav::navigation
