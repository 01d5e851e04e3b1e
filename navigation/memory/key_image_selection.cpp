#include "navigation/memory/key_image_selection.hpp"

#include <cassert>
#include <cmath>
#include <numbers>
#include <string>

#include "core/error.hpp"

namespace minav::navigation {

KeyImageSelector::KeyImageSelector(const MappingParameters& parameters,
                                   const CameraIntrinsics& camera, ImageComparator& comparator)
    : parameters_(parameters), camera_(camera), comparator_(&comparator) {
  parameters_.validate();
  camera_.validate();
  if (comparator_->reference_count() != 0) {
    throw std::logic_error("KeyImageSelector: the comparator already holds references");
  }
  map_.parameters = parameters_;
  map_.camera = camera_;
}

void KeyImageSelector::store(const cv::Mat& image, std::size_t frame,
                             const std::optional<KeyImagePose>& pose,
                             const std::optional<KeyImageOdometry>& odometry) {
  KeyImage key;
  comparator_->add_reference(image);
  // One copy of the pixels for the map and the comparator where it can share its own: a key image
  // is 300 kB at 640 x 480, and fresh memory is not free (a page fault per 4 kB on first touch).
  key.image = comparator_->shared_reference(comparator_->reference_count() - 1);
  if (key.image.empty())
    key.image = image.clone();
  key.source_frame = frame;
  key.pose = pose;
  key.odometry = odometry;
  map_.key_images.push_back(std::move(key));
}

std::optional<KeyImageOdometry> KeyImageSelector::follow(
    const std::optional<OdometryPose>& odometry, std::size_t frame) {
  if (frame > 0 && odometry.has_value() != offered_odometry_.has_value()) {
    throw InputError("frame " + std::to_string(frame) +
                     ": expected odometry on every frame of the learning sequence or on none");
  }
  if (!odometry)
    return std::nullopt;
  KeyImageOdometry f;
  f.pose = *odometry;
  if (offered_odometry_) {
    f.distance_m =
        offered_odometry_->distance_m + std::hypot(odometry->x_m - offered_odometry_->pose.x_m,
                                                   odometry->y_m - offered_odometry_->pose.y_m);
  }
  offered_odometry_ = f;
  return f;
}

void KeyImageSelector::check_frame(const cv::Mat& image, std::size_t frame) const {
  if (finished_)
    throw std::logic_error("KeyImageSelector: add_frame after finish");
  if (image.empty() || image.type() != CV_8UC1 || image.cols != camera_.width ||
      image.rows != camera_.height) {
    throw InputError("frame " + std::to_string(frame) + ": expected an 8-bit gray image of " +
                     std::to_string(camera_.width) + " x " + std::to_string(camera_.height));
  }
}

bool KeyImageSelector::decide(const cv::Mat& image, const std::optional<KeyImagePose>& pose,
                              const std::optional<KeyImageOdometry>& odometry,
                              SelectionRecord record, const Comparison& c) {
  record.nmi = c.nmi;
  record.heading_change_deg = std::atan(std::abs(c.tx_px) / camera_.fx) * 180.0 / std::numbers::pi;
  bool is_key = false;
  if (!(c.nmi >= parameters_.nmi_threshold)) {  // a NaN MI counts as low
    record.reason = SelectionReason::kLowMi;
    is_key = true;
  } else if (record.heading_change_deg > parameters_.max_heading_change_deg) {
    record.reason = SelectionReason::kLargeTransform;
    is_key = true;
  } else if (odometry && map_.key_images.back().odometry) {
    const double turned =
        std::remainder(odometry->pose.yaw_rad - map_.key_images.back().odometry->pose.yaw_rad,
                       2.0 * std::numbers::pi);
    if (std::abs(turned) * 180.0 / std::numbers::pi > parameters_.max_heading_change_deg) {
      record.reason = SelectionReason::kOdometryTurn;
      is_key = true;
    }
  }
  if (is_key) {
    store(image, record.frame, pose, odometry);
    last_image_.release();
  } else {
    image.copyTo(last_image_);
    last_pose_ = pose;
    last_image_odometry_ = odometry;
  }
  records_.push_back(record);
  return is_key;
}

bool KeyImageSelector::add_frame(const cv::Mat& image, const std::optional<KeyImagePose>& pose,
                                 const std::optional<OdometryPose>& odometry) {
  const std::size_t frame = map_.frame_count;
  check_frame(image, frame);
  const std::optional<KeyImageOdometry> travelled = follow(odometry, frame);
  ++map_.frame_count;
  SelectionRecord record;
  record.frame = frame;
  if (frame == 0) {
    record.reason = SelectionReason::kFirst;
    store(image, frame, pose, travelled);
    records_.push_back(record);
    return true;
  }
  record.key_reference = map_.key_images.size() - 1;
  comparator_->set_current(image);
  return decide(image, pose, travelled, record,
                comparator_->compare(record.key_reference, RegistrationMode::kFine));
}

std::pair<bool, bool> KeyImageSelector::add_frames(
    const cv::Mat& first, const std::optional<KeyImagePose>& first_pose, const cv::Mat& second,
    const std::optional<KeyImagePose>& second_pose,
    const std::optional<OdometryPose>& first_odometry,
    const std::optional<OdometryPose>& second_odometry) {
  const std::size_t frame = map_.frame_count;
  check_frame(first, frame);
  check_frame(second, frame + 1);
  if (frame == 0) {
    const bool a = add_frame(first, first_pose, first_odometry);
    return {a, add_frame(second, second_pose, second_odometry)};
  }
  const std::optional<KeyImageOdometry> first_travelled = follow(first_odometry, frame);
  const std::optional<KeyImageOdometry> second_travelled = follow(second_odometry, frame + 1);
  map_.frame_count += 2;
  SelectionRecord record;
  record.frame = frame;
  record.key_reference = map_.key_images.size() - 1;
  const auto [to_first, to_second] =
      comparator_->compare_frames(first, second, record.key_reference, RegistrationMode::kFine);
  const bool a = decide(first, first_pose, first_travelled, record, to_first);
  record.frame = frame + 1;
  if (!a)
    return {false, decide(second, second_pose, second_travelled, record, to_second)};
  // The first is the new key image: the second (the current image) is registered to it.
  record.key_reference = map_.key_images.size() - 1;
  return {true, decide(second, second_pose, second_travelled, record,
                       comparator_->compare(record.key_reference, RegistrationMode::kFine))};
}

KeyImageMap KeyImageSelector::finish() {
  if (finished_)
    throw std::logic_error("KeyImageSelector: finish called twice");
  finished_ = true;
  if (map_.frame_count < 2) {
    throw InputError("mapping: expected a learning sequence of at least two frames, got " +
                     std::to_string(map_.frame_count));
  }
  // The last frame closes the path: it tells the navigator where to stop.
  if (!last_image_.empty()) {
    store(last_image_, map_.frame_count - 1, last_pose_, last_image_odometry_);
    records_.back().reason = SelectionReason::kLast;
  }
  assert(map_.key_images.back().source_frame == map_.frame_count - 1);
  return std::move(map_);
}

}  // namespace minav::navigation
