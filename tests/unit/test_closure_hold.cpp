// The hold test: the fast exact LP against the paper's combination hull (eq. 4-5), capacities
// computed by hand, and the identity "LP set = combination hull".
#include "TestSupport.h"
#include "closure/ClosureTest.h"
#include "closure/HoldTest.h"
#include "closure/WrenchHull.h"
#include "util/Error.h"
#include "util/Random.h"

#include <Eigen/Geometry>

#include <cmath>
#include <gtest/gtest.h>
#include <iostream>

using namespace graspbox;

namespace
{
Contact contact(double x, double y, double z, double nx, double ny, double nz)
{
  return Contact{ Eigen::Vector3d(x, y, z), Eigen::Vector3d(nx, ny, nz), -1 };
}

// Four contacts on the +-x faces of a 10 cm cube, symmetric about the centre: with edges along
// +-z (k = 4 or 8) every contact can push up with mu f_max while the normal forces, and all
// torques, cancel, so the largest vertical wrench is exactly 4 mu f_max.
std::vector<Contact> sideGrasp()
{
  return { contact(0.05, 0.02, 0, -1, 0, 0), contact(0.05, -0.02, 0, -1, 0, 0),
    contact(-0.05, 0.02, 0, 1, 0, 0), contact(-0.05, -0.02, 0, 1, 0, 0) };
}

// Contacts on an ellipsoid with perturbed inward normals; spread: the directions are a regular
// triangle / tetrahedron in a random orientation plus noise (often force closure), else random.
std::vector<Contact> randomContacts(Random& rng, int n, bool spread = false)
{
  std::vector<Contact> cs;
  const Eigen::Vector3d half(0.05, 0.035, 0.03);
  Eigen::Vector3d axisA(rng.normal(), rng.normal(), rng.normal()), axisB;
  axisA.normalize();
  axisB = axisA.unitOrthogonal();
  const Eigen::Vector3d axisC = axisA.cross(axisB);
  for (int i = 0; i < n; ++i)
  {
    Eigen::Vector3d d(rng.normal(), rng.normal(), rng.normal());
    if (spread)
    {
      const double th = 2 * M_PI * i / 3;
      d = n == 4 ? (i == 3 ? Eigen::Vector3d(axisA)
                           : std::cos(th) * axisB + std::sin(th) * axisC - axisA / 3)
                 : Eigen::Vector3d(std::cos(th) * axisB + std::sin(th) * axisC);
      d += 0.3 * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
    }
    d.normalize();
    Contact c;
    c.position = half.cwiseProduct(d);
    c.normal = -d.cwiseQuotient(half).normalized() +
      0.25 * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
    cs.push_back(c);
  }
  return cs;
}

// Distance of t (units of f_max) inside the hull; < 0 outside.
double margin(const WrenchHullFacets& h, const Wrench& t)
{
  return (-(h.normals.transpose() * t + h.offsets)).minCoeff();
}

// The largest s with s d in the hull (0 inside it): min over facets facing d of -offset / (n.d).
double rayExit(const WrenchHullFacets& h, const Wrench& d)
{
  double s = 1e300;
  for (Eigen::Index f = 0; f < h.offsets.size(); ++f)
  {
    const double nd = h.normals.col(f).dot(d);
    if (nd > 1e-12)
      s = std::min(s, -h.offsets[f] / nd);
  }
  return s;
}
} // namespace

TEST(HoldTest, SideGraspCarriesExactlyFourMuFmax)
{
  for (int k : { 4, 8 })
  {
    ClosureParameters p;
    p.k = k;
    p.mu = 0.5;
    p.f_max = 10.0;
    const auto cs = sideGrasp();
    const WrenchMatrix W = primitiveWrenches(cs, p, effectiveRho(cs, p));
    const double s = maxWrenchAlong(W, k, p.f_max, Wrench::Unit(2));
    EXPECT_NEAR(s, 4 * 0.5 * 10.0, 1e-9) << "k " << k;
    const double mCrit = 20.0 / 9.81;
    p.mass = 0.98 * mCrit;
    const ClosureReport light = evaluateClosure(cs, p);
    EXPECT_TRUE(light.forceClosure) << light.reason;
    EXPECT_TRUE(light.holds) << light.reason;
    EXPECT_TRUE(light.closed);
    p.mass = 1.02 * mCrit;
    const ClosureReport heavy = evaluateClosure(cs, p);
    EXPECT_TRUE(heavy.forceClosure);
    EXPECT_FALSE(heavy.holds);
    EXPECT_FALSE(heavy.closed);
    EXPECT_NE(heavy.reason.find("does not hold"), std::string::npos) << heavy.reason;
    // On the boundary: the wrench set is closed but the target is not interior.
    const HoldResult edge = holdTestFast(W, k, p.f_max, 20.0 * Wrench::Unit(2));
    EXPECT_FALSE(edge.holds);
    EXPECT_NEAR(edge.margin, 0.0, 1e-12);
  }
}

TEST(HoldTest, CombinationHullOfThePaperAgreesOnTheSideGraspWithEightEdges)
{
  // The paper's size: 4 contacts, k = 8, (k+1)^4 = 6,561 points (slow: one hull, many targets).
  ClosureParameters p;
  const auto cs = sideGrasp();
  const WrenchMatrix W = primitiveWrenches(cs, p, effectiveRho(cs, p));
  const WrenchMatrix points = combinationWrenches(W, 8, 10000);
  ASSERT_EQ(points.cols(), 6561);
  const WrenchHullFacets hull = computeWrenchHull(points);
  ASSERT_TRUE(hull.ok) << hull.reason;
  EXPECT_NEAR(rayExit(hull, Wrench::Unit(2)) * p.f_max, 20.0, 1e-9);
  Random rng(8);
  for (double m : { 0.0, 0.5, 1.0, 2.0, 20.0 / 9.81 * 0.999, 20.0 / 9.81 * 1.001, 3.0 })
  {
    for (int g = 0; g < 3; ++g)
    {
      p.mass = m;
      p.gravity = g == 0
        ? Eigen::Vector3d(0, 0, -9.81)
        : 9.81 * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized();
      const Wrench w = holdingWrench(p);
      const HoldResult fast = holdTestFast(W, 8, p.f_max, w);
      EXPECT_EQ(fast.holds, margin(hull, w / p.f_max) > 1e-9) << "mass " << m << " g " << g;
    }
  }
}

TEST(HoldTest, LpSetIsTheCombinationHull)
{
  // (1) Every combination point lies in the LP's set; (2) every image of lambda_ij >= 0 with
  // sum_j lambda_ij <= 1 lies in the combination hull; (3) along random directions both sets end
  // at the same distance.
  Random rng(17);
  for (int trial = 0; trial < 6; ++trial)
  {
    const int n = 3, k = 4;
    ClosureParameters p;
    p.k = k;
    p.mu = rng.uniform(0.3, 0.9);
    const auto cs = randomContacts(rng, n);
    const WrenchMatrix W = primitiveWrenches(cs, p, effectiveRho(cs, p));
    if (wrenchRank(W) < 6)
      continue;
    const WrenchMatrix pts = combinationWrenches(W, k, 10000);
    const WrenchHullFacets hull = computeWrenchHull(pts);
    ASSERT_TRUE(hull.ok) << hull.reason;
    for (Eigen::Index j = 0; j < pts.cols(); j += 7)
      EXPECT_TRUE(holdTestFast(W, k, p.f_max, p.f_max * pts.col(j)).inSet);
    for (int s = 0; s < 200; ++s)
    {
      Wrench w = Wrench::Zero();
      for (int i = 0; i < n; ++i)
      {
        Eigen::VectorXd lambda(k + 1);
        for (int j = 0; j <= k; ++j)
          lambda[j] = -std::log(1 - rng.uniform());
        lambda /= lambda.sum(); // uniform on the simplex; entry k is the slack
        for (int j = 0; j < k; ++j)
          w += lambda[j] * W.col(i * k + j);
      }
      EXPECT_GE(margin(hull, w), -1e-9);
    }
    for (int s = 0; s < 20; ++s)
    {
      Wrench d;
      for (int a = 0; a < 6; ++a)
        d[a] = rng.normal();
      d.normalize();
      EXPECT_NEAR(maxWrenchAlong(W, k, 1.0, d), rayExit(hull, d), 1e-7 * (1 + rayExit(hull, d)));
    }
  }
}

TEST(HoldTest, FastTestAgreesWithTheCombinationHullOnRandomAndBorderlineCases)
{
  Random rng(2008);
  int cases = 0, holds = 0, fails = 0, borderline = 0, capacityChecks = 0;
  for (int trial = 0; trial < 70; ++trial)
  {
    const int n = trial % 4 == 3 ? 4 : 3;
    ClosureParameters p;
    p.k = n == 4 ? 3 : 3 + static_cast<int>(rng.index(3));
    p.mu = rng.uniform(0.2, 1.0);
    p.f_max = rng.uniform(3.0, 15.0);
    p.centerOfMass = 0.005 * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
    p.gravity = trial % 3 == 0
      ? 9.81 * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized()
      : Eigen::Vector3d(0, 0, -9.81);
    const auto cs = randomContacts(rng, n, trial % 2 == 0);
    const double rho = effectiveRho(cs, p);
    const WrenchMatrix W = primitiveWrenches(cs, p, rho);
    const WrenchMatrix pts = combinationWrenches(W, p.k, 10000);
    const WrenchHullFacets hull = computeWrenchHull(pts);
    ASSERT_TRUE(hull.ok) << hull.reason;
    const bool fc = unionHullTest(W).forceClosure;
    p.mass = 1.0;
    const Wrench dir = holdingWrench(p).normalized();
    const double sCrit = maxWrenchAlong(W, p.k, p.f_max, dir); // N
    if (fc)
    {
      // The origin is interior, so the ray from it leaves the hull at its capacity.
      EXPECT_NEAR(sCrit / p.f_max, rayExit(hull, dir), 1e-7 * (1 + sCrit / p.f_max));
      ++capacityChecks;
    }
    std::vector<double> masses = { 0.0, 0.3, 5.0 };
    if (sCrit > 0)
      for (double f : { 0.5, 0.99, 0.9999, 1.0001, 1.01, 2.0 })
        masses.push_back(f * sCrit / 9.81);
    for (double m : masses)
    {
      p.mass = m;
      const Wrench w = holdingWrench(p);
      const HoldResult fast = holdTestFast(W, p.k, p.f_max, w);
      const double hm = margin(hull, w / p.f_max);
      const bool slow = hm > 1e-9;
      EXPECT_EQ(fast.holds, slow) << "trial " << trial << " mass " << m << " hull margin " << hm
                                  << " lp margin " << fast.margin;
      if (m == 0.0)
        EXPECT_EQ(fast.holds, fc) << "trial " << trial;
      if (fc && m < 0.999 * sCrit / 9.81)
        EXPECT_TRUE(fast.holds);
      if (m > 1.00005 * sCrit / 9.81)
        EXPECT_FALSE(fast.holds);
      ++cases;
      (slow ? holds : fails)++;
      if (std::abs(hm) < 1e-3)
        ++borderline;
    }
  }
  std::cout << cases << " cases: " << holds << " hold, " << fails << " do not, " << borderline
            << " within 1e-3 of the boundary; " << capacityChecks << " force closure\n";
  EXPECT_GE(cases, 200);
  EXPECT_GE(holds, 40);
  EXPECT_GE(fails, 40);
  EXPECT_GE(borderline, 40);
  EXPECT_GE(capacityChecks, 10);
}

TEST(HoldTest, CombinationHullModeGivesTheSameReportVerdicts)
{
  Random rng(99);
  for (int trial = 0; trial < 6; ++trial)
  {
    ClosureParameters p;
    p.k = 4;
    p.mass = rng.uniform(0.0, 2.0);
    const auto cs = randomContacts(rng, 3);
    const ClosureReport fast = evaluateClosure(cs, p);
    p.finalTest = ClosureParameters::FinalTest::CombinationHull;
    const ClosureReport slow = evaluateClosure(cs, p);
    EXPECT_EQ(fast.holds, slow.holds) << fast.reason << " | " << slow.reason;
    EXPECT_EQ(fast.forceClosure, slow.forceClosure);
    EXPECT_EQ(fast.closed, slow.closed);
    EXPECT_GT(slow.combinationHullFacets, 0);
    EXPECT_EQ(slow.finalTest, ClosureParameters::FinalTest::CombinationHull);
  }
  // Above the point cap the combination hull is refused with a reason.
  ClosureParameters p;
  p.finalTest = ClosureParameters::FinalTest::CombinationHull;
  p.maxCombinationPoints = 100;
  const ClosureReport r = evaluateClosure(sideGrasp(), p);
  EXPECT_FALSE(r.holds);
  EXPECT_NE(r.reason.find("not evaluated"), std::string::npos) << r.reason;
}

TEST(HoldTest, ObjectRestingOnContactsFromBelowHoldsWithoutForceClosure)
{
  // Four fingertips under the object pushing up: they cannot pull it down (no force closure) but
  // they can carry its weight and resist small disturbances around it.
  const std::vector<Contact> cs = { contact(0.03, 0.03, -0.05, 0, 0, 1),
    contact(-0.03, 0.03, -0.05, 0, 0, 1), contact(-0.03, -0.03, -0.05, 0, 0, 1),
    contact(0.03, -0.03, -0.05, 0, 0, 1) };
  ClosureParameters p;
  const ClosureReport up = evaluateClosure(cs, p);
  EXPECT_FALSE(up.forceClosure);
  EXPECT_TRUE(up.holds) << up.reason;
  EXPECT_FALSE(up.closed);
  // Gravity upwards (the fingers would have to pull): no.
  p.gravity = Eigen::Vector3d(0, 0, 9.81);
  const ClosureReport down = evaluateClosure(cs, p);
  EXPECT_FALSE(down.holds);
  // The same verdicts from the combination hull (k = 4 keeps it small).
  for (double gz : { -9.81, 9.81 })
  {
    p.k = 4;
    p.gravity = Eigen::Vector3d(0, 0, gz);
    p.finalTest = ClosureParameters::FinalTest::CombinationHull;
    const ClosureReport slow = evaluateClosure(cs, p);
    p.finalTest = ClosureParameters::FinalTest::FastExact;
    EXPECT_EQ(slow.holds, evaluateClosure(cs, p).holds) << slow.reason;
    EXPECT_EQ(slow.holds, gz < 0);
  }
}

TEST(HoldTest, FlatWrenchSetHasNoInterior)
{
  // Two opposite contacts: the wrenches span 5 dimensions, nothing is strictly inside.
  const std::vector<Contact> cs = { contact(0.05, 0, 0, -1, 0, 0), contact(-0.05, 0, 0, 1, 0, 0) };
  ClosureParameters p;
  p.k = 4;
  const WrenchMatrix W = primitiveWrenches(cs, p, 0.05);
  const HoldResult r = holdTestFast(W, 4, p.f_max, holdingWrench(p));
  EXPECT_FALSE(r.holds);
  EXPECT_EQ(r.rank, 5);
  EXPECT_NE(r.reason.find("flat"), std::string::npos) << r.reason;
  const CombinationHullResult c = combinationHullTest(W, 4, p.f_max, holdingWrench(p), 10000);
  EXPECT_FALSE(c.holds);
  EXPECT_THROW(holdTestFast(W, 3, p.f_max, holdingWrench(p)), InvalidArgument);
  EXPECT_THROW(holdTestFast(W, 4, 0.0, holdingWrench(p)), InvalidArgument);
}
