#include "io/PlanJson.h"

#include "io/InputLimits.h"
#include "io/JsonBounds.h"
#include "io/JsonValues.h"
#include "search/MissReport.h"
#include "util/Error.h"

#include <nlohmann/json.hpp>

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

std::string planResultToJson(const PlanContext& context, const PlanResult& result, bool withTiming)
{
  const SearchResult& s = result.search;
  const RobotModel& robot = *context.robot;
  const HandDescription* hand = context.hand;
  json j;
  j["found"] = s.found();
  j["status"] = statusName(s.status);
  const GraspStyle* style = hand ? hand->style(s.styleId) : nullptr;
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
      { "at_end", v.atEnd }, { "reason", v.reason }, { "score", v.score }, { "ocp", v.bestOcp },
      { "outcome", outcome } });
  }
  j["ocps"] = json::array();
  const Eigen::Isometry3d T = context.objectPose.value_or(Eigen::Isometry3d::Identity());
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
  if (context.objectPose)
    j["object_pose"] = poseJson(*context.objectPose);
  j["rho"] = s.rho;
  j["palm_candidates"] = json::array();
  for (const PalmCandidate& c : s.palmCandidates)
    j["palm_candidates"].push_back({ { "style", c.styleId }, { "ocp", c.ocp },
      { "variant", variantName(c.variant) }, { "palm_pose", poseJson(c.palmPose) },
      { "approach",
        vec(c.grcPose.linear().col(hand->style(c.styleId)->grc.approachAxis()) *
          hand->style(c.styleId)->grc.approachSign()) },
      { "face", c.face }, { "rotation", c.rotation }, { "contains", c.contains },
      { "ik", c.ikSolved }, { "wrist_norm", c.wristNorm }, { "clearance", c.clearance },
      { "score", c.score }, { "reason", c.reason } });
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

Grasp graspFromPlanJson(
  const std::string& text, const std::string& file, const PlanContext& context)
{
  checkJsonText(text, file, InputLimits{});
  nlohmann::json j;
  try
  {
    j = nlohmann::json::parse(text);
  }
  catch (const std::exception& e)
  {
    throw LoadError(file, std::string("malformed JSON: ") + e.what());
  }
  Grasp g;
  try
  {
    if (j.contains("found") && !j["found"].get<bool>())
      throw LoadError(file, "the plan found no grasp");
    const RobotModel& robot = *context.robot;
    g.q = context.initialPosture;
    for (const auto& [name, value] : j.at("joints").items())
    {
      const int joint = robot.jointIndex(name);
      if (joint < 0 || robot.joint(joint).variable < 0)
        throw LoadError(file, "joint '" + name + "' is not a movable joint of the robot");
      g.q[robot.joint(joint).variable] = value.get<double>();
    }
    robot.applyMimic(g.q);
    g.palmPose = poseFromJson(j.at("palm_pose"));
    g.touchPalmPose = poseFromJson(j.at("intermediate_palm_pose"));
    if (j.contains("style"))
      g.styleId = j["style"].get<int>();
    else if (j.contains("selected_style") && j["selected_style"].is_object())
      g.styleId = j["selected_style"].at("id").get<int>();
    for (const auto& c : j.at("contacts"))
    {
      Contact ct;
      const auto& p = c.at("position");
      const auto& n = c.at("normal");
      ct.position =
        Eigen::Vector3d(p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>());
      ct.normal =
        Eigen::Vector3d(n.at(0).get<double>(), n.at(1).get<double>(), n.at(2).get<double>());
      ct.link = robot.linkIndex(c.value("link", std::string()));
      g.contacts.push_back(ct);
    }
  }
  catch (const nlohmann::json::exception& e)
  {
    throw LoadError(file, std::string("not a plan document: ") + e.what());
  }
  return g;
}

Grasp loadPlanGrasp(const std::string& file, const PlanContext& context)
{
  return graspFromPlanJson(
    readBoundedFile(file, InputLimits{}.maxJsonBytes, "JSON", "maxJsonBytes"), file, context);
}

} // namespace graspbox
