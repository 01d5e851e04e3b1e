#include "core/error.hpp"

#include <cstdio>

namespace minav {

std::string where_what(const std::string& where, const std::string& what) {
  return where.empty() ? what : where + ": " + what;
}

std::string number_text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

namespace {

// The status of `path`, or the reason it has none ("" with a status).
std::string status_of(const std::filesystem::path& path, std::filesystem::file_status& status,
                      const char* missing) {
  std::error_code error;
  status = std::filesystem::status(path, error);
  if (status.type() == std::filesystem::file_type::not_found)
    return missing;
  if (error)
    return error.message();
  return "";
}

}  // namespace

std::string unreadable_file_reason(const std::filesystem::path& file) {
  std::filesystem::file_status status;
  if (std::string reason = status_of(file, status, "no such file"); !reason.empty())
    return reason;
  if (status.type() == std::filesystem::file_type::directory)
    return "is a folder";
  if (status.type() != std::filesystem::file_type::regular)
    return "is not a regular file";
  return "";
}

std::string unreadable_folder_reason(const std::filesystem::path& folder) {
  std::filesystem::file_status status;
  if (std::string reason = status_of(folder, status, "no such folder"); !reason.empty())
    return reason;
  if (status.type() != std::filesystem::file_type::directory)
    return "is not a folder";
  return "";
}

}  // namespace minav
