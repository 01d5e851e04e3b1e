// Fuzz target: PNG bytes through minav's libpng decoder (core/image_file.cpp). Inputs without the
// PNG signature would go to OpenCV's imgcodecs, not minav's code: they are skipped (and kept out
// of the corpus).
#include <cstdint>
#include <cstring>

#include "tests/fuzz/fuzz_image.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (size < sizeof kSignature || std::memcmp(data, kSignature, sizeof kSignature) != 0)
    return -1;
  minav::fuzz::decode_every_mode({data, size});
  return 0;
}
