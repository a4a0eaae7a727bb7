// Soft-finger contacts (ClosureParameters::ContactModel::SoftFinger, docs/closure.md): the wrench
// cone gains +-gamma f_n of torque about the normal, in the ellipsoid test, the final test and the
// holds test alike. Checked against hand-computed generators, the rank argument, an analytic
// epsilon and a dense re-derivation of eq. (3).
#include "BoundedRequests.h"
#include "TestSupport.h"
#include "closure/ClosureTest.h"
#include "closure/EllipsoidTest.h"
#include "closure/WrenchSpace.h"
#include "planner/GraspPlanner.h"
#include "planner/Workspace.h"
#include "util/Error.h"

#include <Eigen/Dense>

#include <cmath>
#include <gtest/gtest.h>

using namespace graspbox;

namespace
{

/// Two fingertips pinching a 6 cm box across x, at its centre of mass (the origin).
std::vector<Contact> pinch()
{
  Contact a, b;
  a.position = Eigen::Vector3d(-0.03, 0.0, 0.0);
  a.normal = Eigen::Vector3d::UnitX();
  b.position = Eigen::Vector3d(0.03, 0.0, 0.0);
  b.normal = -Eigen::Vector3d::UnitX();
  return { a, b };
}

ClosureParameters params(ClosureParameters::ContactModel model, double gamma = 0.005)
{
  ClosureParameters p;
  p.contactModel = model;
  p.torsionalFriction = gamma;
  p.mass = 0.2;
  return p;
}

constexpr auto kPoint = ClosureParameters::ContactModel::Point;
constexpr auto kSoft = ClosureParameters::ContactModel::SoftFinger;

} // namespace

TEST(SoftFinger, EachContactGainsTheNormalForceWithPlusMinusGammaTorsion)
{
  Contact c;
  c.position = Eigen::Vector3d(0.0, 0.0, 0.1);
  c.normal = -Eigen::Vector3d::UnitZ();
  ClosureParameters p = params(kSoft, 0.01);
  p.k = 4;
  const WrenchMatrix W = primitiveWrenches({ c }, p, 0.1);
  ASSERT_EQ(W.cols(), 6);
  EXPECT_EQ(generatorsPerContact(p), 6);
  // By hand: f = n = (0, 0, -1); p x n = 0; torsion +-gamma n / rho = -+(0, 0, 0.1).
  Wrench plus, minus;
  plus << 0, 0, -1, 0, 0, -0.1;
  minus << 0, 0, -1, 0, 0, 0.1;
  EXPECT_TRUE(W.col(4).isApprox(plus, 1e-15)) << W.col(4).transpose();
  EXPECT_TRUE(W.col(5).isApprox(minus, 1e-15)) << W.col(5).transpose();
  // The friction-cone edges are the point model's: edge 0 is n + mu t1, t1 = x for n = -z
  // (contactFrame: the axis along which |n| is smallest, first on ties), torque (p x f) / rho.
  Wrench edge0;
  edge0 << 0.5, 0, -1, 0, 0.5 * 0.1 / 0.1, 0;
  EXPECT_TRUE(W.col(0).isApprox(edge0, 1e-12)) << W.col(0).transpose();
  p.contactModel = kPoint;
  EXPECT_EQ(primitiveWrenches({ c }, p, 0.1).cols(), 4);
}

TEST(SoftFinger, ATwoFingerPinchIsForceClosureOnlyWithTorsionalFriction)
{
  // Point contacts: nothing resists a torque about the line through the two contacts, so the
  // wrenches span 5 of 6 dimensions and no test may accept.
  const ClosureReport point = evaluateClosure(pinch(), params(kPoint));
  EXPECT_FALSE(point.forceClosure);
  EXPECT_EQ(wrenchRank(primitiveWrenches(pinch(), params(kPoint), 0.03)), 5);
  EXPECT_FALSE(point.ellipsoid.ok);
  EXPECT_NE(point.ellipsoid.reason.find("singular"), std::string::npos) << point.ellipsoid.reason;

  // Soft fingers: rank 6, force closure, and the 0.2 kg box is held (2 mu f_max = 10 N > m g).
  for (const auto test : { ClosureParameters::ForceClosureTest::ExpandingPolytope,
         ClosureParameters::ForceClosureTest::UnionHull })
  {
    ClosureParameters p = params(kSoft);
    p.forceClosureTest = test;
    const ClosureReport soft = evaluateClosure(pinch(), p);
    EXPECT_TRUE(soft.forceClosure) << soft.reason;
    EXPECT_TRUE(soft.holds) << soft.reason;
    EXPECT_TRUE(soft.closed);
  }
  EXPECT_EQ(wrenchRank(primitiveWrenches(pinch(), params(kSoft), 0.03)), 6);
}

TEST(SoftFinger, EpsilonOfThePinchIsTheTorsionAboutItsLineForASmallGamma)
{
  // The only generators with a torque about x are the torsion ones, +-gamma / rho (the friction
  // cones' torques (p x f) / rho have no x part for p on the x axis). So epsilon <= gamma / rho
  // (rho = 0.03 m, the contacts' largest distance from c), and for a small gamma the hull is
  // narrowest close to that direction: epsilon is within 0.2 % of gamma / rho (measured: 0.023 %
  // below it at gamma = 0.3 mm and 0.094 % at 0.6 mm, by both methods alike).
  for (const double gamma : { 0.0003, 0.0006 })
  {
    for (const auto test : { ClosureParameters::ForceClosureTest::ExpandingPolytope,
           ClosureParameters::ForceClosureTest::UnionHull })
    {
      ClosureParameters p = params(kSoft, gamma);
      p.forceClosureTest = test;
      const ClosureReport r = evaluateClosure(pinch(), p);
      ASSERT_TRUE(r.forceClosure) << r.reason;
      EXPECT_LE(r.epsilon, gamma / 0.03 + 1e-12) << "gamma " << gamma;
      EXPECT_GE(r.epsilon, 0.998 * gamma / 0.03) << "gamma " << gamma;
    }
  }
  // A larger gamma: still bounded by gamma / rho.
  const ClosureReport big = evaluateClosure(pinch(), params(kSoft, 0.02));
  EXPECT_LE(big.epsilon, 0.02 / 0.03 + 1e-12);
  EXPECT_GT(big.epsilon, 0.0006 / 0.03);
}

TEST(SoftFinger, TheEllipsoidTestAgreesWithADenseDerivationOfEquation3)
{
  // Three contacts so that the point model is regular too; then eq. (3) with a fourth force
  // component per contact, the torsion, written out as full matrices.
  std::vector<Contact> cs = pinch();
  Contact top;
  top.position = Eigen::Vector3d(0.0, 0.01, 0.03);
  top.normal = Eigen::Vector3d(0.0, -0.2, -1.0).normalized();
  cs.push_back(top);
  for (const auto model : { kPoint, kSoft })
  {
    const ClosureParameters p = params(model, 0.007);
    const double rho = 0.05, fm = p.f_max;
    Wrench w = holdingWrench(p);
    const EllipsoidResult r = ellipsoidTest(cs, p, w, rho);
    const int per = model == kSoft ? 4 : 3, n = static_cast<int>(cs.size());
    Eigen::MatrixXd G = Eigen::MatrixXd::Zero(6, per * n),
                    A = Eigen::MatrixXd::Zero(per * n, per * n);
    Eigen::VectorXd center = Eigen::VectorXd::Zero(per * n);
    for (int i = 0; i < n; ++i)
    {
      const Eigen::Vector3d d = cs[i].position - p.centerOfMass;
      Eigen::Matrix3d skew;
      skew << 0, -d.z(), d.y(), d.z(), 0, -d.x(), -d.y(), d.x(), 0;
      G.block(0, per * i, 3, 3).setIdentity();
      G.block(3, per * i, 3, 3) = skew / rho;
      const Eigen::Matrix3d U = contactFrame(cs[i].normal);
      const Eigen::Vector3d semi(p.mu * fm, p.mu * fm, p.alpha * fm);
      A.block(per * i, per * i, 3, 3) = U * semi.cwiseAbs2().asDiagonal() * U.transpose();
      center.segment(per * i, 3) = fm * U.col(2);
      if (per == 4)
      {
        G.block(3, per * i + 3, 3, 1) = U.col(2) / rho;
        A(per * i + 3, per * i + 3) = std::pow(p.torsionalFriction * fm, 2);
      }
    }
    const Eigen::MatrixXd M = G * A * G.transpose();
    const Eigen::VectorXd res = w - G * center;
    const double f = res.dot(M.fullPivLu().solve(res));
    EXPECT_NEAR(r.f, f, 1e-9 * std::max(1.0, std::abs(f))) << (per == 4 ? "soft" : "point");
    EXPECT_NEAR(r.value, n - f, 1e-9 * std::max(1.0, std::abs(f)));
  }
}

TEST(SoftFinger, AnInvalidGammaIsRefused)
{
  EXPECT_THROW(evaluateClosure(pinch(), params(kSoft, 0.0)), InvalidArgument);
  EXPECT_THROW(evaluateClosure(pinch(), params(kSoft, std::nan(""))), InvalidArgument);
  EXPECT_NO_THROW(evaluateClosure(pinch(), params(kPoint, 0.0))); // unused by point contacts
}

TEST(SoftFinger, TheBuiltInHandsTwoFingerPinchGraspsTheSphereWithSoftFingersOnly)
{
  // Style 213 (thumb pad against index pad) of the built-in hand, which the hand file gives
  // soft-finger contacts, on the 6 cm sphere; then the same search with point contacts.
  const Workspace ws = test::builtInSceneWith("sphere.object.yaml");
  ASSERT_EQ(
    ws.hand->contactModelOf(*ws.hand->style(213), ContactModel::Point), ContactModel::SoftFinger);
  PlanRequest req = test::testPlanRequest();
  req.search.style = 213;
  req.search.maxSamples = 100;
  const PlanResult soft = test::planGraspBounded(ws, req);
  ASSERT_TRUE(soft.search.found()) << statusName(soft.search.status);
  const Grasp& g = soft.search.grasps.front();
  EXPECT_EQ(g.contactModel, kSoft);
  ASSERT_EQ(g.contacts.size(), 2u);
  // Re-checked by qhull's union hull on the same contacts: closed with torsion, flat without.
  ClosureParameters p = req.search.closure;
  p.mass = ws.object->mass;
  p.centerOfMass = soft.search.centerOfMass;
  p.rho = soft.search.rho;
  p.forceClosureTest = ClosureParameters::ForceClosureTest::UnionHull;
  p.contactModel = kSoft;
  p.torsionalFriction = g.torsionalFriction;
  EXPECT_TRUE(evaluateClosure(g.contacts, p).closed);
  p.contactModel = kPoint;
  EXPECT_FALSE(evaluateClosure(g.contacts, p).forceClosure);

  req.search.contactModel = kPoint;
  const PlanResult point = test::planGraspBounded(ws, req);
  EXPECT_FALSE(point.search.found());
  EXPECT_GT(point.search.rejections.qhull, 0);
}
