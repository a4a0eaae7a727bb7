#include "search/PalmIk.h"

#include "model/Kinematics.h"
#include "model/RobotComposition.h"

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

IkResult solvePalmIk(const RobotModel& robot, const HandDescription& hand,
  const Eigen::VectorXd& seed, const IkRequest& request, Random& rng)
{
  if (!hand.floating || hand.arm.variables.size() != 6)
    return solveIk(robot, seed, request, rng);
  // The palm's pose relative to the hand's root (the link below the virtual joints) does not
  // depend on the virtual joints: put the root where it brings the palm onto the target.
  const int root = robot.joint(hand.arm.jointIndices.back()).childLink;
  const std::vector<Eigen::Isometry3d> poses = forwardKinematics(robot, seed);
  const Eigen::Isometry3d rootToPalm = poses[root].inverse() * poses[request.tipLink];
  const Eigen::Matrix<double, 6, 1> values =
    floatingJointValues(request.target * rootToPalm.inverse());
  IkResult r;
  r.q = seed;
  r.success = true;
  for (int i = 0; i < 6; ++i)
  {
    const Joint& j = robot.joint(hand.arm.jointIndices[i]);
    r.q[hand.arm.variables[i]] = values[i];
    if (values[i] < j.lower || values[i] > j.upper)
      r.success = false;
  }
  const Eigen::Isometry3d palm = forwardKinematics(robot, r.q)[request.tipLink];
  r.positionError = (palm.translation() - request.target.translation()).norm();
  r.orientationError =
    Eigen::AngleAxisd(palm.linear().transpose() * request.target.linear()).angle();
  r.success = r.success && r.positionError <= request.positionTolerance &&
    r.orientationError <= request.orientationTolerance;
  r.iterations = 1;
  return r;
}

} // namespace graspbox
