// Hessians of MI at alignment (the reference against itself), computed once per prepared level.
#include <algorithm>
#include <vector>

#include "navigation/mi/kernels.hpp"
#include "navigation/mi/simd.hpp"

namespace minav::navigation::internal {

namespace {

// Per gray code sums: [1, gx, gy, gx^2 | gx gy, gy^2, gxx, gxy | gyy, J, J^2, S] (J, S the
// rotation terms of eq. 16-17), as three four-float groups.
constexpr int kSums = 12;
constexpr int kFlushRows = 64;

}  // namespace

void alignment_hessians(const ReferenceImage::Level& ref, int bins, double* translation,
                        double* rotation) {
  const int w = ref.width;
  const int h = ref.height;
  const bool rot = rotation != nullptr && ref.rot_j.size() == ref.code.size();
  std::vector<float> sums(256 * kSums, 0.0f);
  std::vector<double> total_sums(256 * kSums, 0.0);
  for (int y = 0; y < h; ++y) {
    const size_t row = static_cast<size_t>(y) * w;
    const uint8_t* code = ref.code.data() + row;
    const float* gx = ref.gx.data() + row;
    const float* gy = ref.gy.data() + row;
    const float* gxx = ref.gxx.data() + row;
    const float* gxy = ref.gxy.data() + row;
    const float* gyy = ref.gyy.data() + row;
    const float* rj = rot ? ref.rot_j.data() + row : nullptr;
    const float* rs = rot ? ref.rot_s.data() + row : nullptr;
    for_each_interleaved(w, [&](int x) {
      float* s = sums.data() + static_cast<ptrdiff_t>(code[x]) * kSums;
      add4(s, v4f{1.0f, gx[x], gy[x], gx[x] * gx[x]});
      add4(s + 4, v4f{gx[x] * gy[x], gy[x] * gy[x], gxx[x], gxy[x]});
      if (rot)
        add4(s + 8, v4f{gyy[x], rj[x], rj[x] * rj[x], rs[x]});
      else
        s[8] += gyy[x];
    });
    if ((y + 1) % kFlushRows == 0 || y == h - 1) {
      for (size_t i = 0; i < sums.size(); ++i) {
        total_sums[i] += sums[i];
        sums[i] = 0.0f;
      }
    }
  }
  // The current side of a pixel with code c has the same base bin and weights as its reference
  // side: cell (a0 + a, a0 + b) gets w_a w_b, phi'_a w_b, phi''_a w_b times the sums (eq. 13-17).
  const int n = padded(bins);
  const CodeTable& ct = code_table(bins);
  std::vector<double> ht(static_cast<size_t>(n) * n * 6, 0.0);
  std::vector<double> hr(rot ? static_cast<size_t>(n) * n * 3 : 0, 0.0);
  for (int c = 0; c < 256; ++c) {
    const double* s = total_sums.data() + static_cast<ptrdiff_t>(c) * kSums;
    if (s[0] == 0.0)
      continue;
    const int a0 = ct.a0[c];
    for (int a = 0; a < 4; ++a) {
      for (int b = 0; b < 4; ++b) {
        const double wb = ct.w[c][b];
        const double v = ct.w[c][a] * wb, d = ct.d[c][a] * wb, d2 = ct.d2[c][a] * wb;
        const size_t cell = static_cast<size_t>(a0 + a) * n + static_cast<size_t>(a0 + b);
        double* o = ht.data() + cell * 6;
        o[0] += v * s[0];
        o[1] += d * s[1];
        o[2] += d * s[2];
        o[3] += d2 * s[3] + d * s[6];
        o[4] += d2 * s[4] + d * s[7];
        o[5] += d2 * s[5] + d * s[8];
        if (rot) {
          double* r = hr.data() + cell * 3;
          r[0] += v * s[0];
          r[1] += d * s[9];
          r[2] += d2 * s[10] + d * s[11];
        }
      }
    }
  }
  const double count = static_cast<double>(w) * h;
  double mi = 0.0;
  double gradient[2];
  mi_from_histograms(ht.data(), n, 6, 2, 2, count, mi, gradient, translation);
  if (rot)
    mi_from_histograms(hr.data(), n, 3, 1, 2, count, mi, gradient, rotation);
}

}  // namespace minav::navigation::internal
