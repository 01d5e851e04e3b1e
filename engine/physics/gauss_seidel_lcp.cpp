#include "engine/physics/internal/gauss_seidel_lcp.hpp"

#include <array>
#include <cstddef>
#include <utility>

namespace minav::engine::internal {

namespace {

// Row i's impulse given the others (`sum`: row i of A times the impulses, its diagonal left
// out), clamped to its bounds; `scale` multiplies a friction row's bounds.
inline btScalar solved_row(btScalar b, btScalar sum, btScalar inverse_diagonal, btScalar lo,
                           btScalar hi, btScalar scale) {
  btScalar value = (b - sum) * inverse_diagonal;
  if (value < lo * scale)
    value = lo * scale;
  if (value > hi * scale)
    value = hi * scale;
  return value;
}

// A friction row's bounds scale with its contact's normal impulse (Bullet's rule: a negative one
// counts as 1); other rows have no dependency.
inline btScalar bound_scale(int dependency, const btScalar* x) {
  if (dependency < 0)
    return 1.0;
  const btScalar s = x[dependency];
  return s < 0.0 ? 1.0 : s;
}

// The arrays of one problem, rows of A contiguous (n columns).
struct Rows {
  const btScalar* A;
  const btScalar* b;
  const btScalar* lo;
  const btScalar* hi;
  const int* dependency;
  const btScalar* inverse_diagonal;
};

// The sweeps. Each row sums the impulses of the rows after it first (the last sweep's), then
// those before it in the order this sweep solved them: the impulse just solved comes last, so the
// next row waits for it only through its last product. N = 0 solves n rows in place. N > 0 is
// the same operations in the same order for N rows known at compile time: the loops over the
// rows are unrolled, so the impulses stay in registers from one row to the next instead of going
// through memory (a store and a load on the chain of dependent operations between two rows);
// the friction rows' bounds read their normal's impulse by a runtime index, from a copy kept in
// memory.
template <int N>
void sweeps(const Rows& p, int n, btScalar* xs, int iterations) {
  constexpr int kLocal = N > 0 ? N : 1;
  btScalar local[kLocal];
  btScalar local_copy[kLocal];
  const int rows = N > 0 ? N : n;
  btScalar* x = N > 0 ? local : xs;
  btScalar* copy = N > 0 ? local_copy : xs;
  if constexpr (N > 0) {
    for (int i = 0; i < N; ++i)
      x[i] = copy[i] = xs[i];
  }
  for (int k = 0; k < iterations; ++k) {
#pragma GCC unroll 24
    for (int i = 0; i < rows; ++i) {
      const btScalar* row = p.A + static_cast<std::ptrdiff_t>(i) * rows;
      btScalar sum = 0.0;
#pragma GCC unroll 24
      for (int j = rows - 1; j > i; --j)
        sum += row[j] * x[j];
#pragma GCC unroll 24
      for (int j = 0; j < i; ++j)
        sum += row[j] * x[j];
      x[i] = copy[i] = solved_row(p.b[i], sum, p.inverse_diagonal[i], p.lo[i], p.hi[i],
                                  bound_scale(p.dependency[i], copy));
    }
  }
  if constexpr (N > 0) {
    for (int i = 0; i < N; ++i)
      xs[i] = x[i];
  }
}

constexpr int kMaxFixedRows = 24;
using FixedSweeps = void (*)(const Rows&, int, btScalar*, int);

template <std::size_t... I>
constexpr std::array<FixedSweeps, sizeof...(I)> fixed_table(std::index_sequence<I...> /*n - 1*/) {
  return {&sweeps<static_cast<int>(I) + 1>...};
}
constexpr std::array<FixedSweeps, kMaxFixedRows> kFixedSweeps =
    fixed_table(std::make_index_sequence<kMaxFixedRows>{});

}  // namespace

bool GaussSeidelLcp::solveMLCP(const btMatrixXu& A, const btVectorXu& b, btVectorXu& x,
                               const btVectorXu& lo, const btVectorXu& hi,
                               const btAlignedObjectArray<int>& limit_dependency, int iterations,
                               bool /*use_sparsity*/) {
  const int n = A.rows();
  if (n == 0)
    return true;
  inverse_diagonal_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    inverse_diagonal_[static_cast<std::size_t>(i)] = 1.0 / A(i, i);
  const Rows rows{&A(0, 0), &b[0], &lo[0], &hi[0], &limit_dependency[0], inverse_diagonal_.data()};
  btScalar* xs = x.getBufferPointerWritable();
  if (unrolled_ && n <= kMaxFixedRows)
    kFixedSweeps[static_cast<std::size_t>(n - 1)](rows, n, xs, iterations);
  else
    sweeps<0>(rows, n, xs, iterations);
  return true;
}

}  // namespace minav::engine::internal
