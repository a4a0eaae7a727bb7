#pragma once
// The arm IK requests of the search: the palm link at a pose, moving the arm's independent joints
// (mimic joints follow), with the iteration budgets of SearchRequest::IkBudgets.
#include "hand/HandDescription.h"
#include "model/InverseKinematics.h"
#include "model/RobotModel.h"
#include "util/Random.h"

#include <vector>

namespace graspbox
{

/// An IK budget: iterations per attempt and extra random restarts.
struct IkBudget
{
  int maxIterations = 60;
  int restarts = 0;
};

/// The variables of `variables` that are not mimic joints (the ones IK may move).
std::vector<int> independentOf(const RobotModel& robot, const std::vector<int>& variables);

/// Solves a palmIkRequest. A floating hand (HandDescription::floating) is solved in closed form:
/// its six virtual joints are set so that the palm is at the target exactly (success when that is
/// within their limits); an arm by solveIk.
IkResult solvePalmIk(const RobotModel& robot, const HandDescription& hand,
  const Eigen::VectorXd& seed, const IkRequest& request, Random& rng);

/// The arm IK request that puts the palm at `target`, moving `armVariables`.
IkRequest palmIkRequest(const HandDescription& hand, const std::vector<int>& armVariables,
  const Eigen::Isometry3d& target, const IkBudget& budget);

} // namespace graspbox
