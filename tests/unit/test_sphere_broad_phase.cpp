// The path planner's broad phase (collision/SphereBroadPhase) skips pairs whose bounding spheres
// are apart; its verdict must be CollisionWorld::checkRobot's, the full check, on every posture:
// random postures of the built-in arm and hand by the table and the vase (many in collision, many
// free), with and without the fingertips excluded from the object check.
#include "BoundedRequests.h"
#include "collision/CollisionWorld.h"
#include "collision/SphereBroadPhase.h"
#include "model/Kinematics.h"
#include "util/Random.h"

#include <gtest/gtest.h>

using namespace graspbox;

TEST(SphereBroadPhase, AgreesWithTheFullCheckOnRandomPostures)
{
  const Workspace ws = test::defaultWorkspace();
  std::unique_ptr<CollisionWorld> world = makeCollisionWorld(ws);
  SphereBroadPhase broad(*ws.robot, *world, &*ws.object);
  std::vector<int> fingertips;
  for (const auto& f : ws.hand->fingers)
    fingertips.insert(fingertips.end(), f.contactLinkIndices.begin(), f.contactLinkIndices.end());
  Random rng(5);
  int colliding = 0, free = 0;
  const RobotModel& robot = *ws.robot;
  for (int n = 0; n < 300; ++n)
  {
    // Around the initial posture (near the table and the vase), every joint within its limits.
    Eigen::VectorXd q = ws.initialPosture;
    for (int v : robot.independentVariables())
    {
      const Joint& j = robot.joint(robot.variableJoint(v));
      q[v] = std::clamp(q[v] + rng.uniform(-0.8, 0.8), j.lower, j.upper);
    }
    robot.applyMimic(q);
    for (const std::vector<int>& ex : { std::vector<int>{}, fingertips })
    {
      world->setJointValues(q);
      CollisionCheckRequest full;
      full.objectExcludedLinks = ex;
      const bool expected = world->checkRobot(full).inCollision;
      EXPECT_EQ(broad.collides(q, ex), expected) << "posture " << n;
      (expected ? colliding : free) += 1;
    }
  }
  EXPECT_EQ(broad.checks(), 600);
  // The comparison covers both verdicts.
  EXPECT_GT(colliding, 30);
  EXPECT_GT(free, 30);
}
