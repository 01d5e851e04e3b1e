#include "core/log.hpp"

#include <cstdio>
#include <utility>

namespace minav::log {
namespace {

const char* level_name(Level level) {
  switch (level) {
    case Level::kDebug:
      return "debug";
    case Level::kInfo:
      return "info";
    case Level::kWarning:
      return "warning";
    case Level::kError:
      return "error";
  }
  return "?";
}

void default_sink(Level level, std::string_view message) {
  if (level < Level::kWarning)
    return;
  std::fprintf(stderr, "minav: %s: %.*s\n", level_name(level), static_cast<int>(message.size()),
               message.data());
}

Sink& current() {
  static Sink sink = default_sink;
  return sink;
}

}  // namespace

Sink set_sink(Sink sink) {
  Sink previous = std::move(current());
  current() = sink ? std::move(sink) : Sink(default_sink);
  return previous;
}

void write(Level level, std::string_view message) {
  current()(level, message);
}

}  // namespace minav::log
