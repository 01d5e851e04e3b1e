#pragma once
// What the fuzz targets share: which exceptions count as a refused input, and a scratch folder
// for the loaders that only read files.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>

#include "core/error.hpp"
#include "core/log.hpp"

namespace minav::fuzz {

/// Runs `load` on one input. A loader refuses an input by throwing minav::InputError, the one
/// exception the minav CLI maps to exit code 2 ("bad input"); it is caught here. Anything else
/// (another exception, which the CLI would report as an internal error, a crash, a hang, a
/// sanitizer report) escapes, and libFuzzer reports it with the input. With MINAV_FUZZ_VERBOSE
/// set in the environment, the refusals and the loaders' log messages are printed (to see why a
/// seed is refused); otherwise the log is silent, as warnings on every other input would drown
/// libFuzzer's own output.
template <class Load>
void load_or_refuse(Load&& load) {
  static const bool verbose = [] {
    const bool on = std::getenv("MINAV_FUZZ_VERBOSE") != nullptr;
    if (!on)
      minav::log::set_sink([](minav::log::Level, std::string_view) {});
    return on;
  }();
  try {
    load();
    if (verbose)
      std::fprintf(stderr, "loaded\n");
  } catch (const minav::InputError& e) {
    if (verbose)
      std::fprintf(stderr, "refused: %s\n", e.what());
  }
}

/// A folder of this process alone under the system's temporary folder (the pid in its name, so
/// that parallel fuzzing jobs do not share it), removed when the process ends normally.
class ScratchFolder {
 public:
  explicit ScratchFolder(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("minav-fuzz-" + name + "-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

  /// Writes `bytes` to the file `name` of the folder (replacing it) and returns its path.
  std::filesystem::path write(const std::string& name, std::string_view bytes) const {
    const std::filesystem::path file = path_ / name;
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return file;
  }

 private:
  std::filesystem::path path_;
};

/// The bytes of a fuzz input as text.
inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace minav::fuzz
