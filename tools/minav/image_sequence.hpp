#pragma once

#include <filesystem>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

namespace minav::cli {

/// The image files of a folder, sorted by name (png, jpg, jpeg, pgm, ppm, bmp, tif, tiff).
/// Throws minav::InputError when the folder does not exist or holds no image.
[[nodiscard]] std::vector<std::filesystem::path> list_images(const std::filesystem::path& folder);

/// Reads an image as 8-bit gray; throws minav::InputError naming the file when it is missing or
/// unreadable.
[[nodiscard]] cv::Mat read_gray(const std::filesystem::path& file);

}  // namespace minav::cli
