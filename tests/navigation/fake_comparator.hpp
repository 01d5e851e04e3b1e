#pragma once

// A comparator whose answers come from a known model of the scene, so that the navigation rules
// can be tested where the right answer is known. Each "image" is a tiny 8-bit picture that only
// carries the number of a view; the view says where the camera was: position along the path
// (metres) and heading (radians, positive = left).

#include <cmath>
#include <cstddef>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <vector>

#include "navigation/camera_intrinsics.hpp"
#include "navigation/memory/image_comparator.hpp"

namespace minav::navigation::testing {

struct FakeView {
  double s_m = 0.0;          ///< Position along the path.
  double heading_rad = 0.0;  ///< Heading of the camera.
  bool blank = false;        ///< A view with no information (covered camera).
};

struct FakeModel {
  double self_mi = 2.0;                  ///< MI(I, I).
  double length_m = 0.5;                 ///< Registered NMI = exp(-|Δs| / length_m) * overlap.
  double hfov_rad = 1.0471975511965976;  ///< Overlap = 1 - |Δθ| / hfov.
  double sigma_rad = 0.1;                ///< Width of the unregistered MI peak in heading.
};

class FakeComparator final : public ImageComparator {
 public:
  static constexpr int kSize = 8;

  explicit FakeComparator(FakeModel model = {}) : model_(model) {}

  static CameraIntrinsics camera() { return CameraIntrinsics::from_hfov(kSize, kSize, 60.0); }

  /// Registers a view and returns its image.
  cv::Mat image_of(const FakeView& view) {
    views_.push_back(view);
    const std::size_t id = views_.size() - 1;
    cv::Mat image(kSize, kSize, CV_8UC1, cv::Scalar(0));
    image.at<unsigned char>(0, 0) = static_cast<unsigned char>(id >> 16);
    image.at<unsigned char>(0, 1) = static_cast<unsigned char>((id >> 8) & 0xff);
    image.at<unsigned char>(0, 2) = static_cast<unsigned char>(id & 0xff);
    return image;
  }

  std::size_t reference_count() const override { return references_.size(); }
  void add_reference(const cv::Mat& image) override { references_.push_back(decode(image)); }
  void set_current(const cv::Mat& image) override {
    current_ = decode(image);
    ++frames_;
  }

  Comparison compare(std::size_t reference, RegistrationMode mode) override {
    mode == RegistrationMode::kFine ? ++fine_calls_ : ++coarse_calls_;
    return compare_views(views_.at(current_), views_.at(references_.at(reference)));
  }

  double current_information() override { return views_.at(current_).blank ? 0.0 : model_.self_mi; }

  Comparison compare_references(std::size_t a, std::size_t b) override {
    return compare_views(views_.at(references_.at(a)), views_.at(references_.at(b)));
  }

  Comparison compare_views(const FakeView& a, const FakeView& k) const {
    Comparison c;
    c.converged = true;
    if (a.blank || k.blank) {
      c.nmi = 0.01;
    } else {
      const double overlap =
          std::max(0.0, 1.0 - std::abs(a.heading_rad - k.heading_rad) / model_.hfov_rad);
      c.nmi = std::exp(-std::abs(a.s_m - k.s_m) / model_.length_m) * overlap;
      // Camera yawed left of the key image: its content is the key's moved right, so the key is
      // the current content moved left (registration sign convention: tx < 0).
      c.tx_px = -camera().fx * std::tan(a.heading_rad - k.heading_rad);
    }
    c.mi = c.nmi * model_.self_mi;
    return c;
  }

  OmegaDerivatives omega_derivatives(std::size_t reference) override {
    const FakeView& a = views_.at(current_);
    const FakeView& k = views_.at(references_.at(reference));
    OmegaDerivatives d;
    if (a.blank || k.blank)
      return d;  // flat: H = 0, no maximum
    // MI(δ) of the camera turned by δ: a Gaussian peak at the key heading.
    const double e = a.heading_rad - k.heading_rad;
    const double s2 = model_.sigma_rad * model_.sigma_rad;
    const double m = model_.self_mi * std::exp(-std::abs(a.s_m - k.s_m) / model_.length_m) *
                     std::exp(-e * e / (2.0 * s2));
    d.mi = m;
    d.gradient = -e / s2 * m;
    d.hessian = (e * e / (s2 * s2) - 1.0 / s2) * m;
    return d;
  }

  const FakeView& reference_view(std::size_t k) const { return views_.at(references_.at(k)); }
  int fine_calls() const { return fine_calls_; }
  int coarse_calls() const { return coarse_calls_; }

 private:
  std::size_t decode(const cv::Mat& image) const {
    if (image.type() != CV_8UC1 || image.rows != kSize || image.cols != kSize) {
      throw std::invalid_argument("FakeComparator: not one of its images");
    }
    const std::size_t id = (std::size_t{image.at<unsigned char>(0, 0)} << 16) |
                           (std::size_t{image.at<unsigned char>(0, 1)} << 8) |
                           image.at<unsigned char>(0, 2);
    if (id >= views_.size())
      throw std::invalid_argument("FakeComparator: unknown view");
    return id;
  }

  FakeModel model_;
  std::vector<FakeView> views_;
  std::vector<std::size_t> references_;
  std::size_t current_ = 0;
  int frames_ = 0;
  int fine_calls_ = 0;
  int coarse_calls_ = 0;
};

}  // namespace minav::navigation::testing
