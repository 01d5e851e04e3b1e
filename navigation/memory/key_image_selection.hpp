#pragma once

#include <cstddef>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <utility>
#include <vector>

#include "navigation/camera_intrinsics.hpp"
#include "navigation/memory/image_comparator.hpp"
#include "navigation/memory/key_image_map.hpp"

namespace minav::navigation {

/// Why a frame of the learning sequence became a key image (or not).
enum class SelectionReason {
  kNone,            ///< Not a key image.
  kFirst,           ///< The first frame is always a key image.
  kLowMi,           ///< Registered normalized MI with the last key image below the threshold.
  kLargeTransform,  ///< Registered translation beyond the heading-change threshold.
  /// The teach's odometry turned more than the heading-change threshold since the last key
  /// image (an addition to the paper: a registration that slips in a turn, on a bare or
  /// periodic view, cannot leave a gap of ten degrees in the memory).
  kOdometryTurn,
  kLast,  ///< The last frame is always a key image.
};

/// What key-image selection measured on one frame (for reports and tests).
struct SelectionRecord {
  std::size_t frame = 0;
  std::size_t key_reference = 0;  ///< The key image the frame was compared with.
  double nmi = 1.0;               ///< Registered normalized MI with that key image.
  double heading_change_deg = 0.0;
  SelectionReason reason = SelectionReason::kNone;
};

/// Key-image selection over a learning sequence, one frame at a time (section II.C, Fig. 1).
/// Frame c is registered (fine mode) to the last key image I_k; it becomes the new key image when
/// M̂I(I_c, I_k) / MI(I_c, I_c) < nmi_threshold or atan(|tx| / fx) > max_heading_change_deg. The
/// first and the last frames are always key images. When the frames come with the robot's
/// odometry, a frame whose odometry heading differs from the last key image's by more than the
/// heading-change threshold is a key image too, and every key image keeps its distance along
/// the path (KeyImage::odometry). The comparator must hold no references yet; every key image is
/// added to it as it is selected.
class KeyImageSelector {
 public:
  KeyImageSelector(const MappingParameters& parameters, const CameraIntrinsics& camera,
                   ImageComparator& comparator);

  /// Offers the next frame (8-bit gray, camera-sized); returns true when it became a key image.
  /// Throws minav::InputError for an image of the wrong type or size.
  /// `odometry`: the robot's odometry at the frame; give it on every frame or on none.
  bool add_frame(const cv::Mat& image, const std::optional<KeyImagePose>& pose = std::nullopt,
                 const std::optional<OdometryPose>& odometry = std::nullopt);
  /// Offers the next two frames: the same rule as add_frame() on each, with both registered to
  /// the last key image at once (ImageComparator::compare_frames) unless the first becomes a key
  /// image, in which case the second is registered to it. Returns which became key images.
  std::pair<bool, bool> add_frames(
      const cv::Mat& first, const std::optional<KeyImagePose>& first_pose, const cv::Mat& second,
      const std::optional<KeyImagePose>& second_pose,
      const std::optional<OdometryPose>& first_odometry = std::nullopt,
      const std::optional<OdometryPose>& second_odometry = std::nullopt);

  /// Ends the sequence: the last frame becomes a key image if it is not one already. Needs at
  /// least two frames (throws minav::InputError otherwise). The selector is spent afterwards.
  [[nodiscard]] KeyImageMap finish();

  /// One record per frame offered so far.
  [[nodiscard]] const std::vector<SelectionRecord>& records() const { return records_; }

 private:
  void store(const cv::Mat& image, std::size_t frame, const std::optional<KeyImagePose>& pose,
             const std::optional<KeyImageOdometry>& odometry);
  void check_frame(const cv::Mat& image, std::size_t frame) const;
  // The distance driven up to this frame's odometry (every frame's, in order).
  std::optional<KeyImageOdometry> follow(const std::optional<OdometryPose>& odometry,
                                         std::size_t frame);
  // The rule applied to a registered frame; stores it when it is a key image.
  bool decide(const cv::Mat& image, const std::optional<KeyImagePose>& pose,
              const std::optional<KeyImageOdometry>& odometry, SelectionRecord record,
              const Comparison& c);

  MappingParameters parameters_;
  CameraIntrinsics camera_;
  ImageComparator* comparator_;
  KeyImageMap map_;
  std::vector<SelectionRecord> records_;
  cv::Mat last_image_;
  std::optional<KeyImagePose> last_pose_;
  std::optional<KeyImageOdometry> offered_odometry_;     // of the last frame offered
  std::optional<KeyImageOdometry> last_image_odometry_;  // of last_image_
  bool finished_ = false;
};

}  // namespace minav::navigation
