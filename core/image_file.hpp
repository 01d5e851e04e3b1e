#pragma once
// Reading and writing image files. PNG and JPEG, the formats of glTF textures and of minav's own
// outputs, go through libpng and libjpeg directly; any other format through OpenCV's imgcodecs,
// loaded on first need. So a run does not load imgcodecs and the hundred-odd libraries it pulls
// in (GDAL, codecs for medical and video formats): about 0.13 s of every start of minav.
//
// The decoded pixels are those of cv::imread / cv::imdecode with IMREAD_GRAYSCALE, IMREAD_COLOR
// and IMREAD_UNCHANGED (the tests compare them), except that the EXIF orientation of a JPEG is
// not applied: a texture's texels are used as stored.
#include <cstdint>
#include <filesystem>
#include <opencv2/core/mat.hpp>
#include <span>
#include <string>

namespace minav::io {

enum class ImageMode {
  kGray,       ///< 8-bit, 1 channel (colour converted as cv::imread does).
  kColor,      ///< 8-bit, 3 channels, BGR.
  kUnchanged,  ///< As stored: 1, 3 (BGR) or 4 (BGRA) channels, 8 or 16 bits.
};

/// The most pixels a PNG or JPEG may have (8192 x 8192, the largest camera a scenario has, or
/// e.g. a 16384 x 4096 texture); larger ones are not decoded.
inline constexpr std::uint64_t kMaxImagePixels = std::uint64_t{1} << 26;

/// Decodes an image held in memory; an empty Mat when the bytes are not a readable image (or a
/// PNG or JPEG of more than kMaxImagePixels).
[[nodiscard]] cv::Mat decode_image(std::span<const std::uint8_t> bytes, ImageMode mode);

/// Reads and decodes an image file; an empty Mat when it cannot be read or decoded.
[[nodiscard]] cv::Mat read_image(const std::filesystem::path& file, ImageMode mode);

/// Writes an 8-bit gray or BGR image; the format follows the extension (.png natively, others
/// through imgcodecs). False when the file cannot be written or the format is not supported; the
/// reason then goes to `error` when it is given.
bool write_image(const std::filesystem::path& file, const cv::Mat& image,
                 std::string* error = nullptr);

}  // namespace minav::io
