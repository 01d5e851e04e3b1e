#pragma once
// Shifted photo pairs with known sub-pixel translations, an illumination change and an occluding
// patch, cut out of the 736 x 552 photographs in tests/data/ (shared by tests and benchmarks).

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <utility>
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

/// `source` with its content moved by (dx, dy) pixels by an exact band-limited (Fourier) shift
/// of its mirrored extension, then the 640 x 480 window at (ox, oy) cut out and rounded to 8 bits.
/// Unlike a polynomial interpolation, the shift does not blur by an amount that depends on the
/// fraction, so the pair carries no interpolation bias of its own.
inline cv::Mat fourier_shifted_window(const cv::Mat& source, double dx, double dy, int ox, int oy,
                                      int w = 640, int h = 480) {
  // The spectrum of the mirrored extension, cached per source image (tests reuse few photos).
  static std::vector<std::pair<cv::Mat, cv::Mat>> cache;
  cv::Mat spectrum;
  for (const auto& [src, spec] : cache) {
    if (src.data == source.data ||
        (src.size() == source.size() && cv::norm(src, source, cv::NORM_INF) == 0.0)) {
      spectrum = spec.clone();
      break;
    }
  }
  if (spectrum.empty()) {
    cv::Mat f;
    source.convertTo(f, CV_32F);
    cv::Mat ext;
    cv::copyMakeBorder(f, ext, 0, f.rows, 0, f.cols, cv::BORDER_REFLECT);
    cv::dft(ext, spectrum, cv::DFT_COMPLEX_OUTPUT);
    cache.emplace_back(source.clone(), spectrum.clone());
  }
  const int W = spectrum.cols;
  const int H = spectrum.rows;
  for (int v = 0; v < H; ++v) {
    const int kv = v <= H / 2 ? v : v - H;
    for (int u = 0; u < W; ++u) {
      const int ku = u <= W / 2 ? u : u - W;
      cv::Vec2f& c = spectrum.at<cv::Vec2f>(v, u);
      if ((W % 2 == 0 && u == W / 2) || (H % 2 == 0 && v == H / 2)) {
        c = cv::Vec2f(0.0f, 0.0f);  // Nyquist terms: no real-valued fractional shift exists
        continue;
      }
      const double phase = -2.0 * CV_PI * (ku * dx / W + kv * dy / H);
      const double cr = std::cos(phase), ci = std::sin(phase);
      const double re = c[0] * cr - c[1] * ci;
      const double im = c[0] * ci + c[1] * cr;
      c = cv::Vec2f(static_cast<float>(re), static_cast<float>(im));
    }
  }
  cv::Mat back;
  cv::idft(spectrum, back, cv::DFT_REAL_OUTPUT | cv::DFT_SCALE);
  cv::Mat out;
  back(cv::Rect(ox, oy, w, h)).convertTo(out, CV_8U);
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
  const int ox = (src.cols - 640) / 2;
  const int oy = (src.rows - 480) / 2;
  PhotoPair p;
  p.dx = dx;
  p.dy = dy;
  p.a = fourier_shifted_window(src, 0.0, 0.0, ox, oy);
  p.b = fourier_shifted_window(src, dx, dy, ox, oy);  // b(x) = a(x - d)
  if (perturbed) {
    const cv::Mat other = load_photo(photo_names()[(index + 1) % photo_names().size()]);
    perturb(p.b, other);
  }
  return p;
}

}  // namespace minav::test
