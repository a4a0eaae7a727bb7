#include "planner/GraspPlanner.h"

#include "collision/CollisionWorld.h"
#include "io/JsonValues.h"
#include "search/MissReport.h"
#include "util/Elapsed.h"
#include "util/Error.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace graspbox
{

namespace
{

using nlohmann::json;

json vec(const Eigen::Vector3d& v)
{
  return vectorJson(v);
}

json graspJson(const RobotModel& robot, const Grasp& g, bool withTiming)
{
  json j = { { "style", g.styleId }, { "ocp", g.ocp }, { "face", g.face },
    { "rotation", g.rotation }, { "sample", g.sample }, { "delta_p_p", vec(g.deltaPalm) },
    { "palm_pose", poseJson(g.palmPose) }, { "intermediate_palm_pose", poseJson(g.touchPalmPose) },
    { "joints", jointMapJson(robot, g.q) }, { "contacts", contactsJson(robot, g.contacts) },
    { "ellipsoid", { { "value", g.closure.ellipsoid.value }, { "ok", g.closure.ellipsoid.ok } } },
    { "force_closure", g.closure.forceClosure }, { "holds", g.closure.holds },
    { "epsilon", g.closure.epsilon }, { "hull_facets", g.closure.hullFacets },
    { "closure",
      { { "mu", g.mu }, { "k", g.k }, { "f_max", g.fMax }, { "alpha", g.alpha },
        { "delta_f", g.deltaF } } },
    { "contact_model",
      g.contactModel == ClosureParameters::ContactModel::SoftFinger ? "soft_finger" : "point" } };
  if (g.contactModel == ClosureParameters::ContactModel::SoftFinger)
    j["torsional_friction"] = g.torsionalFriction;
  json dpi = json::array();
  for (const auto& d : g.deltaFingers)
    dpi.push_back(vec(d));
  j["delta_p_i"] = dpi;
  if (withTiming)
    j["timing_ms"] = { { "ellipsoid", g.closure.timing.ellipsoidMs },
      { "union_hull", g.closure.timing.unionHullMs }, { "hold", g.closure.timing.holdMs } };
  return j;
}

/// The nominal palm pose whose arm IK missed by least: where it is and by how much (null when no
/// pose failed its IK).
json closestIkJson(const SearchResult& s, const PalmPoseCauses& causes)
{
  if (causes.closestIkCandidate < 0)
    return nullptr;
  const PalmCandidate& c = s.palmCandidates[causes.closestIkCandidate];
  return { { "candidate", causes.closestIkCandidate }, { "style", c.styleId }, { "ocp", c.ocp },
    { "face", ocpFaceName(c.face) }, { "rotation", c.rotation },
    { "variant", variantName(c.variant) }, { "residual", c.ikError } };
}

} // namespace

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
  const SearchResult& s = result.search;
  const RobotModel& robot = *ws.robot;
  json j;
  j["found"] = s.found();
  j["status"] = statusName(s.status);
  const GraspStyle* style = ws.hand ? ws.hand->style(s.styleId) : nullptr;
  j["selected_style"] =
    style ? json{ { "id", style->id }, { "name", style->name } } : json(nullptr);
  j["style_order"] = result.styleOrder == SearchRequest::StyleOrder::Best ? "best" : "in_turn";
  j["styles"] = json::array();
  for (const StyleVerdict& v : s.selection.verdicts)
  {
    json outcome = nullptr;
    for (std::size_t k = 0; k < s.attempts.size(); ++k)
      if (s.attempts[k].styleId == v.styleId)
      {
        const StyleAttempt& a = s.attempts[k];
        outcome = { { "order", k }, { "status", statusName(a.status) },
          { "sample_budget", a.sampleBudget }, { "samples", a.samples },
          { "usable_palm_poses", a.usableCandidates }, { "grasps", a.grasps },
          { "reason", a.reason } };
      }
    j["styles"].push_back({ { "id", v.styleId }, { "name", v.name }, { "kept", v.kept },
      { "reason", v.reason }, { "score", v.score }, { "ocp", v.bestOcp }, { "outcome", outcome } });
  }
  j["ocps"] = json::array();
  const Eigen::Isometry3d T = ws.object ? ws.object->pose : Eigen::Isometry3d::Identity();
  for (const ObjectConvexPolygon& o : s.ocps)
  {
    json axes = json::array();
    for (int c = 0; c < 3; ++c)
      axes.push_back(vec(T.linear() * o.R_o.col(c)));
    json touching = json::array();
    for (int f = 0; f < 6; ++f)
      if (o.faceTouchesOther[f])
        touching.push_back(f);
    j["ocps"].push_back({ { "center", vec(T * o.p_o) }, { "axes", axes }, { "edges", vec(o.e_o) },
      { "touching_faces", touching } });
  }
  const ClosureParameters& cp = result.closure;
  j["closure_parameters"] = { { "mu", cp.mu }, { "k", cp.k }, { "f_max", cp.f_max },
    { "alpha", cp.alpha }, { "delta_f", cp.delta_f },
    { "final_test",
      cp.finalTest == ClosureParameters::FinalTest::CombinationHull             ? "combination"
        : cp.forceClosureTest == ClosureParameters::ForceClosureTest::UnionHull ? "hull"
                                                                                : "fast" },
    { "prefilter", result.ellipsoidPrefilter ? "ellipsoid" : "none" },
    { "contact_model", result.contactModel.empty() ? json(nullptr) : json(result.contactModel) },
    { "torsional_friction",
      result.torsionalFriction ? json(*result.torsionalFriction) : json(nullptr) } };
  j["center_of_mass"] = vec(s.centerOfMass);
  if (ws.object)
    j["object_pose"] = poseJson(ws.object->pose);
  j["rho"] = s.rho;
  j["palm_candidates"] = json::array();
  for (const PalmCandidate& c : s.palmCandidates)
    j["palm_candidates"].push_back({ { "style", c.styleId }, { "ocp", c.ocp },
      { "variant", variantName(c.variant) }, { "palm_pose", poseJson(c.palmPose) },
      { "approach",
        vec(c.grcPose.linear().col(ws.hand->style(c.styleId)->grc.approachAxis()) *
          ws.hand->style(c.styleId)->grc.approachSign()) },
      { "face", c.face }, { "rotation", c.rotation }, { "contains", c.contains },
      { "ik", c.ikSolved }, { "wrist_norm", c.wristNorm }, { "reason", c.reason } });
  j["samples"] = s.samples;
  const Rejections& r = s.rejections;
  j["rejections"] = { { "style", r.style }, { "palm_pose", r.palmPose }, { "ik", r.ik },
    { "finger_contact", r.finger }, { "collision", r.collision }, { "ellipsoid", r.ellipsoid },
    { "qhull", r.qhull } };
  const PalmPoseCauses causes = palmPoseCauses(s);
  json pairs = json::array();
  for (const auto& [pair, n] : causes.collisionPairs)
    pairs.push_back({ { "links", { pair.first, pair.second } }, { "poses", n } });
  j["rejections"]["palm_pose_causes"] = { { "touching_face", causes.touchingFace },
    { "containment", causes.containment }, { "arm_ik", causes.armIk },
    { "closest_ik_residual", causes.closestIkResidual }, { "closest_ik", closestIkJson(s, causes) },
    { "closest_containment",
      { { "grc_edge", causes.closestGrcEdge }, { "ocp_extent", causes.closestOcpExtent } } },
    { "collision", causes.collision }, { "collision_pairs", pairs } };
  if (!s.found())
    j["why"] = s.reason;
  if (s.found())
  {
    const Grasp& g = s.grasps.front();
    const json best = graspJson(robot, g, withTiming);
    for (const char* key : { "ocp", "face", "rotation", "sample", "palm_pose",
           "intermediate_palm_pose", "joints", "contacts", "ellipsoid", "force_closure", "holds",
           "epsilon", "delta_p_p", "delta_p_i", "contact_model" })
      j[key] = best[key];
  }
  else
  {
    j["contacts"] = json::array();
    j["force_closure"] = false;
    j["holds"] = false;
    j["epsilon"] = 0.0;
    j["ellipsoid"] = { { "value", 0.0 }, { "ok", false } };
  }
  j["grasps"] = json::array();
  for (const Grasp& g : s.grasps)
    j["grasps"].push_back(graspJson(robot, g, withTiming));
  if (withTiming)
  {
    const StageTimes& t = s.timing;
    j["timing_ms"] = { { "total", t.totalMs }, { "ocp", t.ocpMs },
      { "robot_world", t.robotWorldMs }, { "object_world", t.objectWorldMs },
      { "style", t.styleMs }, { "palm_pose", t.palmPoseMs }, { "ik", t.ikMs },
      { "finger", t.fingerMs }, { "collision", t.collisionMs }, { "ellipsoid", t.ellipsoidMs },
      { "final_test", t.finalMs } };
  }
  return j.dump(2) + "\n";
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
