#pragma once
// The whole closure evaluation of one contact set: the ellipsoid test (eq. 2-3), force closure and
// epsilon (the expanding-polytope search, or the qhull union hull as the reference), and whether
// the contacts hold the object against gravity (the final test of eq. 4-5, by the fast exact LP or
// the paper's combination hull).
#include "closure/Contact.h"
#include "closure/EllipsoidTest.h"
#include "closure/WrenchSpace.h"

#include <string>
#include <vector>

namespace graspbox
{

/// Wall-clock times (ms); kept apart so determinism checks can ignore them.
struct ClosureTiming
{
  double ellipsoidMs = 0.0;
  double unionHullMs = 0.0; ///< force closure + epsilon (either method)
  double holdMs = 0.0;      ///< the final hold test (LP or combination hull)
  double totalMs = 0.0;
};

struct ClosureReport
{
  EllipsoidResult ellipsoid;
  bool forceClosure = false; ///< origin strictly inside conv{w_ij}
  double epsilon = 0.0;      ///< Ferrari-Canny epsilon, units of f_max (0 when not force closure)
  bool holds = false;        ///< w_hold strictly inside the set the contacts can apply
  double holdMargin = 0.0; ///< LP margin t* (FastExact) or facet distance / f_max (CombinationHull)
  bool closed = false;     ///< forceClosure && holds (ellipsoid.ok is reported, not required)
  double rho = 0.0;        ///< the torque scale used, m
  /// Facets of the union hull (UnionHull), or of the inner polytope when the expanding search
  /// ended (ExpandingPolytope; a small part of the union hull's).
  int hullFacets = 0;
  int combinationHullFacets = 0; ///< facets of the combination hull (CombinationHull mode only)
  ClosureParameters::FinalTest finalTest = ClosureParameters::FinalTest::FastExact;
  ClosureParameters::ForceClosureTest forceClosureTest =
    ClosureParameters::ForceClosureTest::ExpandingPolytope;
  /// ExpandingPolytope only: a step was too degenerate to take accurately, so force closure and
  /// epsilon came from the union hull.
  bool usedUnionHull = false;
  std::string reason; ///< "closed", or the failures joined by "; "
  ClosureTiming timing;
};

/// Evaluates all tests for the contacts under params. Fewer than two contacts or all contacts at
/// the centre of mass give a report with every verdict false and the reason. Throws
/// InvalidArgument for invalid parameters or contacts (validateClosureInput).
ClosureReport evaluateClosure(
  const std::vector<Contact>& contacts, const ClosureParameters& params);

} // namespace graspbox
