#pragma once

#include <cstddef>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "navigation/camera_intrinsics.hpp"
#include "navigation/memory/image_comparator.hpp"
#include "navigation/mi/mutual_information.hpp"
#include "navigation/registration/registration.hpp"

namespace minav::navigation {

/// Parameters of the MI measurements the navigation rules use.
struct MiComparatorOptions {
  int bins = kDefaultBins;  ///< Histogram bins N_c (the paper: 8).
  int levels = 3;           ///< Registration pyramid levels (the paper: 3), ending at full size.
  /// Pyramid level at which the ω derivatives of eq. (22-24) are evaluated. Level 1 (half size)
  /// widens the narrow basin of the MI maximum in heading and costs a quarter of level 0.
  int omega_level = 1;
  RegistrationOptions fine = RegistrationOptions::fine();
  RegistrationOptions coarse = RegistrationOptions::coarse();

  /// Throws minav::InputError when a value is out of range.
  void validate() const;
};

/// The image comparator built on navigation/mi and navigation/registration: each key image is
/// prepared once (ReferenceImage: pyramid, derivatives); each frame registers against it, starting
/// from the translation found for that key image on the previous frame (warm start, what makes a
/// coarse registration of a few iterations enough). The normalization of section II.E is
/// MI(I_a, I_a) of the current frame.
class MiComparator final : public ImageComparator {
 public:
  MiComparator(const CameraIntrinsics& camera, const MiComparatorOptions& options = {});

  [[nodiscard]] std::size_t reference_count() const override { return references_.size(); }
  void add_reference(const cv::Mat& image) override;
  void set_current(const cv::Mat& image) override;
  [[nodiscard]] Comparison compare(std::size_t reference, RegistrationMode mode) override;
  [[nodiscard]] OmegaDerivatives omega_derivatives(std::size_t reference) override;

  /// MI(I_a, I_a) of the current frame, in nats.
  [[nodiscard]] double current_self_mi() const { return current_self_mi_; }

 private:
  void check_image(const cv::Mat& image, const char* what) const;

  CameraIntrinsics camera_;
  MiComparatorOptions options_;
  std::vector<ReferenceImage> references_;
  std::vector<Translation> last_translation_;  // warm start per key image
  RegistrationWorkspace workspace_;
  cv::Mat current_;
  cv::Mat current_omega_level_;  // current image at options_.omega_level
  double current_self_mi_ = 0.0;
};

}  // namespace minav::navigation
