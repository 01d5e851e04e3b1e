// ReferenceImage's evaluations against a current image: MI, and its derivatives w.r.t. the
// rotation and the translation, at a pyramid level.
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "navigation/mi/kernels.hpp"
#include "navigation/mi/mutual_information.hpp"

namespace minav::navigation {

namespace {

// The current image as scaled float intensities at `level` of a reference pyramid (the same
// pyrDown chain as the reference, so both levels are built alike).
cv::Mat current_at_level(const cv::Mat& current, const ReferenceImage& ref, int level) {
  internal::check_gray8(current, "current image");
  const ReferenceImage::Level& target = ref.level_codes(level);
  cv::Mat scaled;
  if (current.cols == target.width && current.rows == target.height) {
    internal::scale_image(current, ref.options().bins, scaled);
    return scaled;
  }
  if (current.cols != ref.width() || current.rows != ref.height()) {
    throw std::invalid_argument("current image: size " + std::to_string(current.cols) + "x" +
                                std::to_string(current.rows) + " differs from the reference " +
                                std::to_string(ref.width()) + "x" + std::to_string(ref.height()));
  }
  internal::scale_image(current, ref.options().bins, scaled);
  for (int l = 0; l < level; ++l) {
    cv::Mat down;
    cv::pyrDown(scaled, down);
    scaled = down;
  }
  return scaled;
}

void check_level(const ReferenceImage& ref, int level) {
  if (level < 0 || level >= ref.stored_levels()) {
    throw std::invalid_argument("level: expected a value in [0, " +
                                std::to_string(ref.stored_levels() - 1) + "], got " +
                                std::to_string(level));
  }
}

// One evaluation of the translation kernels at `level` against the current image moved by t:
// the value (from the level's codes alone) or its derivatives too.
internal::Evaluation translation_evaluation(const ReferenceImage& ref, const cv::Mat& current,
                                            double tx, double ty, int level,
                                            internal::Order order) {
  check_level(ref, level);
  const cv::Mat cur = current_at_level(current, ref, level);
  internal::HistogramScratch scratch;
  internal::Evaluation e;
  internal::PaddedImage padded_cur;
  internal::pad_image(cur, padded_cur);
  const ReferenceImage::Level& lv =
      order == internal::Order::kValue ? ref.level_codes(level) : ref.level(level);
  internal::evaluate_translation(lv, ref.options().bins, padded_cur, tx, ty, order, 1, scratch, e);
  return e;
}

}  // namespace

double ReferenceImage::mi(const cv::Mat& current, double tx, double ty, int level) const {
  return translation_evaluation(*this, current, tx, ty, level, internal::Order::kValue).mi;
}

RotationDerivatives ReferenceImage::rotation_derivatives(const cv::Mat& current, int level) const {
  if (!has_intrinsics_) {
    throw std::invalid_argument(
        "rotation_derivatives: the reference was prepared without intrinsics");
  }
  check_level(*this, level);
  const Level& lv = levels_[static_cast<size_t>(level)];
  if (lv.rot_j.size() != lv.code.size()) {
    throw std::invalid_argument("rotation_derivatives: level " + std::to_string(level) +
                                " was prepared without the ω derivatives (rotation_level " +
                                std::to_string(options_.rotation_level) + ")");
  }
  // Buffers reused by the calls of one thread (no allocation per call after the first).
  static thread_local internal::HistogramScratch scratch;
  internal::Evaluation e;
  internal::check_gray8(current, "current image");
  if (current.cols == lv.width && current.rows == lv.height && current.isContinuous()) {
    internal::evaluate_rotation(lv, options_.bins, nullptr, current.ptr<uint8_t>(0), scratch, e);
  } else {
    const cv::Mat cur = current_at_level(current, *this, level);
    internal::evaluate_rotation(lv, options_.bins, cur.ptr<float>(0), nullptr, scratch, e);
  }
  return RotationDerivatives{e.mi, e.gradient[0], e.hessian[0], self_rotation_hessian(level)};
}

TranslationDerivatives ReferenceImage::translation_derivatives(const cv::Mat& current, double tx,
                                                               double ty, int level) const {
  const internal::Evaluation e =
      translation_evaluation(*this, current, tx, ty, level, internal::Order::kHessian);
  TranslationDerivatives d;
  d.mi = e.mi;
  d.gradient = Eigen::Vector2d(e.gradient[0], e.gradient[1]);
  d.hessian << e.hessian[0], e.hessian[1], e.hessian[2], e.hessian[3];
  return d;
}

}  // namespace minav::navigation
