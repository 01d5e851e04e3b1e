#include "navigation/memory/key_image_map.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"

namespace minav::navigation {

void MappingParameters::validate() const {
  if (!(nmi_threshold > 0.0 && nmi_threshold < 1.0)) {
    throw InputError("mapping.nmi_threshold: expected a value in (0, 1), got " +
                     std::to_string(nmi_threshold));
  }
  if (!(max_heading_change_deg > 0.0 && max_heading_change_deg < 90.0)) {
    throw InputError("mapping.max_heading_change_deg: expected a value in (0, 90), got " +
                     std::to_string(max_heading_change_deg));
  }
  if (bins < 2 || bins > 64) {
    throw InputError("mapping.bins: expected a value in [2, 64], got " + std::to_string(bins));
  }
  if (levels < 1 || levels > 8) {
    throw InputError("mapping.levels: expected a value in [1, 8], got " + std::to_string(levels));
  }
}

std::vector<std::size_t> KeyImageMap::key_frames() const {
  std::vector<std::size_t> frames;
  frames.reserve(key_images.size());
  for (const KeyImage& key : key_images)
    frames.push_back(key.source_frame);
  return frames;
}

bool KeyImageMap::has_odometry() const {
  if (key_images.empty())
    return false;
  for (const KeyImage& key : key_images) {
    if (!key.odometry)
      return false;
  }
  return true;
}

void KeyImageMap::validate() const {
  parameters.validate();
  camera.validate();
  if (key_images.size() < 2) {
    throw InputError("map: expected at least two key images (first and last frame), got " +
                     std::to_string(key_images.size()));
  }
  for (std::size_t k = 0; k < key_images.size(); ++k) {
    const KeyImage& key = key_images[k];
    const std::string where = "key_images[" + std::to_string(k) + "]";
    if (key.image.empty() || key.image.type() != CV_8UC1) {
      throw InputError(where + ": expected an 8-bit gray image");
    }
    if (key.image.cols != camera.width || key.image.rows != camera.height) {
      throw InputError(where + ": image is " + std::to_string(key.image.cols) + " x " +
                       std::to_string(key.image.rows) + ", the camera is " +
                       std::to_string(camera.width) + " x " + std::to_string(camera.height));
    }
    if (key.source_frame >= frame_count) {
      throw InputError(where + ": source_frame " + std::to_string(key.source_frame) +
                       " is not below frame_count " + std::to_string(frame_count));
    }
    if (k > 0 && key.source_frame <= key_images[k - 1].source_frame) {
      throw InputError(where + ": source_frame " + std::to_string(key.source_frame) +
                       " does not follow " + std::to_string(key_images[k - 1].source_frame));
    }
    if (key.odometry.has_value() != key_images.front().odometry.has_value()) {
      throw InputError(where + ": expected odometry on every key image or on none");
    }
    if (key.odometry) {
      const KeyImageOdometry& o = *key.odometry;
      if (!std::isfinite(o.distance_m) || !std::isfinite(o.pose.x_m) ||
          !std::isfinite(o.pose.y_m) || !std::isfinite(o.pose.yaw_rad) || o.distance_m < 0.0) {
        throw InputError(where + ".odometry: expected finite values and a distance >= 0");
      }
      if (k > 0 && o.distance_m < key_images[k - 1].odometry->distance_m) {
        throw InputError(where + ".odometry.distance_m: " + std::to_string(o.distance_m) +
                         " is below the previous key image's " +
                         std::to_string(key_images[k - 1].odometry->distance_m));
      }
    }
  }
}

}  // namespace minav::navigation
