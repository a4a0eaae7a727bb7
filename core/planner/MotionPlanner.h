#pragma once
// The approach path of a planned grasp (paper Sec. V) through the planner facade: the grasp comes
// from planGrasp, or from a `plan --json` file.
#include "path/ApproachPlanner.h"
#include "planner/GraspPlanner.h"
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

/// A grasp and its approach path (graspbox-cli path without --grasp).
struct GraspPathResult
{
  PlanResult plan; ///< the search whose grasp the path reaches (the last one run)
  int grasp = -1;  ///< index into plan.search.grasps of the grasp `path` goes to; -1: no grasp
  int approachesTried = 0;
  PathResult path; ///< the last approach planned (the found one, or the last failure)
};

/// planGrasp, then planGraspPath to its best grasp. When that approach's goal is blocked
/// (PathStatus::InvalidGoal: the touch pose, the translation along d_r or the closing collides,
/// e.g. a wrist running into the table) and graspTries > 1, the search is run again with the same
/// seed for up to graspTries grasps (the same samples, drawn further) and the approaches to the
/// grasps not tried yet (other final postures) are planned in their order, best epsilon first,
/// until one is found. Other path failures (no path within the planner's bounds, an invalid start)
/// are returned at once.
GraspPathResult planGraspWithPath(const Workspace& ws, const PlanRequest& plan,
  const Eigen::VectorXd& start, const PathRequest& path, int graspTries = 1);

/// Reads the best grasp of a `graspbox-cli plan --json` document for the workspace's robot:
/// io/PlanJson.h loadPlanGrasp with planContextOf(ws). Throws LoadError naming the file.
Grasp loadGraspJson(const std::string& file, const Workspace& ws);
/// The same from the document's text (graspFromPlanJson); `source` names it in errors.
Grasp graspFromJson(const std::string& text, const std::string& source, const Workspace& ws);

} // namespace graspbox
