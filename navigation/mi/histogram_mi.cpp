// MI and its derivatives from joint histograms (eq. 2, 11, 12), and the reference MI of sample
// arrays; no per-pixel work (the histogram kernels are in kernels.cpp).
#include <algorithm>
#include <cmath>
#include <vector>

#include "navigation/mi/kernels.hpp"
#include "navigation/mi/parzen.hpp"

namespace minav::navigation::internal {

namespace {

// Probabilities below this are treated as empty cells (guarded logs and divisions).
constexpr double kMinProbability = 1e-12;

}  // namespace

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

}  // namespace minav::navigation::internal
