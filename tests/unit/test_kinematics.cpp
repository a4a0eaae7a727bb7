// Forward kinematics and Jacobians against hand-computed poses and finite differences.
#include "ModelBuilders.h"
#include "TestSupport.h"
#include "io/UrdfLoader.h"
#include "model/Kinematics.h"
#include "model/RobotModel.h"
#include "util/Error.h"
#include "util/Random.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace graspbox;
using test::isApprox;
using test::makeJoint;
using test::makeLink;

namespace
{

constexpr double L1 = 0.7, L2 = 0.4;

// Planar arm in the xy plane: base -q1-> upper -q2-> fore -fixed-> tip, L1 and L2 long.
RobotModel planarArm()
{
  std::vector<Link> links{ makeLink("base"), makeLink("upper"), makeLink("fore"), makeLink("tip") };
  std::vector<Joint> joints{ makeJoint("q1", JointType::Revolute, 0, 1, Eigen::Vector3d::Zero()),
    makeJoint("q2", JointType::Revolute, 1, 2, Eigen::Vector3d(L1, 0, 0)),
    makeJoint("tipj", JointType::Fixed, 2, 3, Eigen::Vector3d(L2, 0, 0)) };
  return RobotModel("planar", links, joints);
}

// A spatial chain of 6 variables, the 4th a mimic of the 2nd (x2, +0.1), with fixed offsets and
// tilted axes so that no column is trivially aligned.
RobotModel spatialChain()
{
  std::vector<Link> links;
  for (int i = 0; i <= 6; ++i)
    links.push_back(makeLink("l" + std::to_string(i)));
  std::vector<Joint> joints;
  const Eigen::Vector3d axes[6] = { Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 1, 0),
    Eigen::Vector3d(1, 1, 0).normalized(), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(1, 0, 0),
    Eigen::Vector3d(0.3, -0.2, 1).normalized() };
  const JointType types[6] = { JointType::Revolute, JointType::Revolute, JointType::Prismatic,
    JointType::Revolute, JointType::Continuous, JointType::Revolute };
  for (int i = 0; i < 6; ++i)
  {
    Joint j = makeJoint("j" + std::to_string(i), types[i], i, i + 1,
      Eigen::Vector3d(0.05 * i, 0.1, 0.2 + 0.03 * i), axes[i]);
    j.origin.rotate(Eigen::AngleAxisd(0.3 * (i + 1), Eigen::Vector3d(1, 2, 3).normalized()));
    joints.push_back(j);
  }
  joints[3].mimicJoint = 1;
  joints[3].mimicMultiplier = 2.0;
  joints[3].mimicOffset = 0.1;
  return RobotModel("spatial", links, joints);
}

} // namespace

TEST(ForwardKinematics, PlanarTwoLinkArmMatchesCosSin)
{
  const RobotModel m = planarArm();
  Random rng(3);
  for (int k = 0; k < 20; ++k)
  {
    Eigen::VectorXd q(2);
    q << rng.uniform(-3, 3), rng.uniform(-3, 3);
    const auto poses = forwardKinematics(m, q);
    ASSERT_EQ(poses.size(), 4u);
    const double a = q[0], b = q[0] + q[1];
    const Eigen::Vector3d elbow(L1 * std::cos(a), L1 * std::sin(a), 0);
    const Eigen::Vector3d tip = elbow + Eigen::Vector3d(L2 * std::cos(b), L2 * std::sin(b), 0);
    EXPECT_TRUE(isApprox(poses[0].matrix(), Eigen::Matrix4d::Identity(), 1e-15));
    EXPECT_TRUE(isApprox(poses[2].translation(), elbow, 1e-12));
    EXPECT_TRUE(isApprox(poses[3].translation(), tip, 1e-12));
    Eigen::Matrix3d Rz;
    Rz << std::cos(b), -std::sin(b), 0, std::sin(b), std::cos(b), 0, 0, 0, 1;
    EXPECT_TRUE(isApprox(poses[3].linear(), Rz, 1e-12));
    EXPECT_TRUE(isApprox(linkPose(m, q, 3).matrix(), poses[3].matrix(), 1e-14));
  }
}

TEST(ForwardKinematics, BasePoseMovesTheWholeTree)
{
  const RobotModel m = planarArm();
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translate(Eigen::Vector3d(1, 2, 3));
  base.rotate(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()));
  Eigen::VectorXd q(2);
  q << 0.3, -1.1;
  const auto rel = forwardKinematics(m, q);
  const auto abs = forwardKinematics(m, q, base);
  for (std::size_t i = 0; i < rel.size(); ++i)
    EXPECT_TRUE(isApprox(abs[i].matrix(), (base * rel[i]).matrix(), 1e-12));
}

TEST(ForwardKinematics, PrismaticJointTranslatesAlongItsAxisInTheJointFrame)
{
  Joint j = makeJoint(
    "slide", JointType::Prismatic, 0, 1, Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d::UnitX());
  j.origin.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ())); // joint x = world y
  const RobotModel m("p", { makeLink("a"), makeLink("b") }, { j });
  Eigen::VectorXd q(1);
  q << 0.25;
  const Eigen::Isometry3d T = linkPose(m, q, 1);
  EXPECT_TRUE(isApprox(T.translation(), Eigen::Vector3d(0.1, 0.25, 0), 1e-12));
  EXPECT_TRUE(isApprox(
    T.linear(), Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix(), 1e-12));
}

TEST(ForwardKinematics, FixedChainComposesOrigins)
{
  Joint a = makeJoint("a", JointType::Fixed, 0, 1, Eigen::Vector3d(0, 0, 1));
  a.origin.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX())); // y -> z, z -> -y
  Joint b = makeJoint("b", JointType::Fixed, 1, 2, Eigen::Vector3d(0, 0, 0.5));
  const RobotModel m("f", { makeLink("r"), makeLink("m"), makeLink("e") }, { a, b });
  EXPECT_EQ(m.dof(), 0);
  const auto poses = forwardKinematics(m, Eigen::VectorXd());
  // b's offset (0,0,0.5) in m's frame is (0,-0.5,0) in the world.
  EXPECT_TRUE(isApprox(poses[2].translation(), Eigen::Vector3d(0, -0.5, 1), 1e-12));
}

TEST(ForwardKinematics, MimicJointFollowsItsLeader)
{
  // base -lead-> a -follow (mimic: 2 lead + 0.1)-> b -fixed-> tip, all about z, unit offsets.
  std::vector<Joint> js{ makeJoint("lead", JointType::Revolute, 0, 1, Eigen::Vector3d::Zero()),
    makeJoint("follow", JointType::Revolute, 1, 2, Eigen::Vector3d(1, 0, 0)),
    makeJoint("tipj", JointType::Fixed, 2, 3, Eigen::Vector3d(1, 0, 0)) };
  js[1].mimicJoint = 0;
  js[1].mimicMultiplier = 2.0;
  js[1].mimicOffset = 0.1;
  const RobotModel m("m", { makeLink("base"), makeLink("a"), makeLink("b"), makeLink("tip") }, js);
  Eigen::VectorXd q(2);
  q << 0.4, 0.0;
  m.applyMimic(q);
  EXPECT_NEAR(q[1], 0.9, 1e-15);
  const double a = 0.4, b = 0.4 + 0.9;
  const Eigen::Vector3d tip(std::cos(a) + std::cos(b), std::sin(a) + std::sin(b), 0);
  EXPECT_TRUE(isApprox(linkPose(m, q, 3).translation(), tip, 1e-12));
}

TEST(ForwardKinematics, RejectsWrongSizes)
{
  const RobotModel m = planarArm();
  EXPECT_THROW(forwardKinematics(m, Eigen::VectorXd::Zero(3)), InvalidArgument);
  EXPECT_THROW(linkPose(m, Eigen::VectorXd::Zero(2), 9), InvalidArgument);
  Eigen::VectorXd nan(2);
  nan << 0.0, std::nan("");
  EXPECT_THROW(forwardKinematics(m, nan), InvalidArgument);
}

TEST(Jacobian, PlanarArmMatchesAnalyticJacobian)
{
  const RobotModel m = planarArm();
  Eigen::VectorXd q(2);
  q << 0.6, -0.9;
  const Eigen::MatrixXd J = linkJacobian(m, q, 3);
  const double a = q[0], b = q[0] + q[1];
  Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(6, 2);
  expected(0, 0) = -L1 * std::sin(a) - L2 * std::sin(b);
  expected(1, 0) = L1 * std::cos(a) + L2 * std::cos(b);
  expected(0, 1) = -L2 * std::sin(b);
  expected(1, 1) = L2 * std::cos(b);
  expected(5, 0) = 1.0;
  expected(5, 1) = 1.0;
  EXPECT_TRUE(isApprox(J, expected, 1e-12));
  // The elbow link does not move with q2.
  const Eigen::MatrixXd Je = linkJacobian(m, q, 1, Eigen::Vector3d(0.2, 0, 0));
  EXPECT_TRUE(isApprox(Je.col(1), Eigen::VectorXd::Zero(6), 0.0));
}

TEST(Jacobian, MatchesCentralFiniteDifferencesWithMimicFolded)
{
  const RobotModel m = spatialChain();
  ASSERT_EQ(m.dof(), 6);
  const int mimicVar = m.joint(m.jointIndex("j3")).variable;
  const int leaderVar = m.joint(m.jointIndex("j1")).variable;
  const Eigen::Vector3d point(0.05, -0.02, 0.1);
  Random rng(11);
  for (int trial = 0; trial < 5; ++trial)
  {
    Eigen::VectorXd q(6);
    for (int v = 0; v < 6; ++v)
      q[v] = rng.uniform(-1.0, 1.0);
    m.applyMimic(q);
    const Eigen::MatrixXd J = linkJacobian(m, q, 6, point);
    const double h = 1e-6;
    for (int v : m.independentVariables())
    {
      Eigen::VectorXd qp = q, qm = q;
      qp[v] += h;
      qm[v] -= h;
      m.applyMimic(qp);
      m.applyMimic(qm);
      const Eigen::Isometry3d Tp = linkPose(m, qp, 6), Tm = linkPose(m, qm, 6);
      Eigen::Matrix<double, 6, 1> fd;
      fd.head<3>() = (Tp * point - Tm * point) / (2 * h);
      const Eigen::AngleAxisd dR(Tp.linear() * Tm.linear().transpose());
      fd.tail<3>() = dR.angle() * dR.axis() / (2 * h);
      EXPECT_TRUE(isApprox(J.col(v), fd, 1e-7)) << "variable " << v;
    }
    EXPECT_TRUE(isApprox(J.col(mimicVar), Eigen::VectorXd::Zero(6), 0.0));
    // The leader's column really carries the mimic: it differs from the leader's own motion.
    Eigen::VectorXd qp = q;
    qp[leaderVar] += 1e-6; // mimic deliberately not applied
    const Eigen::Vector3d own = (linkPose(m, qp, 6) * point - linkPose(m, q, 6) * point) / 1e-6;
    EXPECT_GT((J.col(leaderVar).head<3>() - own).norm(), 1e-3);
  }
  const MimicSource s = resolveMimic(m, mimicVar);
  EXPECT_EQ(s.leader, leaderVar);
  EXPECT_DOUBLE_EQ(s.multiplier, 2.0);
  EXPECT_DOUBLE_EQ(s.offset, 0.1);
}

TEST(Jacobian, PosesOverloadAgreesWithJointVectorOverload)
{
  const RobotModel m = spatialChain();
  Eigen::VectorXd q = Eigen::VectorXd::Constant(6, 0.3);
  m.applyMimic(q);
  EXPECT_TRUE(isApprox(linkJacobian(m, forwardKinematics(m, q), 4, Eigen::Vector3d(1, 0, 0)),
    linkJacobian(m, q, 4, Eigen::Vector3d(1, 0, 0)), 0.0));
  EXPECT_THROW(linkJacobian(m, std::vector<Eigen::Isometry3d>(2), 4), InvalidArgument);
}

TEST(ForwardKinematics, ChainKinematicsIsForwardKinematicsAlongTheChainBitForBit)
{
  // The built-in arm and hand: every link's chain, at random postures and a moved base, gives the
  // very poses of forwardKinematics (the IK relies on this to take the same steps).
  const RobotModel robot = loadUrdf(test::resources() + "/robots/graspbox_arm_hand/arm_hand.urdf");
  Random rng(5);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translate(Eigen::Vector3d(0.1, -0.2, 0.3));
  base.rotate(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
  for (int trial = 0; trial < 5; ++trial)
  {
    Eigen::VectorXd q = robot.neutral();
    for (int v = 0; v < robot.dof(); ++v)
    {
      const Joint& j = robot.joint(robot.variableJoint(v));
      q[v] = rng.uniform(j.lower, j.upper);
    }
    robot.applyMimic(q);
    const std::vector<Eigen::Isometry3d> fk = forwardKinematics(robot, q, base);
    for (int link = 0; link < static_cast<int>(robot.links().size()); ++link)
    {
      const std::vector<int> chain = chainJoints(robot, link);
      // Root first, each joint's child the next one's parent, the last one's child the link.
      ASSERT_EQ(chain.empty(), link == robot.rootLink());
      for (std::size_t i = 0; i + 1 < chain.size(); ++i)
        ASSERT_EQ(robot.joint(chain[i]).childLink, robot.joint(chain[i + 1]).parentLink);
      std::vector<Eigen::Isometry3d> poses;
      chainKinematics(robot, q, chain, poses, base);
      ASSERT_EQ(poses.size(), chain.size());
      for (std::size_t i = 0; i < chain.size(); ++i)
        EXPECT_TRUE(poses[i].matrix() == fk[robot.joint(chain[i]).childLink].matrix())
          << "link " << robot.link(link).name << " joint " << i;
    }
  }
  std::vector<Eigen::Isometry3d> poses;
  EXPECT_THROW(chainJoints(robot, -1), InvalidArgument);
  EXPECT_THROW(chainKinematics(robot, Eigen::VectorXd::Zero(2), {}, poses), InvalidArgument);
}
