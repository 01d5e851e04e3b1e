#include "navigation/mi/kernels.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/core/base.hpp>
#include <stdexcept>
#include <string>

#include "navigation/mi/simd.hpp"

namespace minav::navigation::internal {

namespace {

// Base bin clamped to [0, bins - 1] so all 4 padded indices stay inside the (bins + 3) grid even
// for values a rounding error outside [0, bins - 1]; the fraction then continues the same
// polynomial piece, which keeps values and derivatives consistent.
inline void split_clamped(float v, int bins, int& b, float& f) {
  // Truncation then clamping equals floor then clamping (no libm call in the pixel loops).
  b = static_cast<int>(v);
  b = b < 0 ? 0 : (b > bins - 1 ? bins - 1 : b);
  f = v - static_cast<float>(b);
}

// Cubic convolution weights (Keys, a = -0.5) of the taps -1, 0, 1, 2 for a fraction t in [0, 1).
inline void cubic_weights(float t, float* w) {
  const float t2 = t * t;
  const float t3 = t2 * t;
  w[0] = -0.5f * t3 + t2 - 0.5f * t;
  w[1] = 1.5f * t3 - 2.5f * t2 + 1.0f;
  w[2] = -1.5f * t3 + 2.0f * t2 + 0.5f * t;
  w[3] = 0.5f * t3 - 0.5f * t2;
}

// Per-pixel accumulation by (reference gray code, current base bin): each pixel adds its 4
// current weights times M per-pixel values (sample weight, gradients, ...) to one table row of
// 4 * M floats; the reference's 4 Parzen weights and their derivatives, which depend only on its
// code, are applied once per table cell afterwards (expand_*). That replaces 4 x 4 x S products
// per pixel by 4 x M, and uses exact tables for 8-bit references.
template <int M>
struct Aggregator {
  float* t;
  double* td;
  int bins;
  size_t size;
  bool first = true;
  // Float partial sums are moved to double every few rows (keeps the sums exact to ~1e-7) and
  // the float table is left zero (HistogramScratch's invariant); the first flush assigns, so the
  // double table needs no clearing. Call it at least once per evaluation.
  void flush() {
    if (first) {
      for (size_t i = 0; i < size; ++i) {
        td[i] = t[i];
        t[i] = 0.0f;
      }
      first = false;
      return;
    }
    for (size_t i = 0; i < size; ++i) {
      td[i] += t[i];
      t[i] = 0.0f;
    }
  }
};

constexpr int kFlushRows = 64;

// Translation, K = 2. M = 1 (value), 3 (gradient), 9 (Hessian): per pixel
// [q, q gx, q gy, q gx^2, q gx gy, q gy^2, q gxx, q gxy, q gyy], q the sample weight.
// Each row goes through vectorizable passes (vertical then horizontal cubic convolution, base bins,
// B-spline weights times q, table cells), then one scatter pass of M four-float additions per
// pixel.
template <int M>
void translation_kernel(const ReferenceImage::Level& ref, int bins, const PaddedImage& cur,
                        double tx, double ty, int row_step, HistogramScratch& scratch,
                        double& count, int second_step = 1, double* second_count = nullptr) {
  const int w = ref.width;
  const int h = ref.height;
  const ptrdiff_t stride = cur.stride();
  // Sample position s = x - t = x + ix + ax with integer ix and ax in [0, 1): the interpolation
  // weights are the same over the whole image for a translation. Cubic convolution (Keys,
  // a = -0.5) rather than bilinear: bilinear blurs by an amount that depends on the fraction,
  // which biases the MI maximum toward integer shifts (the classic interpolation artifact).
  const double fxs = std::floor(-tx);
  const double fys = std::floor(-ty);
  const int ix = static_cast<int>(fxs);
  const int iy = static_cast<int>(fys);
  const float ax = static_cast<float>(-tx - fxs);
  const float ay = static_cast<float>(-ty - fys);
  float wx[4], wy[4];
  cubic_weights(ax, wx);
  cubic_weights(ay, wy);
  // Samples with s in (-kTaperPx, size - 1 + kTaperPx) count, with the border weight: the sample
  // domain then changes continuously with t (a hard domain edge makes MI jump each time t crosses
  // an integer, and those jumps pin the maximum to integer shifts).
  const int x_lo = std::max(0, static_cast<int>(std::floor(-kTaperPx - ix - ax)) + 1);
  const int x_hi = std::min(w - 1, static_cast<int>(std::ceil(w - 1 + kTaperPx - ix - ax)) - 1);
  const int y_lo = std::max(0, static_cast<int>(std::floor(-kTaperPx - iy - ay)) + 1);
  const int y_hi = std::min(h - 1, static_cast<int>(std::ceil(h - 1 + kTaperPx - iy - ay)) - 1);
  count = 0.0;
  if (second_count != nullptr)
    *second_count = 0.0;
  if (x_lo > x_hi || y_lo > y_hi) {
    // No sample: an empty table.
    std::fill_n(scratch.table_d.begin(), static_cast<size_t>(ref.code_count) * bins * 4 * M, 0.0);
    return;
  }
  const int cols = x_hi - x_lo + 1;
  // Interior columns (border weight 1): s in [0, w - 1].
  const int xi_lo = std::max(x_lo, ax == 0.0f ? -ix : -ix + 1);
  const int xi_hi = std::min(x_hi, w - 1 - ix - (ax == 0.0f ? 0 : 1));
  const float vmax = static_cast<float>(bins - 1);
  Aggregator<M> agg{scratch.table.data(), scratch.table_d.data(), bins,
                    static_cast<size_t>(ref.code_count) * bins * 4 * M};
  scratch.ensure_rows(w);
  const uint8_t* rank = ref.code_rank.data();
  // Column border weights (constant over the call); their sum times the row weight is the
  // row's sample count.
  float* colw = scratch.column_weight.data();
  double col_sum = 0.0;
  for (int k = 0; k < cols; ++k) {
    const int x = x_lo + k;
    colw[k] = (x < xi_lo || x > xi_hi) ? border_weight(static_cast<float>(x + ix) + ax, w) : 1.0f;
    col_sum += colw[k];
  }
  for (int k = cols; k < cols + 8; ++k)
    colw[k] = 0.0f;  // padding of the last group of eight
  float* __restrict tmp = scratch.row_tmp.data();
  float* __restrict rw = scratch.row_weights.data();
  int* __restrict cells = scratch.row_cells.data();
  float* __restrict table = scratch.table.data();
  int rows = 0;
  for (int y = y_lo; y <= y_hi; y += row_step) {
    const float wrow = border_weight(static_cast<float>(y + iy) + ay, h);
    const float* r0 = cur.origin() + static_cast<ptrdiff_t>(y + iy - 1) * stride + x_lo + ix - 1;
    const float* r1 = r0 + stride;
    const float* r2 = r1 + stride;
    const float* r3 = r2 + stride;
    // Vertical taps, then horizontal (the same float operations as the 4 x 4 sum per pixel).
    for (int k = 0; k < cols + 3; ++k)
      tmp[k] = wy[0] * r0[k] + wy[1] * r1[k] + wy[2] * r2[k] + wy[3] * r3[k];
    for (int k = cols + 3; k < cols + 11; ++k)
      tmp[k] = 0.0f;  // the vector pass below reads up to 10 columns past the row
    const size_t row = static_cast<size_t>(y) * w + static_cast<size_t>(x_lo);
    const uint8_t* code = ref.code.data() + row;
#if defined(MINAV_ROW_PASS_8)
    // Eight pixels at a time: value, base bin, weights times q, table cell.
    for (int k = 0; k < cols; k += 8) {
      const v8f v = clamp_lanes(wx[0] * load8(tmp + k) + wx[1] * load8(tmp + k + 1) +
                                    wx[2] * load8(tmp + k + 2) + wx[3] * load8(tmp + k + 3),
                                0.0f, vmax);
      v8i b = __builtin_convertvector(v, v8i);
      b = b > bins - 1 ? bins - 1 : b;
      const v8f f = v - __builtin_convertvector(b, v8f);
      const v8f q = wrow * load8(colw + k);
      v8f w0, w1, w2, w3;
      bspline_weights(f, w0, w1, w2, w3);
      store_transposed8(rw + 4 * k, q * w0, q * w1, q * w2, q * w3);
      // Codes of the group (zero past the row: those lanes carry weight 0 and are not scattered).
      v8i c = {0, 0, 0, 0, 0, 0, 0, 0};
      for (int j = 0; j < 8 && k + j < cols; ++j)
        c[j] = rank[code[k + j]];
      const v8i cell = (c * bins + b) * (4 * M);
      std::memcpy(cells + k, &cell, sizeof cell);
    }
#else
    // Four pixels at a time: value, base bin, weights times q, table cell.
    for (int k = 0; k < cols; k += 4) {
      const v4f v = clamp_lanes(wx[0] * load4(tmp + k) + wx[1] * load4(tmp + k + 1) +
                                    wx[2] * load4(tmp + k + 2) + wx[3] * load4(tmp + k + 3),
                                0.0f, vmax);
      v4i b = __builtin_convertvector(v, v4i);
      b = b > bins - 1 ? bins - 1 : b;
      const v4f f = v - __builtin_convertvector(b, v4f);
      const v4f q = wrow * load4(colw + k);
      v4f w0, w1, w2, w3;
      bspline_weights(f, w0, w1, w2, w3);
      store_transposed(rw + 4 * k, q * w0, q * w1, q * w2, q * w3);
      // Codes of the group (zero past the row: those lanes carry weight 0 and are not scattered).
      v4i c = {0, 0, 0, 0};
      for (int j = 0; j < 4 && k + j < cols; ++j)
        c[j] = rank[code[k + j]];
      const v4i cell = (c * bins + b) * (4 * M);
      std::memcpy(cells + k, &cell, sizeof cell);
    }
#endif
    // MI values (M = 1) read the codes only: the derivative arrays may not exist (see
    // ReferenceImage::level_codes).
    const auto at_row = [&](const std::span<const float> a) {
      return M > 1 ? a.data() + row : nullptr;
    };
    const float* gx = at_row(ref.gx);
    const float* gy = at_row(ref.gy);
    const float* gxx = at_row(ref.gxx);
    const float* gxy = at_row(ref.gxy);
    const float* gyy = at_row(ref.gyy);
    // Rows without the second-order terms (second_step > 1) take the gradient's scatter only.
    const bool second = M > 3 && rows % second_step == 0;
    if (second) {
      for_each_interleaved(cols, [&](int k) {
        float* c = table + cells[k];
        const v4f wq = load4(rw + 4 * k);
        const v4f wgx = splat4(gx[k]) * wq;
        const v4f wgy = splat4(gy[k]) * wq;
#if defined(MINAV_ROW_PASS_8)
        add8(c, wq, wgx);
        add8(c + 8, wgy, splat4(gx[k]) * wgx);
        add8(c + 16, splat4(gy[k]) * wgx, splat4(gy[k]) * wgy);
        add8(c + 24, splat4(gxx[k]) * wq, splat4(gxy[k]) * wq);
        add4(c + 32, gyy[k], wq);
#else
        add4(c, wq);
        add4(c + 4, wgx);
        add4(c + 8, wgy);
        add4(c + 12, gx[k], wgx);
        add4(c + 16, gy[k], wgx);
        add4(c + 20, gy[k], wgy);
        add4(c + 24, gxx[k], wq);
        add4(c + 28, gxy[k], wq);
        add4(c + 32, gyy[k], wq);
#endif
      });
      if (second_count != nullptr)
        *second_count += static_cast<double>(wrow) * col_sum;
    } else {
      for_each_interleaved(cols, [&](int k) {
        float* c = table + cells[k];
        const v4f wq = load4(rw + 4 * k);
        if constexpr (M > 1) {
#if defined(MINAV_ROW_PASS_8)
          add8(c, wq, splat4(gx[k]) * wq);
#else
          add4(c, wq);
          add4(c + 4, gx[k], wq);
#endif
          add4(c + 8, gy[k], wq);
        } else {
          add4(c, wq);
        }
      });
    }
    count += static_cast<double>(wrow) * col_sum;
    if (++rows % kFlushRows == 0)
      agg.flush();
  }
  agg.flush();
}

// Spreads the (code, current bin) table over the padded joint histogram and its derivative
// histograms (eq. 13-17): h += w_a T0, dh_k += phi'_a T_k, d2h_kl += phi''_a T_kl + phi'_a T_Hkl.
// A table cell's reference weights (four taps a) go to four neighbouring histogram rows, so the
// sums run on vectors of four doubles in `columns` (laid out [column][value k][row], the rows
// contiguous) that are then copied to `total` ([row][column][k]). Each histogram entry gets the
// same products in the same order (cells by code, then by current bin) as one entry at a time.
template <int M>
void expand_translation(const ReferenceImage::Level& ref, int bins, const double* td,
                        HistogramScratch& scratch, double second_scale = 1.0) {
  using v4d = double __attribute__((vector_size(32)));
  constexpr int S = M == 1 ? 1 : (M == 3 ? 3 : 6);
  const int n = padded(bins);
  const size_t column_size = static_cast<size_t>(S) * n;
  scratch.columns.assign(column_size * n, 0.0);
  double* columns = scratch.columns.data();
  const CodeTable& ct = code_table(bins);
  const v4d ss = v4d{} + second_scale;
  for (int r = 0; r < ref.code_count; ++r) {
    const int c = ref.code_list[static_cast<size_t>(r)];
    v4d wa, da, d2a;
    std::memcpy(&wa, ct.w[c], sizeof wa);
    std::memcpy(&da, ct.d[c], sizeof da);
    std::memcpy(&d2a, ct.d2[c], sizeof d2a);
    for (int b0 = 0; b0 < bins; ++b0) {
      const double* cell = td + (static_cast<size_t>(r) * bins + static_cast<size_t>(b0)) * (4 * M);
      if (cell[0] == 0.0 && cell[1] == 0.0 && cell[2] == 0.0 && cell[3] == 0.0)
        continue;
      for (int b = 0; b < 4; ++b) {
        double* out = columns + static_cast<size_t>(b0 + b) * column_size + ct.a0[c];
        const auto t = [&](int m) { return v4d{} + cell[m * 4 + b]; };
        const auto add = [&](int k, v4d v) {
          v4d o;
          std::memcpy(&o, out + static_cast<size_t>(k) * n, sizeof o);
          o += v;
          std::memcpy(out + static_cast<size_t>(k) * n, &o, sizeof o);
        };
        add(0, wa * t(0));
        if constexpr (M > 1) {
          add(1, da * t(1));
          add(2, da * t(2));
        }
        if constexpr (M > 3) {
          add(3, ss * (d2a * t(3) + da * t(6)));
          add(4, ss * (d2a * t(4) + da * t(7)));
          add(5, ss * (d2a * t(5) + da * t(8)));
        }
      }
    }
  }
  double* total = scratch.total.data();
  for (int j = 0; j < n; ++j) {
    for (int k = 0; k < S; ++k) {
      const double* in =
          columns + static_cast<size_t>(j) * column_size + static_cast<size_t>(k) * n;
      for (int a = 0; a < n; ++a)
        total[(static_cast<size_t>(a) * n + j) * S + k] = in[a];
    }
  }
}

}  // namespace

CodeTable::CodeTable(int bins) {
  const double scale = static_cast<double>(bins - 1) / 255.0;
  for (int c = 0; c < 256; ++c) {
    const double v = c * scale;
    a0[c] = std::clamp(static_cast<int>(std::floor(v)), 0, bins - 1);
    bspline_weights_d2(v - a0[c], w[c], d[c], d2[c]);
  }
}

const CodeTable& code_table(int bins) {
  static thread_local std::vector<std::unique_ptr<CodeTable>> tables(65);
  auto& t = tables[static_cast<size_t>(bins)];
  if (!t)
    t = std::make_unique<CodeTable>(bins);
  return *t;
}

void HistogramScratch::ensure(int bins, int stride, int values) {
  const size_t size = static_cast<size_t>(padded(bins)) * padded(bins) * stride;
  if (total.size() < size)
    total.resize(size);
  std::fill(total.begin(), total.begin() + static_cast<ptrdiff_t>(size), 0.0);
  const size_t tsize = static_cast<size_t>(256) * bins * 4 * values;
  if (table.size() < tsize)
    table.resize(tsize);
  if (table_d.size() < tsize)
    table_d.resize(tsize);
  // The float table is zero here: resize() zeroes new entries and every kernel's last flush
  // clears what it used. The double table is overwritten by each kernel's first flush.
}

void HistogramScratch::ensure_rows(int width) {
  const size_t w = static_cast<size_t>(width);
  // Room for a last group of eight pixels past the width (vector passes).
  if (row_tmp.size() < w + 16) {
    column_weight.resize(w + 8);
    row_tmp.resize(w + 16);
    row_cells.resize(w + 8);
    row_weights.resize(4 * w + 32);
  }
}

float border_weight(float s, int size) {
  float d = std::min(s, static_cast<float>(size - 1) - s);  // distance inside the image
  if (d >= 0.0f)
    return 1.0f;
  const float u = std::max(0.0f, 1.0f + d / kTaperPx);
  return u * u * (3.0f - 2.0f * u);  // smoothstep: C1 in t
}

void pad_image(const cv::Mat& scaled, PaddedImage& out) {
  cv::copyMakeBorder(scaled, out.buffer, kPadPx, kPadPx, kPadPx, kPadPx, cv::BORDER_REPLICATE);
}

void evaluate_translation(const ReferenceImage::Level& ref, int bins, const PaddedImage& cur,
                          double tx, double ty, Order order, int row_step,
                          HistogramScratch& scratch, Evaluation& out) {
  const int n = padded(bins);
  const int stride = order == Order::kValue ? 1 : (order == Order::kGradient ? 3 : 6);
  double count = 0.0;
  switch (order) {
    case Order::kValue:
      scratch.ensure(bins, stride, 1);
      translation_kernel<1>(ref, bins, cur, tx, ty, row_step, scratch, count);
      expand_translation<1>(ref, bins, scratch.table_d.data(), scratch);
      break;
    case Order::kGradient:
      scratch.ensure(bins, stride, 3);
      translation_kernel<3>(ref, bins, cur, tx, ty, row_step, scratch, count);
      expand_translation<3>(ref, bins, scratch.table_d.data(), scratch);
      break;
    case Order::kHessian:
      scratch.ensure(bins, stride, 9);
      translation_kernel<9>(ref, bins, cur, tx, ty, row_step, scratch, count);
      expand_translation<9>(ref, bins, scratch.table_d.data(), scratch);
      break;
    case Order::kHessianHalfRows: {
      scratch.ensure(bins, stride, 9);
      double second = 0.0;
      translation_kernel<9>(ref, bins, cur, tx, ty, row_step, scratch, count, 2, &second);
      // The second-order histograms of half the rows, scaled to all samples.
      expand_translation<9>(ref, bins, scratch.table_d.data(), scratch,
                            second > 0.0 ? count / second : 0.0);
      break;
    }
  }
  out = Evaluation{};
  out.count = count;
  const int k = order == Order::kValue ? 0 : 2;
  const int o = order == Order::kValue ? 0 : (order == Order::kGradient ? 1 : 2);
  mi_from_histograms(scratch.total.data(), n, stride, k, o, count, out.mi, out.gradient,
                     out.hessian);
}

void evaluate_rotation(const ReferenceImage::Level& ref, int bins, const float* cur,
                       const uint8_t* cur8, HistogramScratch& scratch, Evaluation& out) {
  constexpr int M = 4;  // per pixel [1, J, J^2, second derivative]
  constexpr int S = 3;
  const int n = padded(bins);
  const int w = ref.width;
  const int h = ref.height;
  scratch.ensure(bins, S, M);
  Aggregator<M> agg{scratch.table.data(), scratch.table_d.data(), bins,
                    static_cast<size_t>(ref.code_count) * bins * 4 * M};
  const uint8_t* rank = ref.code_rank.data();
  // An 8-bit current image (level 0) takes its bins and weights from a 256-entry table.
  int lut_b[256];
  float lut_w[256][4];
  if (cur8 != nullptr) {
    const float scale = intensity_scale(bins);
    for (int g = 0; g < 256; ++g) {
      float f;
      split_clamped(static_cast<float>(g) * scale, bins, lut_b[g], f);
      bspline_weights(f, lut_w[g]);
    }
  }
  scratch.ensure_rows(w);
  int* __restrict cells = scratch.row_cells.data();
  float* __restrict rw = scratch.row_weights.data();
  float* __restrict table = scratch.table.data();
  const float vmax = static_cast<float>(bins - 1);
  for (int y = 0; y < h; ++y) {
    const size_t row = static_cast<size_t>(y) * w;
    const float* rj = ref.rot_j.data() + row;
    const float* rs = ref.rot_s.data() + row;
    const uint8_t* code = ref.code.data() + row;
    if (cur8 != nullptr) {
      const uint8_t* c8 = cur8 + row;
      for (int x = 0; x < w; ++x) {
        float* c = table + (static_cast<int>(rank[code[x]]) * bins + lut_b[c8[x]]) * (4 * M);
        const v4f wb = load4(lut_w[c8[x]]);
        const v4f wj = splat4(rj[x]) * wb;
        add4(c, wb);
        add4(c + 4, wj);
        add4(c + 8, rj[x], wj);
        add4(c + 12, rs[x], wb);
      }
    } else {
      // Base bins, B-spline weights and table cells of four pixels at a time.
      const float* v0 = cur + row;
      for (int x = 0; x < w; x += 4) {
        v4f v = splat4(0.0f);
        v4i c = {0, 0, 0, 0};
        for (int k = 0; k < 4 && x + k < w; ++k) {
          v[k] = v0[x + k];
          c[k] = rank[code[x + k]];
        }
        v = clamp_lanes(v, 0.0f, vmax);
        v4i b = __builtin_convertvector(v, v4i);
        b = b > bins - 1 ? bins - 1 : b;
        v4f w0, w1, w2, w3;
        bspline_weights(v - __builtin_convertvector(b, v4f), w0, w1, w2, w3);
        store_transposed(rw + 4 * x, w0, w1, w2, w3);
        const v4i cell = (c * bins + b) * (4 * M);
        std::memcpy(cells + x, &cell, sizeof cell);
      }
      for (int x = 0; x < w; ++x) {
        float* c = table + cells[x];
        const v4f wb = load4(rw + 4 * x);
        const v4f wj = splat4(rj[x]) * wb;
        add4(c, wb);
        add4(c + 4, wj);
        add4(c + 8, rj[x], wj);
        add4(c + 12, rs[x], wb);
      }
    }
    if ((y + 1) % kFlushRows == 0)
      agg.flush();
  }
  agg.flush();
  // Spread: h += w_a T0, dh += phi'_a T1, d2h += phi''_a T2 + phi'_a T3.
  const CodeTable& ct = code_table(bins);
  const double* td = scratch.table_d.data();
  double* total = scratch.total.data();
  for (int r = 0; r < ref.code_count; ++r) {
    const int c = ref.code_list[static_cast<size_t>(r)];
    for (int b0 = 0; b0 < bins; ++b0) {
      const double* cell = td + (static_cast<size_t>(r) * bins + static_cast<size_t>(b0)) * (4 * M);
      if (cell[0] == 0.0 && cell[1] == 0.0 && cell[2] == 0.0 && cell[3] == 0.0)
        continue;
      for (int a = 0; a < 4; ++a) {
        double* o = total + (static_cast<size_t>(ct.a0[c] + a) * n + static_cast<size_t>(b0)) * S;
        for (int b = 0; b < 4; ++b) {
          o[b * S + 0] += ct.w[c][a] * cell[0 * 4 + b];
          o[b * S + 1] += ct.d[c][a] * cell[1 * 4 + b];
          o[b * S + 2] += ct.d2[c][a] * cell[2 * 4 + b] + ct.d[c][a] * cell[3 * 4 + b];
        }
      }
    }
  }
  out = Evaluation{};
  out.count = static_cast<double>(w) * h;
  mi_from_histograms(total, n, S, 1, 2, out.count, out.mi, out.gradient, out.hessian);
}

void scale_image(const cv::Mat& gray8, int bins, cv::Mat& scaled) {
  gray8.convertTo(scaled, CV_32F, static_cast<double>(intensity_scale(bins)));
}

void check_gray8(const cv::Mat& image, const char* name) {
  if (image.empty() || image.type() != CV_8UC1) {
    throw std::invalid_argument(std::string(name) +
                                ": expected a non-empty 8-bit single-channel image");
  }
}

void check_bins(int bins) {
  if (bins < 2 || bins > 64) {
    throw std::invalid_argument("bins: expected a value in [2, 64], got " + std::to_string(bins));
  }
}

}  // namespace minav::navigation::internal
