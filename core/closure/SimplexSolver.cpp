#include "closure/SimplexSolver.h"

#include "util/Error.h"

#include <cmath>
#include <limits>
#include <vector>

namespace graspbox
{
namespace
{

// Dense tableau: rows 0..m-1 the constraints [A | I_art | b], row m the objective row
// [-reduced costs | value] of a maximisation. basis[i] is the column basic in row i.
struct Tableau
{
  Eigen::MatrixXd T;
  std::vector<Eigen::Index> basis;
  Eigen::Index m = 0, n = 0; // constraints, structural columns
  Eigen::Index rhs() const
  {
    return n + m;
  }

  void pivot(Eigen::Index row, Eigen::Index col)
  {
    T.row(row) /= T(row, col);
    for (Eigen::Index i = 0; i <= m; ++i)
    {
      if (i == row)
        continue;
      const double factor = T(i, col);
      if (factor != 0.0)
        T.row(i) -= factor * T.row(row);
    }
    basis[static_cast<std::size_t>(row)] = col;
  }
};

enum class Step
{
  Optimal,
  Unbounded,
  Limit
};

// Bland's rule: the entering column is the lowest-index improving one, the leaving row the
// lowest-index basic variable among the minimum ratios. Columns >= colLimit never enter.
Step iterate(Tableau& tb, Eigen::Index colLimit, const SimplexOptions& o, int maxIter, int& iter)
{
  for (;;)
  {
    Eigen::Index enter = -1;
    for (Eigen::Index j = 0; j < colLimit; ++j)
      if (tb.T(tb.m, j) < -o.optimalityTolerance)
      {
        enter = j;
        break;
      }
    if (enter < 0)
      return Step::Optimal;
    if (iter >= maxIter)
      return Step::Limit;
    Eigen::Index leave = -1;
    double best = std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < tb.m; ++i)
    {
      const double a = tb.T(i, enter);
      if (a <= o.pivotTolerance)
        continue;
      const double ratio = std::max(0.0, tb.T(i, tb.rhs())) / a;
      if (leave < 0 || ratio < best - 1e-12 * (1.0 + best))
      {
        best = ratio;
        leave = i;
      }
      else if (ratio <= best + 1e-12 * (1.0 + best) &&
        tb.basis[static_cast<std::size_t>(i)] < tb.basis[static_cast<std::size_t>(leave)])
      {
        leave = i; // a tie: Bland's rule takes the lowest-index basic variable
      }
    }
    if (leave < 0)
      return Step::Unbounded;
    tb.pivot(leave, enter);
    ++iter;
  }
}

} // namespace

const char* simplexStatusName(SimplexResult::Status s)
{
  switch (s)
  {
    case SimplexResult::Status::Optimal:
      return "optimal";
    case SimplexResult::Status::Infeasible:
      return "infeasible";
    case SimplexResult::Status::Unbounded:
      return "unbounded";
    case SimplexResult::Status::IterationLimit:
      return "iteration limit";
  }
  return "?";
}

SimplexResult solveLinearProgram(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
  const Eigen::VectorXd& c, const SimplexOptions& o)
{
  if (A.rows() != b.size() || A.cols() != c.size())
    throw InvalidArgument("simplex: sizes of A, b and c disagree");
  if (!A.allFinite() || !b.allFinite() || !c.allFinite())
    throw InvalidArgument("simplex: non-finite data");
  Tableau tb;
  tb.m = A.rows();
  tb.n = A.cols();
  const Eigen::Index m = tb.m, n = tb.n;
  tb.T = Eigen::MatrixXd::Zero(m + 1, n + m + 1);
  tb.basis.resize(static_cast<std::size_t>(m));
  for (Eigen::Index i = 0; i < m; ++i)
  {
    const double sign = b[i] < 0.0 ? -1.0 : 1.0;
    tb.T.row(i).head(n) = sign * A.row(i);
    tb.T(i, n + i) = 1.0;
    tb.T(i, tb.rhs()) = sign * b[i];
    tb.basis[static_cast<std::size_t>(i)] = n + i;
  }
  const int maxIter = o.maxIterations > 0 ? o.maxIterations : static_cast<int>(50 * (m + n) + 50);
  SimplexResult result;
  // Phase 1: maximise -(sum of artificials); with the artificials basic, its objective row is
  // minus the sum of the constraint rows outside the artificial columns.
  for (Eigen::Index i = 0; i < m; ++i)
  {
    tb.T.row(m).head(n) -= tb.T.row(i).head(n);
    tb.T(m, tb.rhs()) -= tb.T(i, tb.rhs());
  }
  Step step = iterate(tb, n, o, maxIter, result.iterations);
  if (step == Step::Limit)
  {
    result.status = SimplexResult::Status::IterationLimit;
    return result;
  }
  const double residual = -tb.T(m, tb.rhs());
  if (residual > o.feasibilityTolerance * (1.0 + b.cwiseAbs().maxCoeff()))
  {
    result.status = SimplexResult::Status::Infeasible;
    return result;
  }
  // Drive artificials (at level ~0) out of the basis; rows with no usable pivot are redundant
  // (their structural part is ~0) and stay, harmlessly, with the artificial basic.
  for (Eigen::Index i = 0; i < m; ++i)
  {
    if (tb.basis[static_cast<std::size_t>(i)] < n)
      continue;
    Eigen::Index col = -1;
    double best = o.pivotTolerance;
    for (Eigen::Index j = 0; j < n; ++j)
      if (std::abs(tb.T(i, j)) > best)
      {
        best = std::abs(tb.T(i, j));
        col = j;
      }
    if (col >= 0)
      tb.pivot(i, col);
  }
  // Phase 2: objective row [-c | 0], reduced against the current basis.
  tb.T.row(m).setZero();
  tb.T.row(m).head(n) = -c.transpose();
  for (Eigen::Index i = 0; i < m; ++i)
  {
    const Eigen::Index bj = tb.basis[static_cast<std::size_t>(i)];
    const double factor = tb.T(m, bj);
    if (factor != 0.0)
      tb.T.row(m) -= factor * tb.T.row(i);
  }
  // Keep the artificial columns out of phase 2 by zeroing them (their values are ~0).
  for (Eigen::Index i = 0; i < m; ++i)
  {
    const Eigen::Index bj = tb.basis[static_cast<std::size_t>(i)];
    if (bj >= n)
      tb.T(i, tb.rhs()) = 0.0;
  }
  step = iterate(tb, n, o, maxIter, result.iterations);
  if (step == Step::Limit)
  {
    result.status = SimplexResult::Status::IterationLimit;
    return result;
  }
  if (step == Step::Unbounded)
  {
    result.status = SimplexResult::Status::Unbounded;
    return result;
  }
  result.status = SimplexResult::Status::Optimal;
  result.x = Eigen::VectorXd::Zero(n);
  for (Eigen::Index i = 0; i < m; ++i)
  {
    const Eigen::Index bj = tb.basis[static_cast<std::size_t>(i)];
    if (bj < n)
      result.x[bj] = std::max(0.0, tb.T(i, tb.rhs()));
  }
  result.objective = c.dot(result.x);
  return result;
}

} // namespace graspbox
