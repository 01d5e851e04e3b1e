#include "tools/minav/image_sequence.hpp"

#include <algorithm>
#include <cctype>
#include <set>

#include "core/error.hpp"
#include "core/image_file.hpp"

namespace minav::cli {

std::vector<std::filesystem::path> list_images(const std::filesystem::path& folder) {
  if (const std::string why = unreadable_folder_reason(folder); !why.empty())
    throw InputError(where_what(folder.string(), why));
  static const std::set<std::string> kExtensions = {".png", ".jpg", ".jpeg", ".pgm",
                                                    ".ppm", ".bmp", ".tif",  ".tiff"};
  std::vector<std::filesystem::path> files;
  std::error_code error;
  std::filesystem::directory_iterator it(folder, error);
  for (; !error && it != std::filesystem::directory_iterator(); it.increment(error)) {
    const std::filesystem::directory_entry& entry = *it;
    std::error_code kind;
    if (!entry.is_regular_file(kind))
      continue;
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (kExtensions.contains(ext))
      files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end(),
            [](const auto& a, const auto& b) { return a.filename() < b.filename(); });
  if (error)
    throw InputError(where_what(folder.string(), "cannot list the folder: " + error.message()));
  if (files.empty())
    throw InputError(where_what(folder.string(), "no image files in this folder"));
  return files;
}

cv::Mat read_gray(const std::filesystem::path& file) {
  if (const std::string why = unreadable_file_reason(file); !why.empty())
    throw InputError(where_what(file.string(), "cannot read the image: " + why));
  const cv::Mat image = io::read_image(file, io::ImageMode::kGray);
  if (image.empty())
    throw InputError(where_what(file.string(), "cannot read the image"));
  return image;
}

}  // namespace minav::cli
