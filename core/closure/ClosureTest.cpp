#include "closure/ClosureTest.h"

#include "closure/HoldTest.h"
#include "closure/WrenchHull.h"

#include <chrono>

namespace graspbox
{
namespace
{
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0)
{
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}
void addReason(std::string& all, const std::string& r)
{
  if (r.empty())
    return;
  if (!all.empty())
    all += "; ";
  all += r;
}
} // namespace

ClosureReport evaluateClosure(const std::vector<Contact>& contacts, const ClosureParameters& params)
{
  const auto t0 = Clock::now();
  validateClosureInput(contacts, params);
  ClosureReport report;
  report.finalTest = params.finalTest;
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
  t = Clock::now();
  const UnionHullResult u = unionHullTest(W, params.interiorTolerance);
  report.timing.unionHullMs = msSince(t);
  report.forceClosure = u.forceClosure;
  report.epsilon = u.epsilon;
  report.hullFacets = u.facets;

  t = Clock::now();
  std::string holdReason;
  if (params.finalTest == ClosureParameters::FinalTest::FastExact)
  {
    const HoldResult h =
      holdTestFast(W, params.k, params.f_max, wHoldScaled, params.interiorTolerance);
    report.holds = h.holds;
    report.holdMargin = h.margin;
    holdReason = h.reason;
  }
  else
  {
    const CombinationHullResult h = combinationHullTest(W, params.k, params.f_max, wHoldScaled,
      params.maxCombinationPoints, params.interiorTolerance);
    report.holds = h.holds;
    report.holdMargin = h.margin;
    report.combinationHullFacets = h.facets;
    holdReason = h.reason;
  }
  report.timing.holdMs = msSince(t);
  report.closed = report.forceClosure && report.holds;

  addReason(report.reason, report.ellipsoid.reason);
  addReason(report.reason, u.reason);
  if (!holdReason.empty())
    addReason(report.reason, "does not hold: " + holdReason);
  if (report.reason.empty())
    report.reason = "closed";
  report.timing.totalMs = msSince(t0);
  return report;
}

} // namespace graspbox
