#include "planner/MotionPlanner.h"

#include "collision/CollisionModel.h"
#include "planner/GraspPlanner.h"
#include "util/Error.h"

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
  return loadPlanGrasp(file, planContextOf(ws));
}

Grasp graspFromJson(const std::string& text, const std::string& source, const Workspace& ws)
{
  return graspFromPlanJson(text, source, planContextOf(ws));
}

} // namespace graspbox
