#pragma once

#include <filesystem>

#include "navigation/memory/key_image_map.hpp"

namespace minav::navigation {

/// Name of the description file inside a map folder.
inline constexpr const char* kMapFileName = "map.yaml";

/// Writes a map folder: one lossless PNG per key image (key_0000.png, ...) and map.yaml with the
/// mapping parameters, the camera intrinsics, the learning-sequence length and, per key image, its
/// file, source frame index and pose when known. Numbers are written so that they read back
/// exactly. map.yaml is written last, so an interrupted save leaves no loadable map. Creates the
/// folder if needed. Throws minav::InputError when the map is invalid or a file cannot be written.
void save_map(const KeyImageMap& map, const std::filesystem::path& folder);

/// Reads a map folder written by save_map. Strict: an unknown or missing key, a wrong type, a
/// missing or unreadable image, an image of the wrong size or type, or inconsistent frame indices
/// are refused with minav::InputError naming the file, the line and the key.
[[nodiscard]] KeyImageMap load_map(const std::filesystem::path& folder);

}  // namespace minav::navigation
