#include "planner/MotionPlanner.h"

#include "collision/CollisionModel.h"
#include "planner/GraspPlanner.h"
#include "util/Error.h"

#include <algorithm>
#include <vector>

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

namespace
{
bool samePosture(const Grasp& a, const Grasp& b)
{
  return a.q.size() == b.q.size() && a.q == b.q;
}
} // namespace

GraspPathResult planGraspWithPath(const Workspace& ws, const PlanRequest& plan,
  const Eigen::VectorXd& start, const PathRequest& path, int graspTries)
{
  GraspPathResult out;
  PlanRequest first = plan;
  first.search.count = 1;
  out.plan = planGrasp(ws, first);
  if (!out.plan.search.found())
    return out;
  const Grasp best = out.plan.search.grasps.front();
  out.path = planGraspPath(ws, best, start, path);
  out.approachesTried = 1;
  out.grasp = 0;
  if (out.path.status != PathStatus::InvalidGoal || graspTries <= 1)
    return out;
  // The best grasp's approach is blocked: more grasps from the same samples, drawn further.
  PlanRequest more = plan;
  more.search.count = graspTries;
  out.plan = planGrasp(ws, more);
  std::vector<Grasp> tried = { best };
  for (int i = 0; i < static_cast<int>(out.plan.search.grasps.size()); ++i)
  {
    const Grasp& g = out.plan.search.grasps[i];
    if (std::any_of(tried.begin(), tried.end(), [&](const Grasp& t) { return samePosture(t, g); }))
    {
      if (samePosture(g, best))
        out.grasp = i; // the failed approach's grasp, in the new ranking
      continue;
    }
    tried.push_back(g);
    out.path = planGraspPath(ws, g, start, path);
    ++out.approachesTried;
    out.grasp = i;
    if (out.path.status != PathStatus::InvalidGoal)
      return out;
  }
  return out;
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
