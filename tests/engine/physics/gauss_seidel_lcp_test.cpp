// GaussSeidelLcp against Bullet's btSolveProjectedGaussSeidel: the same method, so the same
// solution where both converge, on boxed problems with friction rows bounded by their contact's
// normal impulse.
#include <gtest/gtest.h>

#include <BulletDynamics/MLCPSolvers/btSolveProjectedGaussSeidel.h>

#include <cmath>
#include <cstring>
#include <random>

#include "engine/physics/internal/gauss_seidel_lcp.hpp"

namespace {

using minav::engine::internal::GaussSeidelLcp;

// A contact problem like a step's: `contacts` of a normal row (impulse >= 0) and two friction
// rows (|impulse| <= mu times the normal's), then `motors` boxed rows; A = J J^T + a regularizing
// diagonal (symmetric positive definite), b random.
struct Problem {
  btMatrixXu A;
  btVectorXu b, lo, hi;
  btAlignedObjectArray<int> dependency;
};

Problem make_problem(int contacts, int motors, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const int n = 3 * contacts + motors;
  Problem p;
  p.A.resize(n, n);
  p.b.resize(n);
  p.lo.resize(n);
  p.hi.resize(n);
  p.dependency.resize(n);
  const int dofs = 10;
  std::vector<double> J(static_cast<std::size_t>(n * dofs));
  for (double& v : J)
    v = normal(rng);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      double s = i == j ? 0.1 : 0.0;
      for (int k = 0; k < dofs; ++k)
        s += J[static_cast<std::size_t>(i * dofs + k)] * J[static_cast<std::size_t>(j * dofs + k)];
      p.A.setElem(i, j, s);
    }
    p.b[i] = 3.0 * normal(rng);
  }
  for (int c = 0; c < contacts; ++c) {
    const int r = 3 * c;
    p.lo[r] = 0.0;
    p.hi[r] = 1e30;
    p.dependency[r] = -1;
    for (int f = 1; f <= 2; ++f) {
      p.lo[r + f] = -0.5;  // mu = 0.5, times the normal impulse
      p.hi[r + f] = 0.5;
      p.dependency[r + f] = r;
    }
  }
  for (int m = 3 * contacts; m < n; ++m) {
    p.lo[m] = -0.8;
    p.hi[m] = 0.8;
    p.dependency[m] = -1;
  }
  return p;
}

// Both solvers' impulses after `sweeps` sweeps from the start x0 * i (row i).
struct Solutions {
  btVectorXu ours, bullets;
};
Solutions solve_both(const Problem& p, int sweeps, double x0) {
  const int n = p.A.rows();
  Solutions s{btVectorXu(n), btVectorXu(n)};
  for (int i = 0; i < n; ++i)
    s.ours[i] = s.bullets[i] = x0 * i;
  GaussSeidelLcp solver;
  btSolveProjectedGaussSeidel reference;
  EXPECT_TRUE(solver.solveMLCP(p.A, p.b, s.ours, p.lo, p.hi, p.dependency, sweeps));
  EXPECT_TRUE(reference.solveMLCP(p.A, p.b, s.bullets, p.lo, p.hi, p.dependency, sweeps));
  return s;
}

// Converged (3000 sweeps from zero) both give the same solution, within its bounds; after 50
// sweeps from a warm start the two iterates differ by rounding only (the same sweeps, sums in
// another order).
TEST(GaussSeidelLcp, MatchesBulletsSweeps) {
  struct Case {
    int sweeps;
    double x0;
  };
  for (const Case c : {Case{3000, 0.0}, Case{50, 0.01}}) {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      const Problem p = make_problem(3, 4, seed);
      const Solutions s = solve_both(p, c.sweeps, c.x0);
      for (int i = 0; i < p.A.rows(); ++i) {
        EXPECT_NEAR(s.ours[i], s.bullets[i], 1e-9 * (1.0 + std::abs(s.bullets[i])))
            << c.sweeps << " sweeps, seed " << seed << ", row " << i;
        // Within its bounds, a friction row's scaled by its normal's impulse.
        const double scale = p.dependency[i] >= 0 ? s.ours[p.dependency[i]] : 1.0;
        EXPECT_GE(s.ours[i], p.lo[i] * scale - 1e-12);
        EXPECT_LE(s.ours[i], p.hi[i] * scale + 1e-12);
      }
    }
  }
}

// The copies unrolled for problems of up to 24 rows do the loops' operations in the same order:
// the same bits, for every size (past 24 both take the loops), friction rows before and after
// their normal's.
TEST(GaussSeidelLcp, UnrolledSweepsGiveTheLoopsBits) {
  for (int n = 1; n <= 26; ++n) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      Problem p = make_problem(n / 3, n % 3, 100 * n + seed);
      if (seed == 3) {
        // Each friction row bounded by the row after it instead (read from the last sweep).
        for (int i = 0; i + 1 < n; ++i)
          p.dependency[i] = p.dependency[i] >= 0 ? i + 1 : -1;
      }
      btVectorXu unrolled(n), loops(n);
      for (int i = 0; i < n; ++i)
        unrolled[i] = loops[i] = 0.01 * i;
      GaussSeidelLcp fast(true);
      GaussSeidelLcp plain(false);
      ASSERT_TRUE(fast.solveMLCP(p.A, p.b, unrolled, p.lo, p.hi, p.dependency, 50));
      ASSERT_TRUE(plain.solveMLCP(p.A, p.b, loops, p.lo, p.hi, p.dependency, 50));
      for (int i = 0; i < n; ++i) {
        EXPECT_EQ(std::memcmp(&unrolled[i], &loops[i], sizeof(btScalar)), 0)
            << n << " rows, seed " << seed << ", row " << i << ": " << unrolled[i] << " against "
            << loops[i];
      }
    }
  }
}

TEST(GaussSeidelLcp, EmptyProblemIsSolved) {
  btMatrixXu A(0, 0);
  btVectorXu b(0), x(0), lo(0), hi(0);
  btAlignedObjectArray<int> dependency;
  GaussSeidelLcp solver;
  EXPECT_TRUE(solver.solveMLCP(A, b, x, lo, hi, dependency, 50));
}

}  // namespace
