#pragma once
// Four-float vectors for the histogram kernels (GCC / Clang vector extensions: SSE2 on x86-64,
// NEON on ARM, plain code elsewhere). Every operation is element-wise, so a kernel gives the same
// bits whatever the vector width the compiler picks.

#include <cstring>

namespace minav::navigation::internal {

using v4f = float __attribute__((vector_size(16)));
using v4i = int __attribute__((vector_size(16)));

inline v4f load4(const float* p) {
  v4f v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

inline void store4(float* p, v4f v) {
  std::memcpy(p, &v, sizeof v);
}

inline v4f splat4(float s) {
  return v4f{s, s, s, s};
}

/// cell[0..3] += s * w.
inline void add4(float* cell, float s, v4f w) {
  store4(cell, load4(cell) + splat4(s) * w);
}

/// cell[0..3] += w.
inline void add4(float* cell, v4f w) {
  store4(cell, load4(cell) + w);
}

/// Stores the 4 x 4 block whose columns are a, b, c, d row by row: out[4 i + j] = column_j[i]
/// (four pixels' four weights, from one vector per weight to one vector per pixel).
inline void store_transposed(float* out, v4f a, v4f b, v4f c, v4f d) {
  const v4f ab_lo = __builtin_shufflevector(a, b, 0, 4, 1, 5);
  const v4f ab_hi = __builtin_shufflevector(a, b, 2, 6, 3, 7);
  const v4f cd_lo = __builtin_shufflevector(c, d, 0, 4, 1, 5);
  const v4f cd_hi = __builtin_shufflevector(c, d, 2, 6, 3, 7);
  store4(out, __builtin_shufflevector(ab_lo, cd_lo, 0, 1, 4, 5));
  store4(out + 4, __builtin_shufflevector(ab_lo, cd_lo, 2, 3, 6, 7));
  store4(out + 8, __builtin_shufflevector(ab_hi, cd_hi, 0, 1, 4, 5));
  store4(out + 12, __builtin_shufflevector(ab_hi, cd_hi, 2, 3, 6, 7));
}

/// Cubic B-spline weights of 4 samples with fractions f (one vector per weight k, eq. 13).
inline void bspline_weights4(v4f f, v4f& w0, v4f& w1, v4f& w2, v4f& w3) {
  const v4f f2 = f * f;
  const v4f f3 = f2 * f;
  const v4f g = 1.0f - f;
  w0 = g * g * g * (1.0f / 6.0f);
  w1 = (3.0f * f3 - 6.0f * f2 + 4.0f) * (1.0f / 6.0f);
  w2 = (-3.0f * f3 + 3.0f * f2 + 3.0f * f + 1.0f) * (1.0f / 6.0f);
  w3 = f3 * (1.0f / 6.0f);
}

/// Clamps each element to [lo, hi].
inline v4f clamp4(v4f v, float lo, float hi) {
  v = v < lo ? splat4(lo) : v;
  return v > hi ? splat4(hi) : v;
}

/// Calls f(k) for k in [0, n) with four quarters of the row interleaved (k, k + n/4, k + n/2,
/// k + 3n/4, k + 1, ...). Neighbouring pixels of a smooth image often fall into the same table
/// cell, and consecutive read-modify-writes of one cell wait on each other (store-to-load
/// forwarding); pixels a quarter row apart rarely share a cell, so the scatter runs at the
/// throughput of its additions instead of their latency (low-texture images were twice as slow).
template <class F>
inline void for_each_interleaved(int n, F&& f) {
  const int q = n / 4;
  for (int k = 0; k < q; ++k) {
    f(k);
    f(k + q);
    f(k + 2 * q);
    f(k + 3 * q);
  }
  for (int k = 4 * q; k < n; ++k)
    f(k);
}

}  // namespace minav::navigation::internal
