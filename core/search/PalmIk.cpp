#include "search/PalmIk.h"

namespace graspbox
{

std::vector<int> independentOf(const RobotModel& robot, const std::vector<int>& variables)
{
  std::vector<int> out;
  for (int v : variables)
    if (!robot.joint(robot.variableJoint(v)).isMimic())
      out.push_back(v);
  return out;
}

IkRequest palmIkRequest(const HandDescription& hand, const std::vector<int>& armVariables,
  const Eigen::Isometry3d& target, const IkBudget& budget)
{
  IkRequest req;
  req.tipLink = hand.palmLinkIndex;
  req.target = target;
  req.variables = armVariables;
  req.maxIterations = budget.maxIterations;
  req.restarts = budget.restarts;
  return req;
}

} // namespace graspbox
