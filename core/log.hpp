#pragma once

#include <functional>
#include <string_view>

namespace minav::log {

enum class Level { kDebug = 0, kInfo = 1, kWarning = 2, kError = 3 };

/// The one sink every library writes through. The default writes warnings and errors to stderr;
/// the CLI installs its own (verbosity, progress line). Libraries never write to std::cout.
using Sink = std::function<void(Level, std::string_view)>;

/// Replaces the sink; returns the previous one. Not thread-safe: set it before running work.
Sink set_sink(Sink sink);

/// Writes one message through the current sink.
void write(Level level, std::string_view message);

inline void debug(std::string_view message) {
  write(Level::kDebug, message);
}
inline void info(std::string_view message) {
  write(Level::kInfo, message);
}
inline void warning(std::string_view message) {
  write(Level::kWarning, message);
}
inline void error(std::string_view message) {
  write(Level::kError, message);
}

}  // namespace minav::log
