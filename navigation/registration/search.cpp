#include "navigation/registration/search.hpp"

#include <algorithm>
#include <cmath>

#include "navigation/mi/parzen.hpp"
#include "navigation/mi/simd.hpp"

namespace minav::navigation::internal {

namespace {

constexpr int kQ = kSearchLevels;

// Parzen data of the kQ quantized levels: level u stands for v = u (bins - 1) / (kQ - 1).
struct LevelWeights {
  int base[kQ];
  double w[kQ][4];
  explicit LevelWeights(int bins) {
    for (int u = 0; u < kQ; ++u) {
      const double v = u * static_cast<double>(bins - 1) / (kQ - 1);
      base[u] = std::clamp(static_cast<int>(std::floor(v)), 0, bins - 1);
      bspline_weights(v - base[u], w[u]);
    }
  }
};

double x_log_x(double p) {
  return p > 1e-12 ? p * std::log(p) : 0.0;
}

// MI of the pair counts (kQ x kQ, row = reference level): Parzen spread along the current axis,
// then along the reference axis, then eq. (1-6).
double mi_of_counts(const uint32_t* counts, double total, const LevelWeights& lw, int bins,
                    std::vector<double>& spread) {
  const int n = padded(bins);
  spread.assign(static_cast<size_t>(kQ) * n, 0.0);
  for (int r = 0; r < kQ; ++r) {
    double* row = spread.data() + static_cast<ptrdiff_t>(r) * n;
    for (int c = 0; c < kQ; ++c) {
      const uint32_t k = counts[r * kQ + c];
      if (k == 0)
        continue;
      for (int j = 0; j < 4; ++j)
        row[lw.base[c] + j] += k * lw.w[c][j];
    }
  }
  double joint[67 * 67];
  std::fill_n(joint, n * n, 0.0);  // only the n x n cells in use (n = bins + 3)
  for (int r = 0; r < kQ; ++r) {
    const double* row = spread.data() + static_cast<ptrdiff_t>(r) * n;
    for (int i = 0; i < 4; ++i) {
      double* out = joint + static_cast<ptrdiff_t>(lw.base[r] + i) * n;
      const double wr = lw.w[r][i];
      for (int b = 0; b < n; ++b)
        out[b] += wr * row[b];
    }
  }
  const double inv = 1.0 / total;
  double pa[67] = {};
  double pb[67] = {};
  double sum = 0.0;
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      const double p = joint[a * n + b] * inv;
      pa[a] += p;
      pb[b] += p;
      sum += x_log_x(p);
    }
  }
  for (int a = 0; a < n; ++a)
    sum -= x_log_x(pa[a]) + x_log_x(pb[a]);
  return sum;
}

// Vertex of the parabola through (-1, m0), (0, m1), (1, m2), clamped to half a step.
double parabola_vertex(double m0, double m1, double m2) {
  const double curvature = m0 - 2.0 * m1 + m2;
  if (!(curvature < 0.0))
    return 0.0;
  return std::clamp(0.5 * (m0 - m2) / curvature, -0.5, 0.5);
}

}  // namespace

SearchResult search_integer_shifts(const ReferenceImage::Level& ref, int bins,
                                   const cv::Mat& cur_scaled, int cx, int cy, int rx, int ry,
                                   SearchScratch& scratch) {
  const int w = ref.width;
  const int h = ref.height;
  const size_t size = static_cast<size_t>(w) * h;
  const LevelWeights lw(bins);
  // Quantized images: reference from its gray codes, current from its scaled intensities.
  scratch.ref_q.resize(size);
  scratch.cur_q.resize(size);
  scratch.counts.resize(static_cast<size_t>(kQ) * kQ);
  for (size_t i = 0; i < size; ++i) {
    scratch.ref_q[i] = static_cast<uint16_t>(((ref.code[i] * (kQ - 1) + 127) / 255) * kQ);
  }
  const float to_level = static_cast<float>(kQ - 1) / static_cast<float>(bins - 1);
  for (int y = 0; y < h; ++y) {
    const float* c = cur_scaled.ptr<float>(y);
    uint8_t* q = scratch.cur_q.data() + static_cast<size_t>(y) * w;
    for (int x = 0; x < w; ++x) {
      const float u = std::clamp(c[x] * to_level + 0.5f, 0.0f, static_cast<float>(kQ - 1));
      q[x] = static_cast<uint8_t>(u);
    }
  }
  const int gw = 2 * rx + 1;
  const int gh = 2 * ry + 1;
  scratch.mi.assign(static_cast<size_t>(gw) * gh, -1.0);
  SearchResult best;
  int bi = -1;
  int bj = -1;
  for (int j = 0; j < gh; ++j) {
    const int sy = cy - ry + j;
    const int y0 = std::max(0, sy);
    const int y1 = std::min(h, h + sy);
    for (int i = 0; i < gw; ++i) {
      const int sx = cx - rx + i;
      const int x0 = std::max(0, sx);
      const int x1 = std::min(w, w + sx);
      // The overlap: reference pixels x whose sample x - t lies in the current image.
      const double total = static_cast<double>(std::max(0, x1 - x0)) * std::max(0, y1 - y0);
      if (total < 0.25 * w * h)
        continue;
      uint32_t* counts = scratch.counts.data();
      std::fill(counts, counts + kQ * kQ, 0u);
      for (int y = y0; y < y1; ++y) {
        const uint16_t* r = scratch.ref_q.data() + static_cast<size_t>(y) * w;
        const uint8_t* c = scratch.cur_q.data() + static_cast<ptrdiff_t>(y - sy) * w - sx;
        // Quarters of the row interleaved: neighbouring pixels of a smooth image often count the
        // same pair, and consecutive increments of one counter wait on each other.
        for_each_interleaved(x1 - x0, [&](int k) { ++counts[r[x0 + k] + c[x0 + k]]; });
      }
      const double mi = mi_of_counts(counts, total, lw, bins, scratch.spread);
      scratch.mi[static_cast<size_t>(j) * gw + i] = mi;
      if (mi > best.mi) {
        best.mi = mi;
        bi = i;
        bj = j;
      }
    }
  }
  if (bi < 0) {
    best.tx = cx;
    best.ty = cy;
    return best;
  }
  const auto at = [&](int i, int j) { return scratch.mi[static_cast<size_t>(j) * gw + i]; };
  best.tx = cx - rx + bi;
  best.ty = cy - ry + bj;
  // Sub-pixel: only between qualifying neighbours inside the grid.
  if (bi > 0 && bi < gw - 1 && at(bi - 1, bj) >= 0.0 && at(bi + 1, bj) >= 0.0)
    best.tx += parabola_vertex(at(bi - 1, bj), best.mi, at(bi + 1, bj));
  if (bj > 0 && bj < gh - 1 && at(bi, bj - 1) >= 0.0 && at(bi, bj + 1) >= 0.0)
    best.ty += parabola_vertex(at(bi, bj - 1), best.mi, at(bi, bj + 1));
  return best;
}

}  // namespace minav::navigation::internal
