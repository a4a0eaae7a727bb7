#pragma once
// The text shown for what a click in the 3-D view hit: its name and properties, from core's models.
#include "planner/Workspace.h"
#include "scene/GraspScene.h"

#include <Eigen/Core>
#include <QString>

namespace graspbox::ui
{

/// One line for the status bar, e.g. "link r_forearm" or "OCP B".
QString pickSummary(const PickResult& pick);
/// Several lines: the summary, then the properties (a link: its mass, parent joint and its value at
/// posture q, world position; the object: mass, file, pose; an OCP or GRC box: centre and edges
/// e_o / e_r in mm, the GRC's style), and the picked point (world, m). "" for Kind::None.
QString pickDetails(const PickResult& pick, const Workspace& ws, const Eigen::VectorXd& q);

} // namespace graspbox::ui
