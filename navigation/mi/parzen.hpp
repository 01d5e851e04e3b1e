#pragma once
// Internals of the Parzen (cubic B-spline) joint histogram and its derivatives. Shared by
// mutual_information.cpp, registration.cpp and the tests.

#include <array>
#include <cmath>
#include <vector>

namespace minav::navigation::internal {

/// Cubic B-spline weights of a sample at scaled intensity v = b + f (b integer, f in [0, 1)):
/// w[k] = phi(b - 1 + k - v) for the 4 bins b - 1 .. b + 2 (eq. 13 with the cubic B-spline).
template <typename T>
inline void bspline_weights(T f, T* w) {
  const T f2 = f * f;
  const T f3 = f2 * f;
  const T g = T(1) - f;
  w[0] = g * g * g * T(1.0 / 6.0);
  w[1] = (T(3) * f3 - T(6) * f2 + T(4)) * T(1.0 / 6.0);
  w[2] = (T(-3) * f3 + T(3) * f2 + T(3) * f + T(1)) * T(1.0 / 6.0);
  w[3] = f3 * T(1.0 / 6.0);
}

/// The weights and their first and second derivatives with respect to v.
template <typename T>
inline void bspline_weights_d2(T f, T* w, T* d, T* d2) {
  bspline_weights(f, w);
  const T f2 = f * f;
  const T g = T(1) - f;
  d[0] = T(-0.5) * g * g;
  d[1] = T(1.5) * f2 - T(2) * f;
  d[2] = T(-1.5) * f2 + f + T(0.5);
  d[3] = T(0.5) * f2;
  d2[0] = g;
  d2[1] = T(3) * f - T(2);
  d2[2] = T(1) - T(3) * f;
  d2[3] = f;
}

/// Splits a scaled intensity v in [0, bins - 1] into its base bin b and fraction f such that the
/// padded histogram index of weight k is b + k (the padding offsets bin -1 to index 0). v equal to
/// bins - 1 gives b = bins - 1, f = 0 (weight 3 is then zero).
inline void split_bin(float v, int& b, float& f) {
  b = static_cast<int>(v);
  f = v - static_cast<float>(b);
}

/// Padded histogram side: bins + 3 (one bin below 0, two above bins - 1).
inline int padded(int bins) {
  return bins + 3;
}

/// Scale factor of eq. (7): v = I * (bins - 1) / 255.
inline float intensity_scale(int bins) {
  return static_cast<float>(bins - 1) / 255.0f;
}

/// MI from an unnormalized padded joint histogram h (n x n, row = reference bin a, column =
/// current bin b) with `count` samples. Zero cells are skipped (guarded logs).
double mi_from_joint(const double* h, int n, double count);

/// MI and its derivatives from interleaved unnormalized histograms: cell (a, b) of the padded
/// n x n grid holds `stride` values [h, dh_1..dh_K, d2h_11, d2h_12.., d2h_KK (upper triangle)].
/// The reference (row index a) carries the derivatives, so its marginal p_a varies (eq. 11-12):
/// dMI = sum dp_ab log(p_ab / p_a),
/// d2MI = sum d2p_ab log(p_ab / p_a) + sum dp_ab dp_ab^T / p_ab - sum_a dp_a dp_a^T / p_a.
/// (The "+1" of eq. 11-12 multiplies sum dp_ab = 0 and is dropped.) K is 0, 1 or 2 and `order`
/// 0 (value), 1 (gradient) or 2 (Hessian). Writes the gradient (K) and Hessian (K x K row-major).
void mi_from_histograms(const double* total, int n, int stride, int K, int order, double count,
                        double& mi, double* gradient, double* hessian);

}  // namespace minav::navigation::internal
