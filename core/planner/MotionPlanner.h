#pragma once
// The approach path of a planned grasp (paper Sec. V) through the planner facade: the grasp comes
// from planGrasp, or from a `plan --json` file.
#include "path/ApproachPlanner.h"
#include "planner/Workspace.h"
#include "search/GraspSearch.h"

#include <string>

namespace graspbox
{

/// The path problem of a grasp: robot, hand, the workspace's collision model with its table and
/// object (makeCollisionModel), the start, the final posture Grasp::q, the touch and
/// final palm poses, the style's open posture (HandDescription::openPostureOf) and the grasp's
/// contact links. Throws InvalidArgument when the workspace has no hand description.
PathProblem pathProblemFor(const Workspace& ws, const Grasp& grasp, const Eigen::VectorXd& start);

/// Plans from `start` to the grasp's final posture in the workspace (table, object).
PathResult planGraspPath(const Workspace& ws, const Grasp& grasp, const Eigen::VectorXd& start,
  const PathRequest& request);

/// Reads the best grasp of a `graspbox-cli plan --json` document for the workspace's robot:
/// io/PlanJson.h loadPlanGrasp with planContextOf(ws). Throws LoadError naming the file.
Grasp loadGraspJson(const std::string& file, const Workspace& ws);
/// The same from the document's text (graspFromPlanJson); `source` names it in errors.
Grasp graspFromJson(const std::string& text, const std::string& source, const Workspace& ws);

} // namespace graspbox
