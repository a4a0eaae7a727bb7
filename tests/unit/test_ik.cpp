// Inverse kinematics: success on reachable targets made by FK, limits, unreachable targets,
// position-only mode with a mimic finger, determinism.
#include "ModelBuilders.h"
#include "TestSupport.h"
#include "model/InverseKinematics.h"
#include "model/Kinematics.h"
#include "model/RobotModel.h"
#include "util/Error.h"
#include "util/Random.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace graspbox;
using test::makeJoint;
using test::makeLink;
using test::randomWithinLimits;

namespace
{

// A 7-dof arm: shoulder (z, y, x), elbow (y) 0.35 m below, wrist (z, y, x) 0.3 m further, a
// fixed tool link 0.1 m on.
RobotModel sevenDofArm()
{
  std::vector<Link> links;
  for (const char* n : { "base", "s1", "s2", "s3", "upper", "w1", "w2", "w3", "tool" })
    links.push_back(makeLink(n));
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(),
                        Z = Eigen::Vector3d::UnitZ(), O = Eigen::Vector3d::Zero();
  std::vector<Joint> joints{ makeJoint("sz", JointType::Revolute, 0, 1, Eigen::Vector3d(0, 0, 0.3),
                               Z, -2.8, 2.8),
    makeJoint("sy", JointType::Revolute, 1, 2, O, Y, -2.0, 2.0),
    makeJoint("sx", JointType::Revolute, 2, 3, O, X, -2.8, 2.8),
    makeJoint("ey", JointType::Revolute, 3, 4, Eigen::Vector3d(0, 0, 0.35), Y, 0.1, 2.6),
    makeJoint("wz", JointType::Revolute, 4, 5, Eigen::Vector3d(0, 0, 0.3), Z, -2.8, 2.8),
    makeJoint("wy", JointType::Revolute, 5, 6, O, Y, -1.8, 1.8),
    makeJoint("wx", JointType::Revolute, 6, 7, O, X, -2.8, 2.8),
    makeJoint("toolj", JointType::Fixed, 7, 8, Eigen::Vector3d(0, 0, 0.1), Z, 0, 0) };
  return RobotModel("arm7", links, joints);
}

double rotationAngle(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B)
{
  return std::abs(Eigen::AngleAxisd(A * B.transpose()).angle());
}

} // namespace

TEST(InverseKinematics, SolvesReachablePoseTargetsOfASevenDofArm)
{
  const RobotModel m = sevenDofArm();
  const int tool = m.linkIndex("tool");
  Random targets(42), solverRng(7);
  int successes = 0;
  for (int k = 0; k < 100; ++k)
  {
    const Eigen::VectorXd qTrue = randomWithinLimits(m, targets);
    IkRequest req;
    req.tipLink = tool;
    req.pointInTip = Eigen::Vector3d(0, 0, 0.02);
    const Eigen::Isometry3d T = linkPose(m, qTrue, tool);
    req.target = T;
    req.target.translation() = T * req.pointInTip;
    const IkResult r = solveIk(m, m.neutral(), req, solverRng);
    ASSERT_EQ(r.q.size(), m.dof());
    EXPECT_TRUE(m.withinLimits(r.q));
    EXPECT_EQ(r.reason.empty(), r.success) << r.reason; // a reason exactly when it failed
    if (!r.success)
      continue;
    ++successes;
    // Independent check of the reported errors and the tolerances.
    const Eigen::Isometry3d got = linkPose(m, r.q, tool);
    const double pe = (got * req.pointInTip - req.target.translation()).norm();
    const double oe = rotationAngle(got.linear(), req.target.linear());
    EXPECT_LE(pe, req.positionTolerance);
    EXPECT_LE(oe, req.orientationTolerance);
    EXPECT_NEAR(pe, r.positionError, 1e-9);
    EXPECT_NEAR(oe, r.orientationError, 1e-6);
  }
  EXPECT_GE(successes, 95);
}

TEST(InverseKinematics, RespectsJointLimitsAndMovesOnlyTheGivenVariables)
{
  const RobotModel m = sevenDofArm();
  const int tool = m.linkIndex("tool");
  Random targets(5), rng(9);
  Eigen::VectorXd seed = m.neutral();
  seed[0] = 0.5; // the first shoulder joint stays here
  for (int k = 0; k < 20; ++k)
  {
    Eigen::VectorXd qTrue = randomWithinLimits(m, targets);
    qTrue[0] = 0.5;
    IkRequest req;
    req.tipLink = tool;
    req.target = linkPose(m, qTrue, tool);
    req.variables = { 1, 2, 3, 4, 5, 6 };
    const IkResult r = solveIk(m, seed, req, rng);
    EXPECT_TRUE(m.withinLimits(r.q, 0.0));
    EXPECT_DOUBLE_EQ(r.q[0], 0.5);
  }
}

TEST(InverseKinematics, UnreachableTargetFailsWithinTheIterationBound)
{
  const RobotModel m = sevenDofArm();
  IkRequest req;
  req.tipLink = m.linkIndex("tool");
  req.target.translation() = Eigen::Vector3d(3.0, 0.0, 0.3); // the arm reaches ~0.75 m
  req.maxIterations = 50;
  req.restarts = 3;
  Random rng(1);
  const IkResult r = solveIk(m, m.neutral(), req, rng);
  EXPECT_FALSE(r.success);
  EXPECT_LE(r.iterations, (1 + req.restarts) * req.maxIterations);
  EXPECT_TRUE(m.withinLimits(r.q));
  // The best attempt stretches towards the target: error about 3 - reach.
  EXPECT_GT(r.positionError, 2.0);
  EXPECT_LT(r.positionError, 2.5);
  EXPECT_TRUE(std::isfinite(r.orientationError));
  // The reason says as much: the attempts, the iterations, the best error (4 digits, printed here).
  char pos[32];
  std::snprintf(pos, sizeof pos, "%.4g", r.positionError);
  EXPECT_EQ(r.reason.rfind("no converged solution in 4 attempt(s), " +
                std::to_string(r.iterations) + " iterations: the best is " + pos + " m and ",
              0),
    0u)
    << r.reason;
}

TEST(InverseKinematics, PositionOnlyFingertipWithMimicDistalJoint)
{
  // A planar finger in xz: base -mcp(y)-> proximal (0.05) -pip(y)-> middle (0.03) -dip (mimic
  // pip, x1)-> distal (0.02) -fixed-> tip.
  std::vector<Link> links;
  for (const char* n : { "palm", "prox", "mid", "dist", "tip" })
    links.push_back(makeLink(n));
  const Eigen::Vector3d Y = Eigen::Vector3d::UnitY();
  std::vector<Joint> joints{ makeJoint("mcp", JointType::Revolute, 0, 1, Eigen::Vector3d::Zero(), Y,
                               0.0, 1.6),
    makeJoint("pip", JointType::Revolute, 1, 2, Eigen::Vector3d(0, 0, 0.05), Y, 0.0, 1.6),
    makeJoint("dip", JointType::Revolute, 2, 3, Eigen::Vector3d(0, 0, 0.03), Y, 0.0, 1.6),
    makeJoint("tipj", JointType::Fixed, 3, 4, Eigen::Vector3d(0, 0, 0.02), Y, 0, 0) };
  joints[2].mimicJoint = 1;
  const RobotModel m("finger", links, joints);
  ASSERT_EQ(m.independentVariables().size(), 2u);
  Random targets(3), rng(4);
  int ok = 0;
  for (int k = 0; k < 30; ++k)
  {
    const Eigen::VectorXd qTrue = randomWithinLimits(m, targets);
    IkRequest req;
    req.tipLink = m.linkIndex("tip");
    req.positionOnly = true;
    req.target.translation() = linkPose(m, qTrue, req.tipLink).translation();
    const IkResult r = solveIk(m, m.neutral(), req, rng);
    if (!r.success)
      continue;
    ++ok;
    EXPECT_NEAR(r.q[2], r.q[1], 1e-12); // the mimic followed
    EXPECT_EQ(r.orientationError, 0.0);
    EXPECT_LE((linkPose(m, r.q, req.tipLink).translation() - req.target.translation()).norm(),
      req.positionTolerance);
  }
  EXPECT_GE(ok, 29);
  // A mimic variable cannot be asked to move on its own.
  IkRequest bad;
  bad.tipLink = 4;
  bad.variables = { 2 };
  EXPECT_THROW(solveIk(m, m.neutral(), bad, rng), InvalidArgument);
}

TEST(InverseKinematics, SameGeneratorSameAnswer)
{
  const RobotModel m = sevenDofArm();
  Random t(77);
  IkRequest req;
  req.tipLink = m.linkIndex("tool");
  req.target = linkPose(m, randomWithinLimits(m, t), req.tipLink);
  Random a(123), b(123);
  const IkResult ra = solveIk(m, m.neutral(), req, a);
  const IkResult rb = solveIk(m, m.neutral(), req, b);
  EXPECT_EQ(ra.success, rb.success);
  EXPECT_EQ(ra.iterations, rb.iterations);
  EXPECT_TRUE(test::isApprox(ra.q, rb.q, 0.0));
}

TEST(InverseKinematics, RejectsBadRequests)
{
  const RobotModel m = sevenDofArm();
  Random rng(1);
  IkRequest req;
  req.tipLink = 99;
  EXPECT_THROW(solveIk(m, m.neutral(), req, rng), InvalidArgument);
  req.tipLink = 8;
  EXPECT_THROW(solveIk(m, Eigen::VectorXd::Zero(3), req, rng), InvalidArgument);
  req.maxIterations = 0;
  EXPECT_THROW(solveIk(m, m.neutral(), req, rng), InvalidArgument);
}
