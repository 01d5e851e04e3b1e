// Fuzz target: JPEG bytes through minav's libjpeg decoder (core/image_file.cpp). Inputs without
// the JPEG start of image (FF D8 FF) would go to OpenCV's imgcodecs, not minav's code: they are
// skipped (and kept out of the corpus). CMYK JPEGs, which minav hands to imgcodecs, still reach
// it.
#include <cstdint>

#include "tests/fuzz/fuzz_image.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 3 || data[0] != 0xFF || data[1] != 0xD8 || data[2] != 0xFF)
    return -1;
  minav::fuzz::decode_every_mode({data, size});
  return 0;
}
