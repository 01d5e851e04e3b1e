#pragma once
// Shifted photo pairs with known sub-pixel translations, an illumination change and an occluding
// patch, cut out of the 736 x 552 photographs in tests/data/ (shared by tests and benchmarks).

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace minav::test {

inline std::string data_path(const std::string& name) {
  return std::string(MINAV_SOURCE_DIR) + "/tests/data/" + name;
}

inline const std::vector<std::string>& photo_names() {
  static const std::vector<std::string> names = {"photo_coffee.png", "photo_astronaut.png",
                                                 "photo_rocket.png"};
  return names;
}

inline cv::Mat load_photo(const std::string& name) {
  cv::Mat img = cv::imread(data_path(name), cv::IMREAD_GRAYSCALE);
  if (img.empty())
    throw std::runtime_error("cannot read " + data_path(name));
  return img;
}

/// The 640 x 480 window of `source` whose top-left corner is at (ox, oy) (sub-pixel, bicubic).
inline cv::Mat window(const cv::Mat& source, double ox, double oy, int w = 640, int h = 480) {
  cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, ox, 0, 1, oy);
  cv::Mat out;
  cv::warpAffine(source, out, m, cv::Size(w, h), cv::INTER_CUBIC | cv::WARP_INVERSE_MAP,
                 cv::BORDER_REFLECT);
  return out;
}

struct PhotoPair {
  cv::Mat a;  ///< Current image.
  cv::Mat b;  ///< Reference: a's content moved by (dx, dy), then perturbed.
  double dx = 0.0;
  double dy = 0.0;
};

/// Illumination change (gain, offset) and an occluding patch of `occluded_fraction` of the image
/// area, filled with a piece of another photograph, placed at (px, py) in fractions of the free
/// range.
inline void perturb(cv::Mat& img, const cv::Mat& occluder, double gain = 0.6, double offset = 30.0,
                    double occluded_fraction = 0.2, double px = 0.7, double py = 0.6) {
  img.convertTo(img, CV_8U, gain, offset);
  const double area = occluded_fraction * img.cols * img.rows;
  const int pw = static_cast<int>(std::round(std::sqrt(area * 4.0 / 3.0)));
  const int ph = static_cast<int>(std::round(area / pw));
  const int x0 = static_cast<int>(px * (img.cols - pw));
  const int y0 = static_cast<int>(py * (img.rows - ph));
  occluder(cv::Rect(0, 0, pw, ph)).copyTo(img(cv::Rect(x0, y0, pw, ph)));
}

/// A pair from photo `index`: b = a with its content moved by (+dx, +dy), gain 0.6, offset +30 and
/// a 20 % occluding patch (from the next photo) when `perturbed`.
inline PhotoPair make_pair(size_t index, double dx, double dy, bool perturbed = true) {
  const cv::Mat src = load_photo(photo_names()[index % photo_names().size()]);
  const double ox = 0.5 * (src.cols - 640);
  const double oy = 0.5 * (src.rows - 480);
  PhotoPair p;
  p.dx = dx;
  p.dy = dy;
  p.a = window(src, ox, oy);
  // b(x) = a(x - d): the window whose origin is moved by -d.
  p.b = window(src, ox - dx, oy - dy);
  if (perturbed) {
    const cv::Mat other = load_photo(photo_names()[(index + 1) % photo_names().size()]);
    perturb(p.b, other);
  }
  return p;
}

}  // namespace minav::test
