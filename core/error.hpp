#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace minav {

/// Bad input from outside the program: a file, a key, a value or a command-line argument that is
/// not what was expected. The message names where the input came from (file, line, key) and what
/// was expected. The CLI maps it to exit code 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// Builds the conventional message "<where>: <what>" (e.g. "scenarios/room.yaml:12:3: unknown
/// key").
[[nodiscard]] std::string where_what(const std::string& where, const std::string& what);

/// A number for a message, to the precision it needs: six significant digits, "1e-09" rather
/// than std::to_string's "0.000000".
[[nodiscard]] std::string number_text(double value);

/// Why `file` cannot be read as a file, or "" when it can: "no such file", "is a folder", "is
/// not a regular file", or what the system says of the path (a loop of symbolic links, a name
/// too long). Never throws.
[[nodiscard]] std::string unreadable_file_reason(const std::filesystem::path& file);

/// The same for a folder: "no such folder", "is not a folder", or what the system says.
[[nodiscard]] std::string unreadable_folder_reason(const std::filesystem::path& folder);

}  // namespace minav
