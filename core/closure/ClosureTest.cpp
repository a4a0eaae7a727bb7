#include "closure/ClosureTest.h"

#include "closure/ExpandingPolytope.h"
#include "closure/HoldTest.h"
#include "closure/WrenchHull.h"
#include "util/Elapsed.h"

namespace graspbox
{
namespace
{
using Clock = SteadyClock;
void addReason(std::string& all, const std::string& r)
{
  if (r.empty())
    return;
  if (!all.empty())
    all += "; ";
  all += r;
}
// Force closure and epsilon by the selected method; returns the reason ("" when closed).
std::string forceClosureStage(
  const WrenchMatrix& W, const ClosureParameters& params, ClosureReport& report)
{
  if (params.forceClosureTest == ClosureParameters::ForceClosureTest::UnionHull)
  {
    const UnionHullResult u = unionHullTest(W, params.interiorTolerance);
    report.forceClosure = u.forceClosure;
    report.epsilon = u.epsilon;
    report.hullFacets = u.facets;
    return u.reason;
  }
  const ExpandingPolytopeResult e = expandingPolytopeTest(W, params.interiorTolerance);
  report.forceClosure = e.forceClosure;
  report.epsilon = e.epsilon;
  report.hullFacets = e.facets;
  report.usedUnionHull = e.usedUnionHull;
  return e.reason;
}
// "Holds" by the selected hold test; returns the reason ("" when it holds).
std::string holdStage(const WrenchMatrix& W, const ClosureParameters& params, const Wrench& wHold,
  ClosureReport& report)
{
  const auto t = Clock::now();
  std::string reason;
  if (params.finalTest == ClosureParameters::FinalTest::FastExact)
  {
    const HoldResult h =
      holdTestFast(W, generatorsPerContact(params), params.f_max, wHold, params.interiorTolerance);
    report.holds = h.holds;
    report.holdMargin = h.margin;
    reason = h.reason;
  }
  else
  {
    const CombinationHullResult h = combinationHullTest(W, generatorsPerContact(params),
      params.f_max, wHold, params.maxCombinationPoints, params.interiorTolerance);
    report.holds = h.holds;
    report.holdMargin = h.margin;
    report.combinationHullFacets = h.facets;
    reason = h.reason;
  }
  report.timing.holdMs = msSince(t);
  return reason;
}
} // namespace

ClosureReport evaluateClosure(const std::vector<Contact>& contacts, const ClosureParameters& params)
{
  const auto t0 = Clock::now();
  validateClosureInput(contacts, params);
  ClosureReport report;
  report.finalTest = params.finalTest;
  report.forceClosureTest = params.forceClosureTest;
  report.rho = effectiveRho(contacts, params);
  if (contacts.size() < 2)
  {
    report.ellipsoid.value = -1.0;
    report.ellipsoid.reason = "ellipsoid: fewer than two contacts";
    report.reason = "fewer than two contacts";
    report.timing.totalMs = msSince(t0);
    return report;
  }
  if (!(report.rho > 0.0))
  {
    report.ellipsoid.value = -1.0;
    report.ellipsoid.reason = "ellipsoid: all contacts at the centre of mass";
    report.reason = "all contacts at the centre of mass (rho = 0)";
    report.timing.totalMs = msSince(t0);
    return report;
  }
  const Wrench wHold = holdingWrench(params);
  const Wrench wHoldScaled = wHold; // its torque part is 0, so dividing it by rho changes nothing

  auto t = Clock::now();
  report.ellipsoid = ellipsoidTest(contacts, params, wHoldScaled, report.rho);
  report.timing.ellipsoidMs = msSince(t);

  const WrenchMatrix W = primitiveWrenches(contacts, params, report.rho);
  std::string closureReason, holdReason;
  // Cheapest exact test first when asked to stop at the first failure: the hold LP.
  if (params.stopAtFirstFailure)
    holdReason = holdStage(W, params, wHoldScaled, report);
  if (!params.stopAtFirstFailure || report.holds)
  {
    t = Clock::now();
    closureReason = forceClosureStage(W, params, report);
    report.timing.unionHullMs = msSince(t);
  }
  else
  {
    closureReason = "force closure not evaluated (it does not hold)";
  }
  if (!params.stopAtFirstFailure)
    holdReason = holdStage(W, params, wHoldScaled, report);
  report.closed = report.forceClosure && report.holds;

  addReason(report.reason, report.ellipsoid.reason);
  addReason(report.reason, closureReason);
  if (!holdReason.empty())
    addReason(report.reason, "does not hold: " + holdReason);
  if (report.reason.empty())
    report.reason = "closed";
  report.timing.totalMs = msSince(t0);
  return report;
}

} // namespace graspbox
