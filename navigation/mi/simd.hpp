#pragma once
// Four-float vectors for the histogram kernels (GCC / Clang vector extensions: SSE2 on x86-64,
// NEON on ARM, plain code elsewhere), and eight-float ones where AVX is enabled. Every operation
// is element-wise, so a kernel gives the same bits whatever the vector width.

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

/// Cubic B-spline weights of the samples with fractions f (one vector per weight k, eq. 13), for
/// any float vector width (v4f, v8f): the same element-wise operations, so the same bits.
template <class V>
inline void bspline_weights(V f, V& w0, V& w1, V& w2, V& w3) {
  const V f2 = f * f;
  const V f3 = f2 * f;
  const V g = 1.0f - f;
  w0 = g * g * g * (1.0f / 6.0f);
  w1 = (3.0f * f3 - 6.0f * f2 + 4.0f) * (1.0f / 6.0f);
  w2 = (-3.0f * f3 + 3.0f * f2 + 3.0f * f + 1.0f) * (1.0f / 6.0f);
  w3 = f3 * (1.0f / 6.0f);
}

/// Clamps each element to [lo, hi] (any float vector width).
template <class V>
inline V clamp_lanes(V v, float lo, float hi) {
  const V vlo = V{} + lo;
  const V vhi = V{} + hi;
  v = v < lo ? vlo : v;
  return v > hi ? vhi : v;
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

#if defined(__AVX__)
// Eight-float vectors for the row passes of an AVX build (MINAV_AVX2, kernels.cpp): the same
// element-wise operations as their four-float counterparts above, so either width gives the same
// bits. Only where AVX is enabled: passing them by value otherwise changes the ABI.
#define MINAV_ROW_PASS_8 1
using v8f = float __attribute__((vector_size(32)));
using v8i = int __attribute__((vector_size(32)));

inline v8f load8(const float* p) {
  v8f v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

/// Lanes 0-3 and 4-7.
inline v4f low4(v8f v) {
  return __builtin_shufflevector(v, v, 0, 1, 2, 3);
}
inline v4f high4(v8f v) {
  return __builtin_shufflevector(v, v, 4, 5, 6, 7);
}

/// store_transposed() of eight pixels' four weights: out[4 i + j] = column_j[i], i < 8.
inline void store_transposed8(float* out, v8f a, v8f b, v8f c, v8f d) {
  store_transposed(out, low4(a), low4(b), low4(c), low4(d));
  store_transposed(out + 16, high4(a), high4(b), high4(c), high4(d));
}

/// cell[0..7] += (lo, hi): two neighbouring four-float additions of the scatter in one.
inline void add8(float* cell, v4f lo, v4f hi) {
  v8f c;
  std::memcpy(&c, cell, sizeof c);
  c += __builtin_shufflevector(lo, hi, 0, 1, 2, 3, 4, 5, 6, 7);
  std::memcpy(cell, &c, sizeof c);
}
#endif

}  // namespace minav::navigation::internal
