#include "io/MoveItExport.h"

#include "io/JsonValues.h"
#include "util/Error.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace graspbox
{

namespace
{

using nlohmann::json;

// The hand's non-mimic finger joints: names and variables.
std::vector<std::pair<std::string, int>> handJoints(const PlanContext& context)
{
  std::vector<std::pair<std::string, int>> out;
  for (int v : context.hand->handVariables())
  {
    const std::string& name = context.robot->joint(context.robot->variableJoint(v)).name;
    if (std::find(context.hand->mimicJoints.begin(), context.hand->mimicJoints.end(), name) ==
      context.hand->mimicJoints.end())
      out.push_back({ name, v });
  }
  return out;
}

MoveItTranslation translation(const std::string& frame, const Eigen::Vector3d& dir, double desired,
  const MoveItExportRequest& r)
{
  MoveItTranslation t;
  t.frameId = frame;
  t.direction = dir;
  t.desiredDistance = desired;
  t.minDistance = r.minDistanceFraction * desired;
  return t;
}

MoveItGrasp graspOf(const json& g, const Eigen::Isometry3d& objectPose, const PlanContext& context,
  const MoveItExportRequest& r, const std::string& objectFrame)
{
  MoveItGrasp m;
  const GraspStyle* style = context.hand->style(g.at("style").get<int>());
  if (!style)
    throw InvalidArgument("style " + std::to_string(g.at("style").get<int>()) +
      " is not a style of the hand description");
  const std::map<std::string, double> open = context.hand->openPostureOf(*style);
  for (const auto& [name, v] : handJoints(context))
  {
    m.handJoints.push_back(name);
    const auto it = open.find(name);
    m.preGraspPositions.push_back(it != open.end() ? it->second : context.initialPosture[v]);
    m.graspPositions.push_back(g.at("joints").at(name).get<double>());
  }
  m.postureTime = r.postureTime;
  const bool inObject = r.frame == MoveItExportRequest::Frame::Object;
  const Eigen::Isometry3d toFrame = inObject ? objectPose.inverse() : Eigen::Isometry3d::Identity();
  const std::string frame = inObject ? objectFrame : r.worldFrame;
  const Eigen::Isometry3d palm = poseFromJson(g.at("palm_pose"));
  const Eigen::Isometry3d touch = poseFromJson(g.at("intermediate_palm_pose"));
  m.poseFrameId = frame;
  m.pose = toFrame * palm;
  // d_r: from the intermediate goal to the palm pose (world), expressed in the chosen frame.
  const Eigen::Vector3d approach = palm.translation() - touch.translation();
  const double d = approach.norm();
  const Eigen::Vector3d dir = d > 1e-9 ? Eigen::Vector3d(approach / d) : -Eigen::Vector3d::UnitZ();
  m.approach = translation(frame, toFrame.linear() * dir, d > 1e-9 ? d : 0.0, r);
  const Eigen::Vector3d up = toFrame.linear() * Eigen::Vector3d::UnitZ();
  m.retreat = translation(frame, up, r.retreatDistance, r);
  m.placeRetreat = m.retreat;
  m.quality = g.at("epsilon").get<double>();
  m.maxContactForce = g.at("closure").at("f_max").get<double>();
  m.allowedTouchObjects = { objectFrame };
  return m;
}

std::vector<MoveItGrasp> graspsOf(const json& plan, const PlanContext& context,
  const MoveItExportRequest& r, const std::string& idPrefix, const std::string& objectFrame)
{
  std::vector<MoveItGrasp> out;
  const Eigen::Isometry3d objectPose = poseFromJson(plan.at("object_pose"));
  int rank = 0;
  for (const json& g : plan.at("grasps"))
  {
    out.push_back(graspOf(g, objectPose, context, r, objectFrame));
    out.back().id = idPrefix + "grasp-" + std::to_string(rank++);
  }
  return out;
}

void requireHand(const PlanContext& context)
{
  if (!context.hand)
    throw InvalidArgument("moveit export needs the robot's hand description");
}

} // namespace

std::vector<MoveItGrasp> moveItGraspsOfPlan(const std::string& planJson, const std::string& source,
  const PlanContext& context, const MoveItExportRequest& request, const std::string& idPrefix)
{
  requireHand(context);
  try
  {
    const json plan = json::parse(planJson);
    if (!plan.at("found").get<bool>())
      throw LoadError(source, "the plan found no grasp");
    return graspsOf(plan, context, request, idPrefix, request.objectFrame);
  }
  catch (const json::exception& e)
  {
    throw LoadError(source, std::string("not a plan document: ") + e.what());
  }
  catch (const InvalidArgument& e)
  {
    throw LoadError(source, e.what());
  }
}

std::vector<MoveItGrasp> moveItGraspsOfBatch(
  const std::string& batchFile, const PlanContext& context, const MoveItExportRequest& request)
{
  requireHand(context);
  std::ifstream in(batchFile, std::ios::binary);
  if (!in)
    throw LoadError(batchFile, "no such file");
  std::vector<MoveItGrasp> out;
  std::string text;
  for (int n = 1; std::getline(in, text); ++n)
  {
    if (text.empty())
      continue;
    try
    {
      const json line = json::parse(text);
      if (line.contains("error") || !line.at("plan").at("found").get<bool>())
        continue;
      const std::string object = line.at("object").get<std::string>();
      const std::string name = std::filesystem::path(object).filename().string();
      const std::string stem = name.substr(0, name.find('.')); // vase.object.yaml -> vase
      const std::string prefix =
        stem + "/seed-" + std::to_string(line.at("seed").get<std::uint64_t>()) + "/";
      for (MoveItGrasp& g : graspsOf(line.at("plan"), context, request, prefix, stem))
        out.push_back(std::move(g));
    }
    catch (const json::exception& e)
    {
      throw LoadError(batchFile, "line " + std::to_string(n) + " is not a batch line: " + e.what());
    }
    catch (const InvalidArgument& e)
    {
      throw LoadError(batchFile, "line " + std::to_string(n) + ": " + e.what());
    }
  }
  return out;
}

} // namespace graspbox
