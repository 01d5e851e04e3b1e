#include "navigation/mi/kernels.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>

namespace minav::navigation::internal {

namespace {

// Probabilities below this are treated as empty cells (guarded logs and divisions).
constexpr double kMinProbability = 1e-12;

// Base bin clamped to [0, bins - 1] so all 4 padded indices stay inside the (bins + 3) grid even
// for values a rounding error outside [0, bins - 1]; the fraction then continues the same
// polynomial piece, which keeps values and derivatives consistent.
inline void split_clamped(float v, int bins, int& b, float& f) {
  b = static_cast<int>(std::floor(v));
  b = std::clamp(b, 0, bins - 1);
  f = v - static_cast<float>(b);
}

// Adds the outer product of 4 reference vectors u[a][0..S) and 4 current weights w[b] into the
// padded grid at (a0 + a, b0 + b): the 4 x 4 Parzen support of one sample pair (eq. 13-15).
template <int S>
inline void add_4x4(float* grid, int n, int a0, int b0, const float (&u)[4][S], const float* w) {
  for (int a = 0; a < 4; ++a) {
    float* cell = grid + (static_cast<ptrdiff_t>(a0 + a) * n + b0) * S;
    for (int b = 0; b < 4; ++b) {
      const float wb = w[b];
      for (int s = 0; s < S; ++s)
        cell[b * S + s] += u[a][s] * wb;
    }
  }
}

void flush(HistogramScratch& scratch, size_t size) {
  for (size_t i = 0; i < size; ++i) {
    scratch.total[i] += scratch.row[i];
    scratch.row[i] = 0.0f;
  }
}

// The translation kernel for a given number of values per cell: 1 (value), 3 (gradient) or 6
// (Hessian) with K = 2.
template <int S>
void translation_kernel(const ReferenceImage::Level& ref, int bins, const float* cur, double tx,
                        double ty, int row_step, HistogramScratch& scratch, double& count) {
  const int w = ref.width;
  const int h = ref.height;
  const int n = padded(bins);
  // Sample position x - t = x + ix + ax with integer ix and ax in [0, 1): constant bilinear
  // weights over the whole image for a translation.
  const double fxs = std::floor(-tx);
  const double fys = std::floor(-ty);
  const int ix = static_cast<int>(fxs);
  const int iy = static_cast<int>(fys);
  const float ax = static_cast<float>(-tx - fxs);
  const float ay = static_cast<float>(-ty - fys);
  const int x_lo = std::max(0, -ix);
  const int x_hi = std::min(w - 1, (ax == 0.0f ? w - 1 : w - 2) - ix);
  const int y_lo = std::max(0, -iy);
  const int y_hi = std::min(h - 1, (ay == 0.0f ? h - 1 : h - 2) - iy);
  const size_t grid = static_cast<size_t>(n) * n * S;
  count = 0.0;
  if (x_lo > x_hi || y_lo > y_hi)
    return;
  const float w00 = (1.0f - ax) * (1.0f - ay);
  const float w01 = ax * (1.0f - ay);
  const float w10 = (1.0f - ax) * ay;
  const float w11 = ax * ay;
  const int dx1 = ax == 0.0f ? 0 : 1;
  const int dy1 = ay == 0.0f ? 0 : w;
  for (int y = y_lo; y <= y_hi; y += row_step) {
    const float* c0 = cur + static_cast<ptrdiff_t>(y + iy) * w + ix;
    const size_t row = static_cast<size_t>(y) * w;
    const float* v = ref.v.data() + row;
    for (int x = x_lo; x <= x_hi; ++x) {
      const float* c = c0 + x;
      const float cv = w00 * c[0] + w01 * c[dx1] + w10 * c[dy1] + w11 * c[dy1 + dx1];
      int b0;
      float fb;
      split_clamped(cv, bins, b0, fb);
      float wb[4];
      bspline_weights(fb, wb);
      int a0;
      float fa;
      split_clamped(v[x], bins, a0, fa);
      float u[4][S];
      if constexpr (S == 1) {
        float wa[4];
        bspline_weights(fa, wa);
        for (int a = 0; a < 4; ++a)
          u[a][0] = wa[a];
      } else {
        float wa[4], da[4], d2a[4];
        bspline_weights_d2(fa, wa, da, d2a);
        const size_t i = row + static_cast<size_t>(x);
        const float jx = ref.gx[i];
        const float jy = ref.gy[i];
        for (int a = 0; a < 4; ++a) {
          u[a][0] = wa[a];
          u[a][1] = da[a] * jx;
          u[a][2] = da[a] * jy;
          if constexpr (S == 6) {
            // d2 phi / d delta2 = phi'' J J^T + phi' (Hessian of v), eq. (17) with L = I.
            u[a][3] = d2a[a] * jx * jx + da[a] * ref.gxx[i];
            u[a][4] = d2a[a] * jx * jy + da[a] * ref.gxy[i];
            u[a][5] = d2a[a] * jy * jy + da[a] * ref.gyy[i];
          }
        }
      }
      add_4x4<S>(scratch.row.data(), n, a0, b0, u, wb);
    }
    count += x_hi - x_lo + 1;
    flush(scratch, grid);
  }
}

}  // namespace

void HistogramScratch::ensure(int bins, int stride) {
  const size_t size = static_cast<size_t>(padded(bins)) * padded(bins) * stride;
  if (row.size() < size)
    row.resize(size);
  if (total.size() < size)
    total.resize(size);
  std::fill(row.begin(), row.begin() + static_cast<ptrdiff_t>(size), 0.0f);
  std::fill(total.begin(), total.begin() + static_cast<ptrdiff_t>(size), 0.0);
}

double mi_from_joint(const double* h, int n, double count) {
  double mi = 0.0;
  mi_from_histograms(h, n, 1, 0, 0, count, mi, nullptr, nullptr);
  return mi;
}

void mi_from_histograms(const double* total, int n, int stride, int K, int order, double count,
                        double& mi, double* gradient, double* hessian) {
  mi = 0.0;
  for (int k = 0; k < K; ++k)
    gradient[k] = 0.0;
  for (int k = 0; k < K * K; ++k)
    hessian[k] = 0.0;
  if (count <= 0.0)
    return;
  const double inv = 1.0 / count;
  // Marginals (and the reference marginal's derivatives, used by the Hessian).
  double pa[67] = {};
  double pb[67] = {};
  double dpa[67][2] = {};
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      const double* cell = total + (static_cast<ptrdiff_t>(a) * n + b) * stride;
      const double p = cell[0] * inv;
      pa[a] += p;
      pb[b] += p;
      for (int k = 0; k < K && order >= 1; ++k)
        dpa[a][k] += cell[1 + k] * inv;
    }
  }
  for (int a = 0; a < n; ++a) {
    if (pa[a] <= kMinProbability)
      continue;
    const double log_pa = std::log(pa[a]);
    for (int b = 0; b < n; ++b) {
      const double* cell = total + (static_cast<ptrdiff_t>(a) * n + b) * stride;
      const double p = cell[0] * inv;
      if (p <= kMinProbability || pb[b] <= kMinProbability)
        continue;
      const double log_cond = std::log(p) - log_pa;  // log(p_ab / p_a)
      mi += p * (log_cond - std::log(pb[b]));
      if (order < 1)
        continue;
      double dp[2] = {0.0, 0.0};
      for (int k = 0; k < K; ++k) {
        dp[k] = cell[1 + k] * inv;
        gradient[k] += dp[k] * log_cond;  // eq. (11)
      }
      if (order < 2)
        continue;
      // eq. (12): H_p log(p_ab / p_a) + L_p^T L_p / p_ab (the -1/p_a part is added per row).
      int s = 1 + K;
      for (int k = 0; k < K; ++k) {
        for (int l = k; l < K; ++l, ++s) {
          const double term = cell[s] * inv * log_cond + dp[k] * dp[l] / p;
          hessian[k * K + l] += term;
          if (l != k)
            hessian[l * K + k] += term;
        }
      }
    }
    if (order >= 2) {
      for (int k = 0; k < K; ++k) {
        for (int l = 0; l < K; ++l)
          hessian[k * K + l] -= dpa[a][k] * dpa[a][l] / pa[a];
      }
    }
  }
}

void evaluate_translation(const ReferenceImage::Level& ref, int bins, const float* cur, double tx,
                          double ty, Order order, int row_step, HistogramScratch& scratch,
                          Evaluation& out) {
  const int n = padded(bins);
  const int stride = order == Order::kValue ? 1 : (order == Order::kGradient ? 3 : 6);
  scratch.ensure(bins, stride);
  double count = 0.0;
  switch (order) {
    case Order::kValue:
      translation_kernel<1>(ref, bins, cur, tx, ty, row_step, scratch, count);
      break;
    case Order::kGradient:
      translation_kernel<3>(ref, bins, cur, tx, ty, row_step, scratch, count);
      break;
    case Order::kHessian:
      translation_kernel<6>(ref, bins, cur, tx, ty, row_step, scratch, count);
      break;
  }
  out = Evaluation{};
  out.count = count;
  mi_from_histograms(scratch.total.data(), n, stride, order == Order::kValue ? 0 : 2,
                     static_cast<int>(order), count, out.mi, out.gradient, out.hessian);
}

void evaluate_rotation(const ReferenceImage::Level& ref, int bins, const float* cur, double fx,
                       double fy, HistogramScratch& scratch, Evaluation& out) {
  constexpr int S = 3;
  const int n = padded(bins);
  const int w = ref.width;
  const int h = ref.height;
  scratch.ensure(bins, S);
  const size_t grid = static_cast<size_t>(n) * n * S;
  const float ffx = static_cast<float>(fx);
  const float ffy = static_cast<float>(fy);
  for (int y = 0; y < h; ++y) {
    const size_t row = static_cast<size_t>(y) * w;
    const float yn = ref.yn[static_cast<size_t>(y)];
    for (int x = 0; x < w; ++x) {
      const size_t i = row + static_cast<size_t>(x);
      const float xn = ref.xn[static_cast<size_t>(x)];
      // The key is sampled at w_{-theta}(x) = x - theta L + theta^2 / 2 H (eq. 22-23 with
      // L = [-(1 + x^2), -xy], H = [2x(1 + x^2), y(1 + 2x^2)]), in pixels of this level.
      const float dx = ffx * (1.0f + xn * xn);
      const float dy = ffy * (xn * yn);
      const float hx = ffx * (2.0f * xn * (1.0f + xn * xn));
      const float hy = ffy * (yn * (1.0f + 2.0f * xn * xn));
      const float j = ref.gx[i] * dx + ref.gy[i] * dy;
      const float second = dx * dx * ref.gxx[i] + 2.0f * dx * dy * ref.gxy[i] +
                           dy * dy * ref.gyy[i] + ref.gx[i] * hx + ref.gy[i] * hy;
      int a0, b0;
      float fa, fb;
      split_clamped(ref.v[i], bins, a0, fa);
      split_clamped(cur[i], bins, b0, fb);
      float wa[4], da[4], d2a[4], wb[4];
      bspline_weights_d2(fa, wa, da, d2a);
      bspline_weights(fb, wb);
      float u[4][S];
      for (int a = 0; a < 4; ++a) {
        u[a][0] = wa[a];
        u[a][1] = da[a] * j;                        // eq. (16)
        u[a][2] = d2a[a] * j * j + da[a] * second;  // eq. (17)
      }
      add_4x4<S>(scratch.row.data(), n, a0, b0, u, wb);
    }
    flush(scratch, grid);
  }
  out = Evaluation{};
  out.count = static_cast<double>(w) * h;
  mi_from_histograms(scratch.total.data(), n, S, 1, 2, out.count, out.mi, out.gradient,
                     out.hessian);
}

double mi_of_values(const double* ref, const double* cur, const unsigned char* mask, int n,
                    int bins) {
  const int np = padded(bins);
  std::vector<double> hist(static_cast<size_t>(np) * np, 0.0);
  double count = 0.0;
  const auto split = [bins](double v, int& b, double& f) {
    b = std::clamp(static_cast<int>(std::floor(v)), 0, bins - 1);
    f = v - b;
  };
  for (int i = 0; i < n; ++i) {
    if (mask != nullptr && mask[i] == 0)
      continue;
    int a0, b0;
    double fa, fb;
    split(ref[i], a0, fa);
    split(cur[i], b0, fb);
    double wa[4], wb[4];
    bspline_weights(fa, wa);
    bspline_weights(fb, wb);
    for (int a = 0; a < 4; ++a) {
      for (int b = 0; b < 4; ++b) {
        hist[static_cast<size_t>(a0 + a) * np + static_cast<size_t>(b0 + b)] += wa[a] * wb[b];
      }
    }
    count += 1.0;
  }
  return mi_from_joint(hist.data(), np, count);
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
