#pragma once
// A set of planned grasps to inspect (docs/gui.md, "Grasp sets"): a `plan --json` document (its
// grasps, best first) or a batch JSON-lines file (docs/batch.md: every plan's grasps, plans that
// found none, and objects that failed), as rows, each able to give back its Grasp without
// planning again.
#include "io/PlanJson.h"
#include "search/GraspSearch.h"

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace graspbox
{

struct GraspSetRow
{
  std::string object;     ///< the batch line's object file; "" in a plan document
  std::uint64_t seed = 0; ///< the batch line's seed (0 in a plan document)
  int rank = -1;          ///< index in its plan's grasps; -1 when the plan found none
  bool found = false;
  int style = 0;
  double epsilon = 0.0;
  double ellipsoidValue = 0.0; ///< n - f of eq. 3
  /// Why there is no grasp: the plan's status ("budget_exhausted", ...) or the line's error.
  std::string why;
  Eigen::Vector3d centerOfMass = Eigen::Vector3d::Zero(); ///< the plan's, world frame
  double rho = 0.0;                                       ///< the plan's torque scale, m
  double mu = 0.0, fMax = 0.0;                            ///< the grasp's test parameters
  int k = 0;
  std::string graspJson; ///< the grasp's JSON object (for graspOfRow)
};

/// Reads a plan document or a batch file (told apart by content: one JSON document, or JSON
/// lines). At most maxRows rows; files larger than 1 GiB are refused. Throws LoadError naming the
/// file (and the line of a batch file) for anything else.
std::vector<GraspSetRow> loadGraspSet(const std::string& file, std::size_t maxRows = 1000000);

/// The row's grasp (posture, palm poses, contacts, style) for `context`, whose robot must be the
/// one it was planned with (planner/GraspPlanner.h planContextOf(ws) for a workspace). Throws
/// LoadError naming `source` when the row has no grasp or its joints are not the robot's.
Grasp graspOfRow(const GraspSetRow& row, const PlanContext& context, const std::string& source);

} // namespace graspbox
