#include "planner/GraspPlanner.h"

#include "collision/CollisionWorld.h"
#include "util/Elapsed.h"
#include "util/Error.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace graspbox
{

PlanResult planGrasp(const Workspace& ws, const PlanRequest& request)
{
  if (!ws.hand)
    throw InvalidArgument("planning needs a hand description (--hand FILE)");
  if (!ws.object)
    throw InvalidArgument("planning needs an object (--object FILE)");
  PlanResult result;
  result.closure = request.search.closure;
  result.ellipsoidPrefilter = request.search.prefilter == SearchRequest::Prefilter::Ellipsoid;
  if (request.search.contactModel)
    result.contactModel =
      *request.search.contactModel == ClosureParameters::ContactModel::SoftFinger ? "soft_finger"
                                                                                  : "point";
  result.torsionalFriction = request.search.torsionalFriction;
  result.styleOrder =
    request.search.style ? SearchRequest::StyleOrder::Best : request.search.styleOrder;
  // The collision model with the object and its convex pieces, and the OCPs: the workspace's
  // (built when it was loaded), else built for this plan, whose time they are then
  // (timing_ms: robot_world, ocp, object_world).
  const auto t0 = SteadyClock::now();
  SearchModel sw = makeSearchModel(ws, request.search.useConvexPieces);
  const double setupMs = msSince(t0);
  SearchProblem problem;
  problem.robot = ws.robot;
  problem.hand = ws.hand;
  problem.object = &*ws.object;
  problem.start = ws.initialPosture;
  problem.collision = sw.collision;
  problem.ocps = std::move(sw.ocps);
  SearchRequest search = request.search;
  search.trace = request.trace ? &result.trace : nullptr;
  if (request.cancelled)
    search.cancelled = request.cancelled;
  result.search = searchGrasp(problem, search);
  StageTimes& t = result.search.timing;
  t.robotWorldMs += sw.robotWorldMs;
  t.ocpMs += sw.ocpMs;
  // The object's model, and what setting up took beyond its named parts.
  t.objectWorldMs += std::max(0.0, setupMs - sw.robotWorldMs - sw.ocpMs);
  t.totalMs += setupMs;
  return result;
}

std::string planResultToJson(const Workspace& ws, const PlanResult& result, bool withTiming)
{
  return planResultToJson(planContextOf(ws), result, withTiming);
}

PlanContext planContextOf(const Workspace& ws)
{
  PlanContext c;
  c.robot = ws.robot.get();
  c.hand = ws.hand.get();
  c.initialPosture = ws.initialPosture;
  if (ws.object)
    c.objectPose = ws.object->pose;
  return c;
}

std::string planResultToText(const Workspace& ws, const PlanResult& result)
{
  const SearchResult& s = result.search;
  const RobotModel& robot = *ws.robot;
  std::ostringstream o;
  o << std::setprecision(4);
  o << "OCPs: " << s.ocps.size() << "\n";
  for (std::size_t i = 0; i < s.ocps.size(); ++i)
    o << "  " << i << ": edges " << s.ocps[i].e_o.transpose() << " m\n";
  o << "styles:\n";
  for (const StyleVerdict& v : s.selection.verdicts)
    o << "  " << v.styleId << " " << std::left << std::setw(34) << v.name
      << (v.kept ? " kept     " : " rejected ") << v.reason << "\n";
  for (const StyleAttempt& a : s.attempts)
    o << "  searched style " << a.styleId << ": " << statusName(a.status) << ", " << a.reason
      << "\n";
  o << "status: " << statusName(s.status) << " after " << s.samples << " palm samples\n";
  const Rejections& r = s.rejections;
  o << "rejections: style " << r.style << ", palm pose " << r.palmPose << ", ik " << r.ik
    << ", finger contact " << r.finger << ", collision " << r.collision << ", ellipsoid "
    << r.ellipsoid << ", qhull " << r.qhull << "\n";
  if (!s.found())
    o << "why: " << s.reason << "\n";
  if (s.found())
  {
    const Grasp& g = s.grasps.front();
    o << "grasp: style " << g.styleId << " on OCP " << g.ocp << " face " << g.face << " rotation "
      << g.rotation << " (sample " << g.sample << ")\n";
    o << "  palm position: " << g.palmPose.translation().transpose() << " m\n";
    o << "  joints:";
    for (int v = 0; v < robot.dof(); ++v)
      o << " " << robot.joint(robot.variableJoint(v)).name << "=" << g.q[v];
    o << "\n  contacts:\n";
    for (const Contact& c : g.contacts)
      o << "    " << (c.link >= 0 ? robot.link(c.link).name : "?") << " at "
        << c.position.transpose() << " normal " << c.normal.transpose() << "\n";
    o << "  ellipsoid n - f = " << g.closure.ellipsoid.value << ", force closure "
      << (g.closure.forceClosure ? "yes" : "no") << ", holds " << (g.closure.holds ? "yes" : "no")
      << ", epsilon " << g.closure.epsilon << "\n";
    if (s.grasps.size() > 1)
      o << "  (" << s.grasps.size() << " grasps found, ranked by epsilon)\n";
  }
  const StageTimes& t = s.timing;
  o << "time: total " << t.totalMs << " ms (OCP " << t.ocpMs << ", robot world " << t.robotWorldMs
    << ", object world " << t.objectWorldMs << ", style " << t.styleMs << ", palm pose "
    << t.palmPoseMs << ", IK " << t.ikMs << ", fingers " << t.fingerMs << ", collision "
    << t.collisionMs << ", ellipsoid " << t.ellipsoidMs << ", final " << t.finalMs << ")\n";
  return o.str();
}

} // namespace graspbox
