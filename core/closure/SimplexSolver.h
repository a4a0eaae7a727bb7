#pragma once
// A small dense two-phase simplex method for the closure tests' linear programs (tens of rows and
// columns). Bland's rule (no cycling), explicit tolerances, bounded iterations.
#include <Eigen/Core>

namespace graspbox
{

struct SimplexOptions
{
  double pivotTolerance = 1e-11;      ///< entries smaller than this are never pivots
  double optimalityTolerance = 1e-10; ///< reduced costs below this count as non-improving
  double feasibilityTolerance = 1e-9; ///< phase-1 residual (relative to 1 + |b|_inf) allowed
  int maxIterations = 0;              ///< 0: 50 * (rows + columns)
};

struct SimplexResult
{
  enum class Status
  {
    Optimal,
    Infeasible,
    Unbounded,
    IterationLimit
  } status = Status::Infeasible;
  double objective = 0.0; ///< c^T x at the optimum
  Eigen::VectorXd x;      ///< a basic optimal solution (size = columns of A) when Optimal
  int iterations = 0;     ///< pivots in both phases
};

/// Maximises c^T x subject to A x = b and x >= 0 (any sign of b). Sizes: A is m x n, b has m
/// entries, c has n; throws InvalidArgument when they disagree or an entry is not finite.
SimplexResult solveLinearProgram(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
  const Eigen::VectorXd& c, const SimplexOptions& options = {});

const char* simplexStatusName(SimplexResult::Status status);

} // namespace graspbox
