#include "planner/MotionPlanner.h"

#include "collision/CollisionModel.h"
#include "io/JsonValues.h"
#include "util/Error.h"

#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

namespace graspbox
{

PathProblem pathProblemFor(const Workspace& ws, const Grasp& grasp, const Eigen::VectorXd& start)
{
  if (!ws.hand)
    throw InvalidArgument("path planning needs a hand description");
  PathProblem problem;
  problem.robot = ws.robot;
  problem.hand = ws.hand;
  problem.collision = makeCollisionModel(ws);
  problem.start = start;
  problem.finalPosture = grasp.q;
  problem.touchPalmPose = grasp.touchPalmPose;
  problem.finalPalmPose = grasp.palmPose;
  problem.object = ws.object ? &*ws.object : nullptr;
  if (const GraspStyle* style = ws.hand->style(grasp.styleId))
    problem.openPosture = ws.hand->openPostureOf(*style);
  for (const Contact& c : grasp.contacts)
    if (c.link >= 0)
      problem.contactLinks.push_back(c.link);
  return problem;
}

PathResult planGraspPath(
  const Workspace& ws, const Grasp& grasp, const Eigen::VectorXd& start, const PathRequest& request)
{
  if (!ws.hand)
    throw InvalidArgument("path planning needs a hand description");
  return planApproach(pathProblemFor(ws, grasp, start), request);
}

Grasp loadGraspJson(const std::string& file, const Workspace& ws)
{
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw LoadError(file, "no such file");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return graspFromJson(text, file, ws);
}

Grasp graspFromJson(const std::string& text, const std::string& file, const Workspace& ws)
{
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
    const RobotModel& robot = *ws.robot;
    g.q = ws.initialPosture;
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

} // namespace graspbox
