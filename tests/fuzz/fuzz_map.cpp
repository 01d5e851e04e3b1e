// Fuzz target: map.yaml text through the map loader (navigation/memory/map_io). load_map reads a
// folder; the input becomes map.yaml of a scratch folder that also holds two 8 x 6 gray key
// images (key_0000.png, key_0001.png) and one 8 x 6 colour image (colour.png), so that a map.yaml
// naming them gets past the images to the checks that follow.
#include <cstdint>
#include <cstdlib>
#include <opencv2/core.hpp>

#include "core/image_file.hpp"
#include "navigation/memory/map_io.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

const minav::fuzz::ScratchFolder& folder() {
  static const minav::fuzz::ScratchFolder scratch("map");
  static const bool images = [] {
    cv::Mat gray(6, 8, CV_8UC1);
    for (int y = 0; y < gray.rows; ++y) {
      for (int x = 0; x < gray.cols; ++x)
        gray.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(16 * x + 8 * y);
    }
    const cv::Mat colour(6, 8, CV_8UC3, cv::Scalar(10, 200, 30));
    return minav::io::write_image(scratch.path() / "key_0000.png", gray) &&
           minav::io::write_image(scratch.path() / "key_0001.png", 255 - gray) &&
           minav::io::write_image(scratch.path() / "colour.png", colour);
  }();
  if (!images)
    std::abort();
  return scratch;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const minav::fuzz::ScratchFolder& scratch = folder();
  scratch.write(minav::navigation::kMapFileName, minav::fuzz::as_text(data, size));
  minav::fuzz::load_or_refuse([&] { (void)minav::navigation::load_map(scratch.path()); });
  return 0;
}
