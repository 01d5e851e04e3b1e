#include "navigation/mi/kernels.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/core/base.hpp>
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

// Cubic convolution weights (Keys, a = -0.5) of the taps -1, 0, 1, 2 for a fraction t in [0, 1).
inline void cubic_weights(float t, float* w) {
  const float t2 = t * t;
  const float t3 = t2 * t;
  w[0] = -0.5f * t3 + t2 - 0.5f * t;
  w[1] = 1.5f * t3 - 2.5f * t2 + 1.0f;
  w[2] = -1.5f * t3 + 2.0f * t2 + 0.5f * t;
  w[3] = 0.5f * t3 - 0.5f * t2;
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
void translation_kernel(const ReferenceImage::Level& ref, int bins, const PaddedImage& cur,
                        double tx, double ty, int row_step, HistogramScratch& scratch,
                        double& count) {
  const int w = ref.width;
  const int h = ref.height;
  const int n = padded(bins);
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
  const size_t grid = static_cast<size_t>(n) * n * S;
  count = 0.0;
  if (x_lo > x_hi || y_lo > y_hi)
    return;
  // Interior columns (border weight 1): s in [0, w - 1].
  const int xi_lo = std::max(x_lo, ax == 0.0f ? -ix : -ix + 1);
  const int xi_hi = std::min(x_hi, w - 1 - ix - (ax == 0.0f ? 0 : 1));
  const float vmax = static_cast<float>(bins - 1);
  for (int y = y_lo; y <= y_hi; y += row_step) {
    const float wrow = border_weight(static_cast<float>(y + iy) + ay, h);
    const float* r0 = cur.origin() + static_cast<ptrdiff_t>(y + iy - 1) * stride + ix - 1;
    const float* r1 = r0 + stride;
    const float* r2 = r1 + stride;
    const float* r3 = r2 + stride;
    const size_t row = static_cast<size_t>(y) * w;
    const float* v = ref.v.data() + row;
    double row_count = 0.0;
    for (int x = x_lo; x <= x_hi; ++x) {
      float cv = 0.0f;
      for (int k = 0; k < 4; ++k) {
        cv +=
            wx[k] * (wy[0] * r0[x + k] + wy[1] * r1[x + k] + wy[2] * r2[x + k] + wy[3] * r3[x + k]);
      }
      cv = std::clamp(cv, 0.0f, vmax);  // cubic convolution may overshoot
      int b0;
      float fb;
      split_clamped(cv, bins, b0, fb);
      float wb[4];
      bspline_weights(fb, wb);
      float weight = wrow;
      if (x < xi_lo || x > xi_hi) {
        weight *= border_weight(static_cast<float>(x + ix) + ax, w);
      }
      if (weight != 1.0f) {
        for (float& q : wb)
          q *= weight;
      }
      row_count += weight;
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
    count += row_count;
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

double mi_of_values(const double* ref, const double* cur, const double* weight, int n, int bins) {
  const int np = padded(bins);
  std::vector<double> hist(static_cast<size_t>(np) * np, 0.0);
  double count = 0.0;
  const auto split = [bins](double v, int& b, double& f) {
    b = std::clamp(static_cast<int>(std::floor(v)), 0, bins - 1);
    f = v - b;
  };
  for (int i = 0; i < n; ++i) {
    const double q = weight != nullptr ? weight[i] : 1.0;
    if (q == 0.0)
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
        hist[static_cast<size_t>(a0 + a) * np + static_cast<size_t>(b0 + b)] += q * wa[a] * wb[b];
      }
    }
    count += q;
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
