#include "navigation/memory/mi_comparator.hpp"

#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "core/error.hpp"

namespace minav::navigation {

void MiComparatorOptions::validate() const {
  if (bins < 2 || bins > 64) {
    throw InputError("mi.bins: expected a value in [2, 64], got " + std::to_string(bins));
  }
  if (levels < 1 || levels > 8) {
    throw InputError("mi.levels: expected a value in [1, 8], got " + std::to_string(levels));
  }
  if (omega_level < 0 || omega_level >= levels) {
    throw InputError("mi.omega_level: expected a value in [0, levels), got " +
                     std::to_string(omega_level));
  }
  try {
    fine.validate();
    coarse.validate();
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("mi registration options: ") + e.what());
  }
}

MiComparator::MiComparator(const CameraIntrinsics& camera, const MiComparatorOptions& options)
    : camera_(camera), options_(options) {
  camera_.validate();
  options_.validate();
  // The registrations use the prepared references: same bins, no more levels.
  options_.fine.bins = options_.coarse.bins = options_.bins;
  options_.fine.levels = options_.coarse.levels = options_.levels;
}

void MiComparator::check_image(const cv::Mat& image, const char* what) const {
  if (image.empty() || image.type() != CV_8UC1 || image.cols != camera_.width ||
      image.rows != camera_.height) {
    throw InputError(std::string(what) + ": expected an 8-bit gray image of " +
                     std::to_string(camera_.width) + " x " + std::to_string(camera_.height));
  }
}

void MiComparator::add_reference(const cv::Mat& image) {
  check_image(image, "key image");
  references_.emplace_back(image, camera_, ReferenceOptions{options_.bins, options_.levels});
  last_translation_.emplace_back();
}

void MiComparator::set_current(const cv::Mat& image) {
  check_image(image, "current image");
  image.copyTo(current_);
  current_self_mi_ = self_mutual_information(current_, options_.bins);
  // The same reduction as the references' pyramid (cv::pyrDown), so the sizes agree.
  current_omega_level_ = current_;
  for (int l = 0; l < options_.omega_level; ++l) {
    cv::Mat down;
    cv::pyrDown(current_omega_level_, down);
    current_omega_level_ = down;
  }
}

Comparison MiComparator::compare(std::size_t reference, RegistrationMode mode) {
  if (current_.empty()) throw std::logic_error("MiComparator: compare before set_current");
  const ReferenceImage& key = references_.at(reference);
  const RegistrationOptions& opts =
      mode == RegistrationMode::kFine ? options_.fine : options_.coarse;
  const RegistrationResult r =
      register_translation(current_, key, opts, last_translation_[reference], &workspace_);
  Comparison c;
  c.mi = r.mi;
  c.nmi = current_self_mi_ > 0.0 ? r.mi / current_self_mi_ : 0.0;
  c.tx_px = r.tx;
  c.ty_px = r.ty;
  c.converged = r.converged;
  last_translation_[reference] = Translation{r.tx, r.ty};
  return c;
}

OmegaDerivatives MiComparator::omega_derivatives(std::size_t reference) {
  if (current_.empty()) throw std::logic_error("MiComparator: derivatives before set_current");
  const RotationDerivatives d =
      references_.at(reference).rotation_derivatives(current_omega_level_, options_.omega_level);
  return OmegaDerivatives{d.mi, d.gradient, d.hessian};
}

}  // namespace minav::navigation
