#pragma once
// Shared by the test_path_*.cpp tests: the built-in scenes with the grasp the planner finds there,
// and an independent re-check of a trajectory.
#include "BoundedRequests.h"
#include "TestSupport.h"
#include "collision/CollisionWorld.h"
#include "model/InverseKinematics.h"
#include "model/Kinematics.h"
#include "path/ApproachPlanner.h"
#include "planner/GraspPlanner.h"
#include "planner/MotionPlanner.h"
#include "planner/Workspace.h"
#include "util/Error.h"
#include "util/Random.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdlib>
#include <gtest/gtest.h>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace graspbox::test
{

struct PathScene
{
  Workspace ws;
  std::unique_ptr<CollisionWorld> world;
  Grasp grasp;
  PathProblem problem;
  Eigen::Isometry3d finalPalm = Eigen::Isometry3d::Identity();
  Eigen::Vector3d approach = Eigen::Vector3d::UnitX(); // world direction of the palm's motion
  double approachLength = 0.0;                         // touch palm pose to final palm pose, m
  std::vector<int> contactLinks;
};

/// `scene` (a file in resources/scenes) with the grasp the planner finds there for seed 1 (the
/// vase, style 229) and its path problem (planner/MotionPlanner.h pathProblemFor): the paper's
/// pipeline end to end. finalPalm, approach and contactLinks restate the grasp for the checks.
inline std::unique_ptr<PathScene> makePathScene(const std::string& scene)
{
  auto s = std::make_unique<PathScene>();
  WorkspaceRequest wr;
  wr.sceneFile = resources() + "/scenes/" + scene;
  s->ws = loadWorkspace(wr);
  s->world = makeCollisionWorld(s->ws);
  PlanRequest plan = testPlanRequest();
  plan.search.seed = 1;
  const PlanResult planned = planGraspBounded(s->ws, plan);
  EXPECT_TRUE(planned.search.found()) << statusName(planned.search.status);
  if (!planned.search.found())
    return s;
  s->grasp = planned.search.grasps.front();
  s->problem = pathProblemFor(s->ws, s->grasp, s->ws.initialPosture);
  // The palm pose of the final posture (the search's palmPose is its IK target, within 0.1 mm).
  s->finalPalm = linkPose(*s->ws.robot, s->grasp.q, s->ws.hand->palmLinkIndex);
  const Eigen::Vector3d d = s->finalPalm.translation() - s->grasp.touchPalmPose.translation();
  s->approachLength = d.norm();
  s->approach = d / d.norm();
  s->contactLinks = s->problem.contactLinks;
  return s;
}

/// The first colliding state found when every straight piece between consecutive trajectory points
/// is re-sampled with `step` (rad, every joint), by CollisionWorld::checkRobot itself; from the
/// point index `closeFrom` on, the contact links may touch the object. "" when all are free.
inline std::string firstTrajectoryCollision(CollisionWorld& world,
  const std::vector<TrajectoryPoint>& traj, std::size_t closeFrom,
  const std::vector<int>& contactLinks, double step)
{
  for (std::size_t k = 0; k + 1 < traj.size(); ++k)
  {
    const Eigen::VectorXd& a = traj[k].q;
    const Eigen::VectorXd& b = traj[k + 1].q;
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).cwiseAbs().maxCoeff() / step)));
    for (int i = 0; i <= n; ++i)
    {
      world.setJointValues(a + (b - a) * (static_cast<double>(i) / n));
      CollisionCheckRequest request;
      if (k >= closeFrom)
        request.objectExcludedLinks = contactLinks;
      const CollisionReport report = world.checkRobot(request);
      if (report.inCollision)
        return "point " + std::to_string(k) + " + " + std::to_string(i) + "/" + std::to_string(n) +
          ": " + report.pairs.front().first + " - " + report.pairs.front().second;
    }
  }
  return "";
}

/// Index of the first trajectory point equal to q (the trajectory's size when none is).
inline std::size_t indexOf(const std::vector<TrajectoryPoint>& traj, const Eigen::VectorXd& q)
{
  for (std::size_t k = 0; k < traj.size(); ++k)
    if ((traj[k].q - q).cwiseAbs().maxCoeff() == 0.0)
      return k;
  return traj.size();
}

} // namespace graspbox::test
