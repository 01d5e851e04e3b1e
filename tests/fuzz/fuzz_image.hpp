#pragma once
// The image fuzz targets (fuzz_png, fuzz_jpeg): the bytes decoded by minav::io::decode_image in
// each of its modes.
#include <cstdint>
#include <span>

#include "core/image_file.hpp"

namespace minav::fuzz {

/// Decodes `bytes` as gray, colour and unchanged. decode_image never throws: it returns an empty
/// image for bytes it cannot read, so any exception is a finding. A decoded image must have the
/// channels its mode promises.
inline void decode_every_mode(std::span<const std::uint8_t> bytes) {
  const cv::Mat gray = io::decode_image(bytes, io::ImageMode::kGray);
  const cv::Mat color = io::decode_image(bytes, io::ImageMode::kColor);
  const cv::Mat unchanged = io::decode_image(bytes, io::ImageMode::kUnchanged);
  if ((!gray.empty() && gray.type() != CV_8UC1) || (!color.empty() && color.type() != CV_8UC3))
    __builtin_trap();
  // The same bytes give the same pixel grid whatever the mode.
  if (!gray.empty() && !unchanged.empty() && gray.size() != unchanged.size())
    __builtin_trap();
}

}  // namespace minav::fuzz
