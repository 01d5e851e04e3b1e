#pragma once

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

}  // namespace minav
