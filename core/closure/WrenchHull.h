#pragma once
// qhull (reentrant qhull_r) on 6-D wrench sets, eq. 4-5: the hull of the union of the primitive
// wrenches (force closure, Ferrari-Canny epsilon) and the paper's hull of the combinations of one
// f_max-scaled cone edge or none per contact. qhull's errors (flat or degenerate input) are
// returned as a reason, never an abort; its messages are captured, not printed.
#include "closure/WrenchSpace.h"

#include <Eigen/Core>

#include <cstddef>
#include <string>

namespace graspbox
{

/// The facets of conv(points) as half-spaces normal . x + offset <= 0 (unit outward normals).
struct WrenchHullFacets
{
  bool ok = false;                                  ///< qhull succeeded
  std::string reason;                               ///< qhull's error (first lines) when not ok
  Eigen::Matrix<double, 6, Eigen::Dynamic> normals; ///< one column per facet
  Eigen::VectorXd offsets;                          ///< one per facet
  int vertices = 0;
};

/// Runs qhull on the columns of points with the given options (e.g. "Qt", "QJ"; "" is qhull's
/// default, "C-0 Qx" in 6-D). Thread safe.
WrenchHullFacets computeWrenchHull(const WrenchMatrix& points, const std::string& options = "");

struct UnionHullResult
{
  bool forceClosure = false; ///< the origin strictly inside conv{w_ij}
  double epsilon =
    0.0; ///< radius of the largest origin-centred ball inside (units of f_max); 0 if not closed
  int facets = 0;
  std::string reason; ///< why not force closure; "" when closed
};

/// Force closure and the Ferrari-Canny epsilon from conv of the primitive wrenches (columns,
/// unit normal component). "Strictly inside": every facet's distance to the origin > tolerance.
UnionHullResult unionHullTest(const WrenchMatrix& primitives, double tolerance = 1e-9);

struct CombinationHullResult
{
  bool evaluated = false; ///< false when the point count exceeds the cap or the hull failed
  bool holds = false;     ///< the target strictly inside the combination hull
  double margin =
    0.0; ///< smallest distance from the target to a facet, units of f_max (< 0 outside)
  std::size_t points = 0; ///< (k+1)^n
  int facets = 0;
  std::string reason; ///< why not holds; "" when it holds
};

/// The points sum_i f_max w_i,j_i with j_i in {none, 0..k-1} ((k+1)^n of them), divided by f_max;
/// primitives as from primitiveWrenches (n*k columns). Throws InvalidArgument above maxPoints.
WrenchMatrix combinationWrenches(const WrenchMatrix& primitives, int k, std::size_t maxPoints);

/// The paper's final test (eq. 4-5) made physical: holds when target (N, [force; torque/rho]) is
/// strictly inside W = conv of the combination wrenches (then W~ = conv{target, W} = W, the target
/// is no vertex of W~ and its distance to every facet is above tolerance * f_max).
CombinationHullResult combinationHullTest(const WrenchMatrix& primitives, int k, double f_max,
  const Wrench& target, std::size_t maxPoints, double tolerance = 1e-9);

} // namespace graspbox
