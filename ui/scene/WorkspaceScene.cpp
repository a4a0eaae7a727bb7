#include "scene/WorkspaceScene.h"

#include "model/Kinematics.h"

namespace graspbox::ui {

void showWorkspace(GraspScene& scene, const Workspace& ws)
{
  scene.clearEnvironment();
  for (const EnvironmentModel& env : ws.environment)
    scene.addEnvironment(*env.model, env.linkPoses);
  scene.setRobot(ws.robot);
  showPosture(scene, ws, ws.initialPosture);
  if (ws.object)
    scene.setObject(*ws.object);
  else
    scene.setObject(ObjectModel{});
}

void showPosture(GraspScene& scene, const Workspace& ws, const Eigen::VectorXd& q)
{
  if (ws.robot)
    scene.setRobotPose(forwardKinematics(*ws.robot, q));
}

}  // namespace graspbox::ui
