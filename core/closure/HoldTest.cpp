#include "closure/HoldTest.h"

#include "closure/SimplexSolver.h"
#include "util/Error.h"

#include <cmath>
#include <sstream>

// Why the LP decides exactly the paper's combination-hull test.
//
// Let W be the 6 x nk matrix of primitive wrenches w_ij (unit normal component), Δ_i = {λ_i in R^k
// : λ_i >= 0, sum_j λ_ij <= 1} = conv{0, e_1, .., e_k}, Λ = Δ_1 x .. x Δ_n and L(λ) = f_max W λ.
//  (1) P := L(Λ) is the combination hull. L is linear and Λ a product, so
//      P = P_1 + .. + P_n (Minkowski sum) with P_i = L_i(Δ_i) = conv{0, f_max w_i1, .., f_max
//      w_ik}. For finite sets, conv(A) + conv(B) = conv(A + B); by induction P = conv(S_1 + .. +
//      S_n) with S_i = {0, f_max w_i1, .., f_max w_ik}, and S_1 + .. + S_n is exactly the set of
//      the (k+1)^n combinations of one f_max-scaled edge or none per contact.
//  (2) The interior of P. The relative interior of a linear image of a convex set is the image of
//      its relative interior (Rockafellar, Convex Analysis, Thm 6.6): relint P = L(relint Λ), and Λ
//      is full-dimensional in R^nk, so relint Λ = {λ_ij > 0, sum_j λ_ij < 1}. As 0 and every
//      f_max w_ij lie in P, aff P = span{w_ij}: int P = relint P when rank W = 6, else int P is
//      empty.
//  (3) The LP: maximise t subject to L(λ) = w, λ_ij >= t, sum_j λ_ij <= 1 - t, t >= 0. It is
//      feasible iff w in P (t = 0), and its optimum t* > 0 iff some λ in relint Λ maps to w, i.e.
//      iff w in relint P. Hence: w in int P  <=>  rank W = 6 and t* > 0.
// Numerically "t* > 0" is t* > tolerance, the same tolerance the combination hull applies to the
// facet distances (both in units of f_max); the two agree except within that tolerance of the
// boundary. With μ_ij = λ_ij - t >= 0 the LP is in the standard form the simplex takes:
//   W μ + (W 1) t = w / f_max,   sum_j μ_ij + (k+1) t + s_i = 1,   μ, t, s >= 0,   max t.

namespace graspbox
{
namespace
{
void checkInput(const WrenchMatrix& W, int k, double f_max, const Wrench& target)
{
  if (k < 1 || W.cols() == 0 || W.cols() % k != 0)
    throw InvalidArgument("hold test: primitive wrench count is not a positive multiple of k");
  if (!(f_max > 0.0) || !std::isfinite(f_max))
    throw InvalidArgument("hold test: f_max must be > 0");
  if (!W.allFinite() || !target.allFinite())
    throw InvalidArgument("hold test: non-finite wrench");
}
} // namespace

HoldResult holdTestFast(
  const WrenchMatrix& W, int k, double f_max, const Wrench& target, double tolerance)
{
  checkInput(W, k, f_max, target);
  HoldResult r;
  const Eigen::Index nk = W.cols(), n = nk / k;
  r.rank = wrenchRank(W);
  const Eigen::Index cols = nk + 1 + n, rows = 6 + n;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(rows, cols);
  Eigen::VectorXd b(rows), c = Eigen::VectorXd::Zero(cols);
  A.topLeftCorner(6, nk) = W;
  A.block(0, nk, 6, 1) = W.rowwise().sum();
  b.head<6>() = target / f_max;
  for (Eigen::Index i = 0; i < n; ++i)
  {
    A.block(6 + i, i * k, 1, k).setOnes();
    A(6 + i, nk) = static_cast<double>(k + 1);
    A(6 + i, nk + 1 + i) = 1.0;
    b[6 + i] = 1.0;
  }
  c[nk] = 1.0;
  const SimplexResult lp = solveLinearProgram(A, b, c);
  r.iterations = lp.iterations;
  if (lp.status == SimplexResult::Status::Infeasible)
  {
    r.reason = "holding wrench outside the wrench set the contacts can apply (f_max too small?)";
    return r;
  }
  if (lp.status != SimplexResult::Status::Optimal)
  {
    r.reason = std::string("hold LP failed: ") + simplexStatusName(lp.status);
    return r;
  }
  r.inSet = true;
  r.margin = lp.objective;
  if (r.rank < 6)
  {
    std::ostringstream s;
    s << "the contacts' wrench set is flat (rank " << r.rank << " of 6): no interior";
    r.reason = s.str();
    return r;
  }
  if (!(r.margin > tolerance))
  {
    r.reason = "holding wrench on the boundary of the wrench set the contacts can apply";
    return r;
  }
  r.holds = true;
  return r;
}

double maxWrenchAlong(const WrenchMatrix& W, int k, double f_max, const Wrench& direction)
{
  checkInput(W, k, f_max, direction);
  const double len = direction.norm();
  if (len == 0.0)
    return 0.0;
  const Eigen::Index nk = W.cols(), n = nk / k;
  // max σ subject to W λ - d σ = 0, sum_j λ_ij + s_i = 1, λ, σ, s >= 0; the answer is σ f_max.
  const Eigen::Index cols = nk + 1 + n, rows = 6 + n;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(rows, cols);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(rows), c = Eigen::VectorXd::Zero(cols);
  A.topLeftCorner(6, nk) = W;
  A.block(0, nk, 6, 1) = -direction / len;
  for (Eigen::Index i = 0; i < n; ++i)
  {
    A.block(6 + i, i * k, 1, k).setOnes();
    A(6 + i, nk + 1 + i) = 1.0;
    b[6 + i] = 1.0;
  }
  c[nk] = 1.0;
  const SimplexResult lp = solveLinearProgram(A, b, c);
  if (lp.status != SimplexResult::Status::Optimal)
    return 0.0;
  return lp.objective * f_max;
}

} // namespace graspbox
