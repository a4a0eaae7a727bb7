#pragma once
// The plan document (`graspbox-cli plan --json`, docs/cli.md): what one plan produced, written as
// JSON, and its best grasp read back (by `path --grasp`, the grasp-set panel, the MoveIt export).
// planner/GraspPlanner.h plans; this file only reads and writes.
#include "closure/WrenchSpace.h"
#include "hand/HandDescription.h"
#include "model/RobotModel.h"
#include "search/GraspSearch.h"
#include "search/SearchTrace.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>
#include <string>

namespace graspbox
{

/// What one plan produced (planner/GraspPlanner.h planGrasp) and its document reports.
struct PlanResult
{
  SearchResult search;
  SearchTrace trace;
  /// The closure parameters the search used (mu, k, f_max, alpha, δ_f, the final test) and whether
  /// the ellipsoid test gated, as reported in the plan JSON's "closure_parameters".
  ClosureParameters closure;
  bool ellipsoidPrefilter = false;
  /// The request's contact model override ("point", "soft_finger"; "" = each style's own, from
  /// the hand file) and gamma override.
  std::string contactModel;
  std::optional<double> torsionalFriction;
  /// Best when one style was searched by request (the paper's order, or a forced style).
  SearchRequest::StyleOrder styleOrder = SearchRequest::StyleOrder::InTurn;
};

/// What a plan document is written and read against: the robot planned with (joint and link
/// names), its hand description (style names, approach axes), the posture a read grasp's
/// unlisted joints keep, and the object's pose (the OCPs' world frame; none without an object).
/// The pointers are not owned; the workspace the plan ran in outlives the call.
struct PlanContext
{
  const RobotModel* robot = nullptr;
  const HandDescription* hand = nullptr;
  Eigen::VectorXd initialPosture;
  std::optional<Eigen::Isometry3d> objectPose;
};

/// The `plan --json` document. Without timing the output is byte-identical for equal seeds.
std::string planResultToJson(const PlanContext& context, const PlanResult& result, bool withTiming);

/// The best grasp of a plan document (keys `joints`, `palm_pose`, `intermediate_palm_pose`,
/// `contacts`, `style` or `selected_style`), or of one of its `grasps` objects; joints the
/// document does not list keep the context's initial posture, mimic joints follow their
/// leaders. Throws LoadError naming `source` for malformed JSON, a document that found no grasp,
/// a missing key or a joint that is not a movable joint of the robot.
Grasp graspFromPlanJson(
  const std::string& text, const std::string& source, const PlanContext& context);
/// The same from a file of at most InputLimits::maxJsonBytes bytes.
Grasp loadPlanGrasp(const std::string& file, const PlanContext& context);

} // namespace graspbox
