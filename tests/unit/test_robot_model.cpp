// RobotModel: validation, depth-first ordering, variables, limits, mimic, chains.
#include "TestSupport.h"
#include "model/RobotModel.h"
#include "util/Error.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <memory>

using namespace graspbox;

namespace
{

Link makeLink(const std::string& name)
{
  Link l;
  l.name = name;
  return l;
}

Joint makeJoint(
  const std::string& name, JointType type, int parent, int child, double lo = -1.0, double hi = 1.0)
{
  Joint j;
  j.name = name;
  j.type = type;
  j.parentLink = parent;
  j.childLink = child;
  j.lower = lo;
  j.upper = hi;
  return j;
}

// base(0) -> a(1) -> b(2), base -> c(3); joints listed child-first to force reordering.
RobotModel branchyModel()
{
  std::vector<Link> links{ makeLink("base"), makeLink("a"), makeLink("b"), makeLink("c") };
  std::vector<Joint> joints{ makeJoint("j_ab", JointType::Revolute, 1, 2),
    makeJoint("j_base_c", JointType::Prismatic, 0, 3, 0.0, 0.2),
    makeJoint("j_base_a", JointType::Continuous, 0, 1, 0.0, 0.0) };
  return RobotModel("branchy", links, joints);
}

} // namespace

TEST(RobotModel, OrdersJointsDepthFirstAndNumbersVariables)
{
  const RobotModel m = branchyModel();
  ASSERT_EQ(m.joints().size(), 3u);
  EXPECT_EQ(m.rootLink(), 0);
  // Children of base in input order: j_base_c first, then j_base_a and its subtree.
  EXPECT_EQ(m.joint(0).name, "j_base_c");
  EXPECT_EQ(m.joint(1).name, "j_base_a");
  EXPECT_EQ(m.joint(2).name, "j_ab");
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(m.joint(i).variable, i);
  EXPECT_EQ(m.dof(), 3);
  EXPECT_EQ(m.variableJoint(2), 2);
  // Every parent joint comes before its children.
  for (const Joint& j : m.joints())
  {
    const int pj = m.link(j.parentLink).parentJoint;
    if (pj >= 0)
      EXPECT_LT(pj, m.jointIndex(j.name));
  }
  EXPECT_EQ(m.link(2).parentJoint, 2);
  EXPECT_EQ(m.link(0).childJoints, (std::vector<int>{ 0, 1 }));
  EXPECT_EQ(m.linkIndex("b"), 2);
  EXPECT_EQ(m.linkIndex("nope"), -1);
  EXPECT_EQ(m.jointIndex("j_ab"), 2);
  EXPECT_EQ(m.jointIndex("nope"), -1);
}

TEST(RobotModel, ContinuousJointsGetSamplingRangeAndAreNotClamped)
{
  const RobotModel m = branchyModel();
  const Joint& c = m.joint(m.jointIndex("j_base_a"));
  EXPECT_DOUBLE_EQ(c.lower, -M_PI);
  EXPECT_DOUBLE_EQ(c.upper, M_PI);
  Eigen::VectorXd q(3);
  q << 0.5, 10.0, -3.0; // prismatic above 0.2, continuous far out, revolute below -1
  const Eigen::VectorXd c2 = m.clamp(q);
  EXPECT_DOUBLE_EQ(c2[0], 0.2);
  EXPECT_DOUBLE_EQ(c2[1], 10.0);
  EXPECT_DOUBLE_EQ(c2[2], -1.0);
  EXPECT_FALSE(m.withinLimits(q));
  EXPECT_TRUE(m.withinLimits(c2));
  Eigen::VectorXd bad = c2;
  bad[2] = std::nan("");
  EXPECT_FALSE(m.withinLimits(bad));
  EXPECT_FALSE(m.withinLimits(Eigen::VectorXd::Zero(2)));
  EXPECT_THROW(m.clamp(Eigen::VectorXd::Zero(2)), InvalidArgument);
}

TEST(RobotModel, NeutralIsZeroClampedIntoLimits)
{
  std::vector<Link> links{ makeLink("l0"), makeLink("l1"), makeLink("l2") };
  std::vector<Joint> joints{ makeJoint("j1", JointType::Revolute, 0, 1, 0.3, 1.0),
    makeJoint("j2", JointType::Prismatic, 1, 2, -0.5, -0.1) };
  const RobotModel m("n", links, joints);
  const Eigen::VectorXd q = m.neutral();
  EXPECT_DOUBLE_EQ(q[0], 0.3);
  EXPECT_DOUBLE_EQ(q[1], -0.1);
}

TEST(RobotModel, MimicChainsFollowTheirLeader)
{
  // l0 -j0-> l1 -j1 (mimic j0: 2x+0.1)-> l2 -j2 (mimic j1: -1x+0.5)-> l3
  std::vector<Link> links{ makeLink("l0"), makeLink("l1"), makeLink("l2"), makeLink("l3") };
  std::vector<Joint> joints{ makeJoint("j0", JointType::Revolute, 0, 1, -2, 2),
    makeJoint("j1", JointType::Revolute, 1, 2, -5, 5),
    makeJoint("j2", JointType::Revolute, 2, 3, -5, 5) };
  // Listed in reverse so the mimic indices must be remapped by the reordering.
  std::vector<Joint> rev{ joints[2], joints[1], joints[0] };
  rev[0].mimicJoint = 1; // j2 mimics j1
  rev[0].mimicMultiplier = -1.0;
  rev[0].mimicOffset = 0.5;
  rev[1].mimicJoint = 2; // j1 mimics j0
  rev[1].mimicMultiplier = 2.0;
  rev[1].mimicOffset = 0.1;
  const RobotModel m("mimic", links, rev);
  ASSERT_EQ(m.joint(0).name, "j0");
  EXPECT_EQ(m.joint(1).mimicJoint, 0);
  EXPECT_EQ(m.joint(2).mimicJoint, 1);
  EXPECT_EQ(m.independentVariables(), (std::vector<int>{ 0 }));
  Eigen::VectorXd q(3);
  q << 0.7, 99.0, -99.0;
  m.applyMimic(q);
  EXPECT_NEAR(q[0], 0.7, 1e-15);
  EXPECT_NEAR(q[1], 2.0 * 0.7 + 0.1, 1e-12);
  EXPECT_NEAR(q[2], -(2.0 * 0.7 + 0.1) + 0.5, 1e-12);
  const Eigen::VectorXd n = m.neutral();
  EXPECT_NEAR(n[1], 0.1, 1e-12);
  EXPECT_NEAR(n[2], 0.4, 1e-12);
}

TEST(RobotModel, ChainToAndJointsBetween)
{
  std::vector<Link> links{ makeLink("r"), makeLink("a"), makeLink("b"), makeLink("c") };
  std::vector<Joint> joints{ makeJoint("ra", JointType::Revolute, 0, 1),
    makeJoint("ab", JointType::Fixed, 1, 2), makeJoint("bc", JointType::Prismatic, 2, 3) };
  const RobotModel m("chain", links, joints);
  EXPECT_EQ(m.chainTo(3), (std::vector<int>{ 0, 1, 2, 3 }));
  EXPECT_EQ(m.chainTo(0), (std::vector<int>{ 0 }));
  EXPECT_EQ(m.jointsBetween(0, 3), (std::vector<int>{ 0, 2 })); // the fixed joint is skipped
  EXPECT_EQ(m.jointsBetween(1, 3), (std::vector<int>{ 2 }));
  EXPECT_TRUE(m.jointsBetween(2, 2).empty());
  EXPECT_THROW(m.jointsBetween(3, 1), InvalidArgument);
  EXPECT_THROW(m.chainTo(7), InvalidArgument);
}

TEST(RobotModel, RejectsBadTrees)
{
  auto links3 = [] { return std::vector<Link>{ makeLink("a"), makeLink("b"), makeLink("c") }; };
  // Two roots.
  EXPECT_THROW(
    RobotModel("x", links3(), { makeJoint("j", JointType::Fixed, 0, 1) }), InvalidArgument);
  // Cycle b -> c -> b beside root a.
  EXPECT_THROW(
    RobotModel("x", links3(),
      { makeJoint("j1", JointType::Fixed, 1, 2), makeJoint("j2", JointType::Fixed, 2, 1) }),
    InvalidArgument);
  // Unknown link index.
  EXPECT_THROW(
    RobotModel("x", links3(),
      { makeJoint("j1", JointType::Fixed, 0, 1), makeJoint("j2", JointType::Fixed, 1, 5) }),
    InvalidArgument);
  // A link with two parents.
  EXPECT_THROW(
    RobotModel("x", links3(),
      { makeJoint("j1", JointType::Fixed, 0, 2), makeJoint("j2", JointType::Fixed, 1, 2) }),
    InvalidArgument);
  // Zero axis.
  Joint z = makeJoint("j1", JointType::Revolute, 0, 1);
  z.axis.setZero();
  EXPECT_THROW(
    RobotModel("x", links3(), { z, makeJoint("j2", JointType::Fixed, 1, 2) }), InvalidArgument);
  // lower > upper.
  EXPECT_THROW(RobotModel("x", links3(),
                 { makeJoint("j1", JointType::Revolute, 0, 1, 1.0, -1.0),
                   makeJoint("j2", JointType::Fixed, 1, 2) }),
    InvalidArgument);
  // Non-finite origin.
  Joint nf = makeJoint("j1", JointType::Fixed, 0, 1);
  nf.origin.translation().x() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(
    RobotModel("x", links3(), { nf, makeJoint("j2", JointType::Fixed, 1, 2) }), InvalidArgument);
  // Non-finite limit.
  EXPECT_THROW(RobotModel("x", links3(),
                 { makeJoint("j1", JointType::Prismatic, 0, 1, 0.0, std::nan("")),
                   makeJoint("j2", JointType::Fixed, 1, 2) }),
    InvalidArgument);
  // Duplicate link names.
  EXPECT_THROW(
    RobotModel("x", { makeLink("a"), makeLink("a") }, { makeJoint("j", JointType::Fixed, 0, 1) }),
    InvalidArgument);
}

TEST(RobotModel, RejectsMimicCycles)
{
  std::vector<Link> links{ makeLink("a"), makeLink("b"), makeLink("c") };
  Joint j1 = makeJoint("j1", JointType::Revolute, 0, 1);
  Joint j2 = makeJoint("j2", JointType::Revolute, 1, 2);
  j1.mimicJoint = 1;
  j2.mimicJoint = 0;
  try
  {
    RobotModel("x", links, { j1, j2 });
    FAIL() << "no throw";
  }
  catch (const InvalidArgument& e)
  {
    EXPECT_NE(std::string(e.what()).find("mimic cycle"), std::string::npos) << e.what();
  }
  Joint self = makeJoint("j1", JointType::Revolute, 0, 1);
  self.mimicJoint = 0;
  EXPECT_THROW(
    RobotModel("x", links, { self, makeJoint("j2", JointType::Fixed, 1, 2) }), InvalidArgument);
}

TEST(RobotModel, NormalisesAxes)
{
  Joint j = makeJoint("j", JointType::Revolute, 0, 1);
  j.axis = Eigen::Vector3d(0, 3, 4);
  const RobotModel m("x", { makeLink("a"), makeLink("b") }, { j });
  EXPECT_TRUE(test::isApprox(m.joint(0).axis, Eigen::Vector3d(0, 0.6, 0.8), 1e-15));
}

TEST(Geometry, ToMeshGivesTheShapeInTheGeometryFrame)
{
  Geometry g;
  g.kind = Geometry::Kind::Box;
  g.size = Eigen::Vector3d(0.2, 0.4, 0.6);
  g.origin.translation() = Eigen::Vector3d(5, 5, 5); // must not be applied
  const Mesh box = g.toMesh();
  ASSERT_FALSE(box.empty());
  const Eigen::AlignedBox3d b = box.bounds();
  EXPECT_TRUE(test::isApprox(b.min(), Eigen::Vector3d(-0.1, -0.2, -0.3), 1e-12));
  EXPECT_TRUE(test::isApprox(b.max(), Eigen::Vector3d(0.1, 0.2, 0.3), 1e-12));

  g.kind = Geometry::Kind::Cylinder;
  g.radius = 0.05;
  g.length = 0.3;
  const Eigen::AlignedBox3d c = g.toMesh().bounds();
  EXPECT_NEAR(c.min().z(), -0.15, 1e-12);
  EXPECT_NEAR(c.max().z(), 0.15, 1e-12);
  EXPECT_NEAR(c.max().x(), 0.05, 1e-9);

  g.kind = Geometry::Kind::Sphere;
  g.radius = 0.1;
  for (const Eigen::Vector3d& v : g.toMesh().vertices)
    EXPECT_LE(v.norm(), 0.1 + 1e-12);

  g.kind = Geometry::Kind::Mesh;
  auto mesh = std::make_shared<Mesh>(box);
  g.mesh = mesh;
  EXPECT_EQ(g.toMesh().triangleCount(), box.triangleCount());
}
