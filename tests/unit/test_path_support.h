#pragma once
// Shared by the test_path_*.cpp tests: the built-in scenes, a hand-made collision-free grasp of the
// vase neck (until the grasp search supplies one) and an independent re-check of a trajectory.
#include "TestSupport.h"
#include "collision/CollisionWorld.h"
#include "model/InverseKinematics.h"
#include "model/Kinematics.h"
#include "path/ApproachPlanner.h"
#include "planner/Workspace.h"
#include "util/Error.h"
#include "util/Random.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <gtest/gtest.h>
#include <cstdlib>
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
  PathProblem problem;
  Eigen::Isometry3d finalPalm = Eigen::Isometry3d::Identity();
  Eigen::Vector3d approach = Eigen::Vector3d::UnitX(); // world direction of the palm's motion
  std::vector<int> contactLinks;
};

/// A grasp-like goal on the vase neck in `scene` (a file in resources/scenes): the palm normal
/// horizontal at 60° azimuth, the neck axis along the palm's y, 9 cm in front of the palm; the
/// index, middle and third fingers at 0.6 of style 229's reference posture, the thumb open. The
/// touch pose is 68.5 mm back along the palm normal (GRC half depth 35 mm + neck radius 33.5 mm).
/// The default request with its wall-clock limit scaled by $GRASPBOX_TEST_TIME_SCALE (the sanitizer
/// run sets it: instrumented code runs several times slower, and a plan cut off by the clock is
/// not what these tests are about).
inline PathRequest testPathRequest()
{
  PathRequest r;
  if (const char* s = std::getenv("GRASPBOX_TEST_TIME_SCALE"))
  {
    const double k = std::atof(s);
    if (k > 1.0)
    {
      r.timeLimit *= k;
      r.simplifyTimeLimit *= k;
    }
  }
  return r;
}

inline std::unique_ptr<PathScene> makePathScene(const std::string& scene)
{
  auto s = std::make_unique<PathScene>();
  WorkspaceRequest wr;
  wr.sceneFile = resources() + "/scenes/" + scene;
  s->ws = loadWorkspace(wr);
  s->world = makeCollisionWorld(s->ws);
  const RobotModel& robot = *s->ws.robot;
  const HandDescription& hand = *s->ws.hand;
  const Eigen::Vector3d neck = s->ws.object->pose * Eigen::Vector3d(0, 0, 0.21);
  const double phi = M_PI / 3;
  Eigen::Matrix3d R;
  R.col(1) = -Eigen::Vector3d::UnitZ();
  R.col(2) = Eigen::Vector3d(std::cos(phi), std::sin(phi), 0);
  R.col(0) = R.col(1).cross(R.col(2));
  Eigen::Isometry3d palm = Eigen::Isometry3d::Identity();
  palm.linear() = R;
  palm.translation() = neck - R * Eigen::Vector3d(0.05, 0, 0.09);
  IkRequest ik;
  ik.tipLink = hand.palmLinkIndex;
  ik.target = palm;
  ik.variables = hand.arm.variables;
  ik.restarts = 30;
  Random rng(3);
  const Eigen::VectorXd open = applyPosture(robot, robot.neutral(), hand.openPosture);
  IkResult sol = solveIk(robot, open, ik, rng);
  EXPECT_TRUE(sol.success);
  std::map<std::string, double> posture = hand.openPosture;
  for (const auto& [joint, value] : hand.style(229)->referencePosture)
    if (joint.rfind("thumb", 0) != 0)
      posture[joint] = 0.6 * value;
  Eigen::VectorXd qFinal = applyPosture(robot, sol.q, posture);
  for (const auto& f : hand.fingers)
    s->contactLinks.insert(
      s->contactLinks.end(), f.contactLinkIndices.begin(), f.contactLinkIndices.end());
  s->finalPalm = linkPose(robot, qFinal, hand.palmLinkIndex);
  s->approach = R.col(2);
  PathProblem& p = s->problem;
  p.robot = s->ws.robot;
  p.hand = s->ws.hand;
  p.world = s->world.get();
  p.start = s->ws.initialPosture;
  p.finalPosture = qFinal;
  p.touchPalmPose = s->finalPalm;
  p.touchPalmPose.translation() -= 0.0685 * s->approach;
  p.finalPalmPose = s->finalPalm;
  p.object = &*s->ws.object;
  p.contactLinks = s->contactLinks;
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
