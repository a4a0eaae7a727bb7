#include "closure/ExpandingPolytope.h"

#include "closure/IncrementalHull.h"
#include "closure/WrenchHull.h"
#include "util/Error.h"
#include "util/Format.h"

#include <array>
#include <optional>
#include <vector>

namespace graspbox
{
namespace
{

// Seven affinely independent columns, chosen greedily: the column farthest from the mean, then
// each time the column farthest from the affine span of those chosen (Gram-Schmidt on the
// differences), so that the first simplex is as fat as the set allows. None when the set is
// flat to within 1e-9 of its scale.
std::optional<std::array<int, 7>> firstSimplex(const WrenchMatrix& W, double scale)
{
  std::array<int, 7> chosen{};
  const Wrench mean = W.rowwise().mean();
  (W.colwise() - mean).colwise().squaredNorm().maxCoeff(&chosen[0]);
  const Wrench origin = W.col(chosen[0]);
  Eigen::Matrix<double, 6, 6> basis;
  for (int d = 0; d < 6; ++d)
  {
    double best = -1.0;
    Wrench bestResidual = Wrench::Zero();
    for (Eigen::Index j = 0; j < W.cols(); ++j)
    {
      Wrench r = W.col(j) - origin;
      for (int b = 0; b < d; ++b)
        r -= basis.col(b).dot(r) * basis.col(b);
      const double len = r.norm();
      if (len > best)
      {
        best = len;
        bestResidual = r;
        chosen[static_cast<std::size_t>(d + 1)] = static_cast<int>(j);
      }
    }
    if (!(best > 1e-9 * scale))
      return std::nullopt;
    basis.col(d) = bestResidual / best;
  }
  return chosen;
}

ExpandingPolytopeResult fromUnionHull(const WrenchMatrix& W, double tolerance, int iterations)
{
  const UnionHullResult u = unionHullTest(W, tolerance);
  ExpandingPolytopeResult r;
  r.forceClosure = u.forceClosure;
  r.epsilon = u.epsilon;
  r.facets = u.facets;
  r.points = static_cast<int>(W.cols());
  r.iterations = iterations;
  r.usedUnionHull = true;
  r.reason = u.reason;
  return r;
}

std::string notInsideReason(double distance)
{
  return "not force closure: the origin is not strictly inside the hull of the primitive "
         "wrenches (signed distance " +
    formatNumber(distance, 6) + ")";
}

// The expansion itself: the nearest facet's support query either certifies it as a facet of
// conv(W) (epsilon found), proves the origin is not strictly inside (a support value within the
// tolerance), or adds the support point. Empty when a step is degenerate.
std::optional<ExpandingPolytopeResult> expand(
  const WrenchMatrix& W, IncrementalHull& hull, double tolerance)
{
  ExpandingPolytopeResult r;
  std::vector<char> added(static_cast<std::size_t>(W.cols()), 0);
  r.points = 7;
  for (Eigen::Index step = 0; step <= W.cols(); ++step)
  {
    const int f = hull.nearestFacet();
    if (f < 0)
      return std::nullopt;
    const HullFacet& facet = hull.facet(f);
    const Wrench u = facet.normal;
    const double offset = facet.offset;
    Eigen::Index j = 0;
    const double h = (W.transpose() * u).maxCoeff(&j);
    ++r.iterations;
    r.facets = hull.liveFacets();
    r.createdFacets = hull.createdFacets();
    if (!(h > tolerance))
    {
      // epsilon <= h(u) for every unit u, so no facet of conv(W) is farther than the tolerance.
      r.reason = notInsideReason(std::min(h, offset));
      return r;
    }
    if (h - offset <= hull.visibilityTolerance())
    {
      // eps(Q) = offset <= epsilon <= h: f lies on a facet of conv(W).
      r.forceClosure = offset > 0.0;
      r.epsilon = r.forceClosure ? h : 0.0;
      if (!r.forceClosure)
        r.reason = notInsideReason(offset);
      return r;
    }
    if (added[static_cast<std::size_t>(j)] ||
      hull.add(static_cast<int>(j), f) != IncrementalHull::Status::Ok)
      return std::nullopt;
    added[static_cast<std::size_t>(j)] = 1;
    ++r.points;
  }
  return std::nullopt;
}

} // namespace

ExpandingPolytopeResult expandingPolytopeTest(const WrenchMatrix& W, double tolerance)
{
  if (!W.allFinite())
    throw InvalidArgument("closure: non-finite primitive wrench");
  ExpandingPolytopeResult r;
  r.reason = flatWrenchSetReason(W);
  if (!r.reason.empty())
    return r;
  // Six columns of linear rank 6 are affinely flat (caught above); the hull keys its ridges by
  // 12-bit column indices.
  if (W.cols() < 7 || W.cols() > 4096)
    return fromUnionHull(W, tolerance, 0);
  const double scale = W.colwise().norm().maxCoeff();
  const std::optional<std::array<int, 7>> simplex = firstSimplex(W, scale);
  if (!simplex)
    return fromUnionHull(W, tolerance, 0);
  // One hull per thread, its storage reused from call to call.
  thread_local IncrementalHull hull;
  if (hull.initialise(W, scale, *simplex) != IncrementalHull::Status::Ok)
    return fromUnionHull(W, tolerance, 0);
  const std::optional<ExpandingPolytopeResult> found = expand(W, hull, tolerance);
  return found ? *found : fromUnionHull(W, tolerance, 0);
}

} // namespace graspbox
