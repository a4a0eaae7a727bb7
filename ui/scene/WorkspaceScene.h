#pragma once
// Fills a GraspScene from core's Workspace: robot (at a posture), environment, object.
#include <Eigen/Core>

#include "planner/Workspace.h"
#include "scene/GraspScene.h"

namespace graspbox::ui {

/// Replaces the scene's robot, environment and object with the workspace's.
void showWorkspace(GraspScene& scene, const Workspace& ws);
/// Moves the robot's actors to posture q (forward kinematics in core).
void showPosture(GraspScene& scene, const Workspace& ws, const Eigen::VectorXd& q);

}  // namespace graspbox::ui
