#pragma once

#include <cstddef>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <vector>

#include "navigation/camera_intrinsics.hpp"
#include "navigation/odometry.hpp"

namespace minav::navigation {

/// Parameters of key-image selection (section II.C, Fig. 1).
struct MappingParameters {
  /// A new key image is taken when the registered normalized MI M̂I(I_c, I_k) / MI(I_c, I_c)
  /// falls below this value (dimensionless, in (0, 1)).
  double nmi_threshold = 0.45;
  /// ... or when the registered horizontal translation, seen as a heading change
  /// atan(|tx| / fx), exceeds this many degrees (the "transformation too large" criterion that
  /// keeps key images dense through turns).
  double max_heading_change_deg = 3.0;
  /// Histogram bins N_c of the MI measurements (the paper: 8); navigation uses the same.
  int bins = 8;
  /// Registration pyramid levels (the paper: 3), refinement ending at full resolution.
  int levels = 3;

  /// Throws minav::InputError when a value is out of range.
  void validate() const;
};

/// Where a key image was taken, when known (robot or camera pose in the world, TUM convention:
/// position in metres, orientation as a unit quaternion).
struct KeyImagePose {
  double time_s = 0.0;
  double x_m = 0.0;
  double y_m = 0.0;
  double z_m = 0.0;
  double qx = 0.0;
  double qy = 0.0;
  double qz = 0.0;
  double qw = 1.0;

  friend bool operator==(const KeyImagePose&, const KeyImagePose&) = default;
};

/// One node of the topological map: the image and where it came from.
struct KeyImage {
  /// 8-bit gray, camera-sized. The selection shares the pixels with its comparator's prepared
  /// copy: treat them as read-only.
  cv::Mat image;
  std::size_t source_frame = 0;      ///< 0-based index in the learning sequence.
  std::optional<KeyImagePose> pose;  ///< Known in simulation, absent on recorded sequences.
  /// The teach's odometry at this key image, when the learning sequence came with it (every
  /// key image of a map has it or none). The navigator bounds its progress along the memory by
  /// it and steers with the taught headings.
  std::optional<KeyImageOdometry> odometry;
};

/// The visual memory: key images in the order of the learned path (section II.C). The first key
/// image is the first frame of the learning sequence and the last is its last frame.
struct KeyImageMap {
  MappingParameters parameters;
  CameraIntrinsics camera;
  std::size_t frame_count = 0;  ///< Length of the learning sequence.
  std::vector<KeyImage> key_images;

  /// Source frame index of each key image.
  [[nodiscard]] std::vector<std::size_t> key_frames() const;

  /// True when every key image has the teach's odometry.
  [[nodiscard]] bool has_odometry() const;

  /// Throws minav::InputError when the map is not usable: fewer than two key images, images not
  /// 8-bit gray or not camera-sized, source frames not strictly increasing or out of range,
  /// odometry on some key images only or with distances decreasing.
  void validate() const;
};

}  // namespace minav::navigation
