#pragma once

// Shared by the Bullet-facing sources of engine/physics/ only; never included by public headers.
#include <BulletDynamics/MLCPSolvers/btMLCPSolverInterface.h>

#include <vector>

namespace minav::engine::internal {

/// Projected Gauss-Seidel sweeps over the dense matrix of a step's constraints, for
/// btMultiBodyMLCPConstraintSolver: the method of Bullet's btSolveProjectedGaussSeidel (each
/// row solved for its impulse given the others, then clamped to its bounds, a friction row's
/// bounds scaled by its contact's normal impulse; every sweep runs), in an order that keeps the
/// sweep's chain of dependent operations short. Bullet's adds each row's products in column
/// order and divides by the diagonal, so every row waits for the one before it through most of
/// its sum and a division; here a row sums the impulses of the last sweep first and the one just
/// solved last, and multiplies by the diagonal's inverse. On the robot's 13 rows that is about a
/// quarter of a physics step less (bench_physics). The sums round differently from Bullet's, not
/// less accurately. Problems of up to 24 rows (the robot's: 13 in the shipped scenarios, 13-22
/// in bench_physics's faster circle, with more contact points) take a copy of the sweeps
/// unrolled for their size, which keeps the impulses in registers: about a seventh of a physics
/// step less, the same bits as the loops.
class GaussSeidelLcp final : public btMLCPSolverInterface {
 public:
  /// `unrolled` false always takes the loops (for the tests).
  explicit GaussSeidelLcp(bool unrolled = true) : unrolled_(unrolled) {}
  bool solveMLCP(const btMatrixXu& A, const btVectorXu& b, btVectorXu& x, const btVectorXu& lo,
                 const btVectorXu& hi, const btAlignedObjectArray<int>& limit_dependency,
                 int iterations, bool use_sparsity = true) override;

 private:
  bool unrolled_;
  std::vector<btScalar> inverse_diagonal_;
};

}  // namespace minav::engine::internal
