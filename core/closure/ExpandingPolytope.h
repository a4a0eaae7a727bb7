#pragma once
// Force closure and the Ferrari-Canny epsilon without building the whole hull of the primitive
// wrenches: an expanding-polytope search in 6-D (the EPA of G. van den Bergen, "Proximity Queries
// and Penetration Depth Computation on 3D Game Objects", GDC 2001; for grasps, the incremental
// support-function scheme of Y. Zheng and W.-H. Qian, "Improving grasp quality evaluation",
// Robotics and Autonomous Systems 57(6), 2009). docs/closure.md has the argument in full.
//
// epsilon = min over the facets of conv(W) of their distance from the origin
//         = min over unit u of h(u), h(u) = max_j u . w_j (the support function).
// An inner polytope Q = conv(S), S a subset of the columns, grows from a simplex. For its facet f
// nearest the origin (unit outward normal u_f, offset d_f): eps(Q) = d_f <= epsilon (Q lies inside
// conv(W)) and epsilon <= h(u_f). If h(u_f) - d_f is within the hull tolerance, f lies on a facet
// of conv(W) and epsilon = h(u_f); otherwise the support point beyond f joins S. At most one point
// per column is added, so the search ends. Any h(u) <= tolerance proves "not force closure" at
// once.
#include "closure/WrenchSpace.h"

#include <string>

namespace graspbox
{

struct ExpandingPolytopeResult
{
  bool forceClosure = false; ///< the origin strictly inside conv{w_ij}
  double epsilon = 0.0;      ///< Ferrari-Canny epsilon, units of f_max; 0 when not force closure
  int facets = 0;            ///< live facets of the inner polytope when the search ended
  int points = 0;            ///< columns in the inner polytope (7 for the first simplex)
  int iterations = 0;        ///< support queries
  int createdFacets = 0;     ///< facets made over the search, including those removed since
  /// The search met a step it cannot take accurately (a nearly flat facet, an inconsistent
  /// horizon) and the answer was taken from the qhull union hull instead (unionHullTest).
  bool usedUnionHull = false;
  std::string reason; ///< why not force closure; "" when closed
};

/// Decides force closure (every facet of conv(W) farther than tolerance from the origin, the
/// rule of unionHullTest) and computes epsilon exactly, for the columns of primitives (unit normal
/// component). Flat sets (linear or affine rank below 6) give "not force closure" with the same
/// reasons as unionHullTest. Bounded: at most one added point per column. Throws InvalidArgument
/// for non-finite input.
ExpandingPolytopeResult expandingPolytopeTest(
  const WrenchMatrix& primitives, double tolerance = 1e-9);

} // namespace graspbox
