#include "engine/physics/internal/gauss_seidel_lcp.hpp"

namespace minav::engine::internal {

bool GaussSeidelLcp::solveMLCP(const btMatrixXu& A, const btVectorXu& b, btVectorXu& x,
                               const btVectorXu& lo, const btVectorXu& hi,
                               const btAlignedObjectArray<int>& limit_dependency, int iterations,
                               bool /*use_sparsity*/) {
  const int n = A.rows();
  if (n == 0)
    return true;
  btScalar* xs = x.getBufferPointerWritable();
  inverse_diagonal_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    inverse_diagonal_[static_cast<std::size_t>(i)] = 1.0 / A(i, i);
  for (int k = 0; k < iterations; ++k) {
    for (int i = 0; i < n; ++i) {
      const btScalar* row = &A(i, 0);  // rows are contiguous
      // The rows after i first (their impulses are the last sweep's), then those before i in
      // the order this sweep solved them: the impulse of row i - 1, just solved, comes last.
      btScalar sum = 0.0;
      for (int j = n - 1; j > i; --j)
        sum += row[j] * xs[j];
      for (int j = 0; j < i; ++j)
        sum += row[j] * xs[j];
      btScalar value = (b[i] - sum) * inverse_diagonal_[static_cast<std::size_t>(i)];
      // A friction row's bounds scale with its contact's normal impulse (Bullet's rule: a
      // negative one counts as 1).
      btScalar scale = 1.0;
      if (const int d = limit_dependency[i]; d >= 0) {
        scale = xs[d];
        if (scale < 0.0)
          scale = 1.0;
      }
      if (value < lo[i] * scale)
        value = lo[i] * scale;
      if (value > hi[i] * scale)
        value = hi[i] * scale;
      xs[i] = value;
    }
  }
  return true;
}

}  // namespace minav::engine::internal
