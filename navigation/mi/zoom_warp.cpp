#include "navigation/mi/zoom_warp.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <vector>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace minav::navigation::internal {
namespace {

// OpenCV's fixed point for bilinear warps (imgproc's INTER_BITS and AB_BITS): source positions
// in 1/32 pixel, computed from coordinates scaled by 1024 and rounded.
constexpr int kInterBits = 5;
constexpr int kInterTab = 1 << kInterBits;  // 32
constexpr int kAbBits = 10;
constexpr double kAbScale = 1 << kAbBits;
constexpr int kRoundDelta = (1 << kAbBits) / kInterTab / 2;  // 16

// cvRound: to nearest, ties to even (the default rounding mode).
int round_to_int(double v) {
  return static_cast<int>(std::lrint(v));
}

int saturate_short(int v) {
  return std::clamp(v, -32768, 32767);
}

// OpenCV's border clip of an index for BORDER_REPLICATE.
int clip(int i, int size) {
  return i >= 0 ? (i < size ? i : size - 1) : 0;
}

}  // namespace

void warp_axis_aligned(const cv::Mat& src, cv::Mat& dst, const cv::Matx23d& m) {
  if (src.type() != CV_8UC1 || src.empty() || m(0, 1) != 0.0 || m(1, 0) != 0.0 ||
      src.data == dst.data) {
    cv::warpAffine(src, dst, m, src.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    return;
  }
  const int w = src.cols;
  const int h = src.rows;
  // The inverse map, with the operations of cv::warpAffine (no WARP_INVERSE_MAP).
  double M[6] = {m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2)};
  double D = M[0] * M[4] - M[1] * M[3];
  D = D != 0.0 ? 1.0 / D : 0.0;
  const double a11 = M[4] * D;
  const double a22 = M[0] * D;
  M[0] = a11;
  M[1] *= -D;
  M[3] *= -D;
  M[4] = a22;
  const double b1 = -M[0] * M[2] - M[1] * M[5];
  const double b2 = -M[3] * M[2] - M[4] * M[5];
  M[2] = b1;
  M[5] = b2;
  // M[1] and M[3] are zeros: the column position depends on x alone, the row position on y
  // alone (OpenCV adds M[1] y to the column offset and M[3] x to the row position, both 0).
  const int x0 = round_to_int((M[1] * 0.0 + M[2]) * kAbScale) + kRoundDelta;

  // Per destination column: the first of the two source columns (clamped to [-1, w - 1]: the
  // row buffer below repeats its end values one place beyond each side, which is the clamping of
  // both indices) and the weights of the two, (32 - fx) and fx, packed as two 16-bit halves.
  std::vector<std::int32_t> column(static_cast<std::size_t>(w));
  std::vector<std::int32_t> weights(static_cast<std::size_t>(w));
  for (int x = 0; x < w; ++x) {
    const int adelta = round_to_int(M[0] * x * kAbScale);  // OpenCV's row term M[3] x is 0
    const int X = (x0 + adelta) >> (kAbBits - kInterBits);
    const int sx = saturate_short(X >> kInterBits);
    const int fx = X & (kInterTab - 1);
    column[static_cast<std::size_t>(x)] = std::clamp(sx, -1, w - 1) + 1;  // index in `row`
    weights[static_cast<std::size_t>(x)] = (kInterTab - fx) | (fx << 16);
  }

  dst.create(h, w, CV_8UC1);
  // The vertical blend of the two source rows, one value per source column, with one copy of the
  // first and last value on each side.
  std::vector<std::int16_t> row(static_cast<std::size_t>(w) + 2);
  for (int y = 0; y < h; ++y) {
    const int Y =
        (round_to_int((M[4] * y + M[5]) * kAbScale) + kRoundDelta) >> (kAbBits - kInterBits);
    const int sy = saturate_short(Y >> kInterBits);
    const int fy = Y & (kInterTab - 1);
    const std::uint8_t* r0 = src.ptr<std::uint8_t>(clip(sy, h));
    const std::uint8_t* r1 = src.ptr<std::uint8_t>(clip(sy + 1, h));
    std::int16_t* t = row.data() + 1;
    const int w0 = kInterTab - fy;
    for (int c = 0; c < w; ++c)
      t[c] = static_cast<std::int16_t>(w0 * r0[c] + fy * r1[c]);  // <= 32 * 255
    t[-1] = t[0];
    t[w] = t[w - 1];

    // out = ((32 - fx) t[i] + fx t[i + 1] + 512) >> 10, i = the clamped first column: the sum of
    // the four products with OpenCV's weights (32 x those here), rounded and shifted as there.
    std::uint8_t* out = dst.ptr<std::uint8_t>(y);
    const std::int16_t* base = row.data();
    int x = 0;
#if defined(__AVX2__)
    const __m256i half = _mm256_set1_epi32(1 << (2 * kInterBits - 1));
    for (; x + 8 <= w; x += 8) {
      const __m256i idx = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(column.data() + x));
      // Each 32-bit lane reads the pair (t[i], t[i + 1]).
      const __m256i pairs = _mm256_i32gather_epi32(reinterpret_cast<const int*>(base), idx, 2);
      const __m256i wx = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(weights.data() + x));
      const __m256i sum =
          _mm256_srai_epi32(_mm256_add_epi32(_mm256_madd_epi16(pairs, wx), half), 2 * kInterBits);
      // To bytes (0 ... 255 already): each 128-bit half packs its four values into its low four.
      const __m256i words = _mm256_packus_epi32(sum, sum);
      const __m256i bytes = _mm256_packus_epi16(words, words);
      const auto low = static_cast<std::uint32_t>(_mm256_extract_epi32(bytes, 0));
      const auto high = static_cast<std::uint32_t>(_mm256_extract_epi32(bytes, 4));
      std::memcpy(out + x, &low, 4);
      std::memcpy(out + x + 4, &high, 4);
    }
#endif
    for (; x < w; ++x) {
      const std::int16_t* p = base + column[static_cast<std::size_t>(x)];
      const std::int32_t wx = weights[static_cast<std::size_t>(x)];
      const int sum = (wx & 0xffff) * p[0] + (wx >> 16) * p[1];
      out[x] = static_cast<std::uint8_t>((sum + (1 << (2 * kInterBits - 1))) >> (2 * kInterBits));
    }
  }
}

}  // namespace minav::navigation::internal
