// Force closure and the Ferrari-Canny epsilon from the qhull hull of the primitive wrenches,
// checked against hand-made grasps, an LP (no qhull) and a brute-force facet enumeration.
#include "TestSupport.h"
#include "closure/ClosureTest.h"
#include "closure/SimplexSolver.h"
#include "closure/WrenchHull.h"
#include "util/Random.h"

#include <Eigen/Dense>

#include <cmath>
#include <gtest/gtest.h>

using namespace graspbox;

namespace
{
Contact contact(double x, double y, double z, double nx, double ny, double nz)
{
  return Contact{ Eigen::Vector3d(x, y, z), Eigen::Vector3d(nx, ny, nz), -1 };
}

// Origin strictly inside conv{columns}, decided by an LP instead of a hull: maximise t subject to
// sum_j mu_j w_j = 0, sum_j mu_j = 1, mu_j >= t (t > 0 and rank 6 <=> interior).
bool originInsideByLp(const WrenchMatrix& W)
{
  const Eigen::Index m = W.cols();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(7, m + 1);
  A.topLeftCorner(6, m) = W;
  A.block(0, m, 6, 1) = W.rowwise().sum();
  A.block(6, 0, 1, m).setOnes();
  A(6, m) = static_cast<double>(m);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(7), c = Eigen::VectorXd::Zero(m + 1);
  b[6] = 1;
  c[m] = 1;
  const SimplexResult r = solveLinearProgram(A, b, c);
  return r.status == SimplexResult::Status::Optimal && r.objective > 1e-9 && wrenchRank(W) == 6;
}

// Epsilon by brute force: every 6-subset spans a hyperplane u.x = 1 (the origin is inside, so no
// facet passes through it); the supporting ones are the facets, at distance 1/|u|.
double bruteForceEpsilon(const WrenchMatrix& W)
{
  const int m = static_cast<int>(W.cols());
  double best = 1e300;
  std::vector<int> idx = { 0, 1, 2, 3, 4, 5 };
  for (;;)
  {
    Eigen::Matrix<double, 6, 6> X;
    for (int a = 0; a < 6; ++a)
      X.col(a) = W.col(idx[static_cast<std::size_t>(a)]);
    Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(X.transpose());
    if (lu.rank() == 6)
    {
      const Wrench u = lu.solve(Wrench::Ones());
      if ((W.transpose() * u).maxCoeff() <= 1 + 1e-9)
        best = std::min(best, 1 / u.norm());
    }
    int a = 5;
    while (a >= 0 && idx[static_cast<std::size_t>(a)] == m - 6 + a)
      --a;
    if (a < 0)
      break;
    ++idx[static_cast<std::size_t>(a)];
    for (int b = a + 1; b < 6; ++b)
      idx[static_cast<std::size_t>(b)] = idx[static_cast<std::size_t>(b - 1)] + 1;
  }
  return best;
}

std::vector<Contact> randomContacts(Random& rng, int n, double tilt)
{
  std::vector<Contact> cs;
  for (int i = 0; i < n; ++i)
  {
    Eigen::Vector3d d(rng.normal(), rng.normal(), rng.normal());
    d.normalize();
    Contact c;
    c.position = Eigen::Vector3d(0.05, 0.04, 0.03).cwiseProduct(d);
    c.normal = -d.cwiseQuotient(Eigen::Vector3d(0.05, 0.04, 0.03)).normalized() +
      tilt * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
    cs.push_back(c);
  }
  return cs;
}

UnionHullResult unionOf(const std::vector<Contact>& cs, const ClosureParameters& p)
{
  return unionHullTest(primitiveWrenches(cs, p, effectiveRho(cs, p)));
}
} // namespace

TEST(UnionHull, TwoOppositeContactsCannotResistTorqueAboutTheirLine)
{
  const std::vector<Contact> cs = { contact(0.05, 0, 0, -1, 0, 0), contact(-0.05, 0, 0, 1, 0, 0) };
  ClosureParameters p;
  p.mu = 1.0;
  const UnionHullResult r = unionOf(cs, p);
  EXPECT_FALSE(r.forceClosure);
  EXPECT_EQ(r.epsilon, 0.0);
  EXPECT_NE(r.reason.find("span only 5"), std::string::npos) << r.reason;
  const ClosureReport rep = evaluateClosure(cs, p);
  EXPECT_FALSE(rep.forceClosure);
  EXPECT_FALSE(rep.holds);
  EXPECT_FALSE(rep.closed);
}

TEST(UnionHull, CubeGraspedByThreeOrFourContactsIsForceClosure)
{
  ClosureParameters p;
  const std::vector<Contact> three = { contact(0.05, 0, 0, -1, 0, 0),
    contact(-0.05, 0.02, 0, 1, 0, 0), contact(-0.05, -0.02, 0, 1, 0, 0) };
  const std::vector<Contact> four = { contact(0.05, 0, 0.02, -1, 0, 0),
    contact(-0.05, 0, 0.02, 1, 0, 0), contact(0, 0.05, -0.02, 0, -1, 0),
    contact(0, -0.05, -0.02, 0, 1, 0) };
  for (const auto& cs : { three, four })
  {
    const UnionHullResult r = unionOf(cs, p);
    EXPECT_TRUE(r.forceClosure) << r.reason;
    EXPECT_GT(r.epsilon, 0.0);
    EXPECT_GT(r.facets, 0);
    EXPECT_TRUE(r.reason.empty());
    EXPECT_TRUE(originInsideByLp(primitiveWrenches(cs, p, effectiveRho(cs, p))));
  }
}

TEST(UnionHull, ContactsOnOneFacePushingTheSameWayAreNotClosed)
{
  const std::vector<Contact> cs = { contact(0.03, 0.03, -0.05, 0, 0, 1),
    contact(-0.03, 0.03, -0.05, 0, 0, 1), contact(-0.03, -0.03, -0.05, 0, 0, 1),
    contact(0.03, -0.03, -0.05, 0, 0, 1) };
  const UnionHullResult r = unionOf(cs, ClosureParameters());
  EXPECT_FALSE(r.forceClosure);
  EXPECT_EQ(r.epsilon, 0.0);
  EXPECT_NE(r.reason.find("misses the origin"), std::string::npos) << r.reason;
  // Tilting the normals apart does not help: every force still has a positive z component.
  std::vector<Contact> tilted = cs;
  for (auto& c : tilted)
    c.normal += Eigen::Vector3d(c.position.x(), c.position.y(), 0) * -5;
  const UnionHullResult t = unionOf(tilted, ClosureParameters());
  EXPECT_FALSE(t.forceClosure);
  EXPECT_NE(t.reason.find("not strictly inside"), std::string::npos) << t.reason;
  EXPECT_FALSE(originInsideByLp(primitiveWrenches(tilted, ClosureParameters(), 0.06)));
}

TEST(UnionHull, EpsilonMatchesBruteForceFacetEnumeration)
{
  Random rng(31);
  int closed = 0;
  for (int trial = 0; trial < 40 && closed < 12; ++trial)
  {
    const int n = 3 + static_cast<int>(rng.index(2));
    ClosureParameters p;
    p.k = n == 3 ? 4 + static_cast<int>(rng.index(2)) : 3 + static_cast<int>(rng.index(2));
    p.mu = rng.uniform(0.4, 1.0);
    const auto cs = randomContacts(rng, n, 0.2);
    const WrenchMatrix W = primitiveWrenches(cs, p, effectiveRho(cs, p));
    const UnionHullResult r = unionHullTest(W);
    EXPECT_EQ(r.forceClosure, originInsideByLp(W)) << "trial " << trial;
    if (!r.forceClosure)
      continue;
    ++closed;
    EXPECT_NEAR(r.epsilon, bruteForceEpsilon(W), 1e-9) << "trial " << trial;
  }
  EXPECT_GE(closed, 5);
}

TEST(UnionHull, EpsilonIsTheMinimumOfTheSupportFunction)
{
  // k = 8, 4 contacts (too many points to enumerate facets): the ball of radius epsilon lies
  // inside, so the support function h(u) = max_j u.w_j >= epsilon for every unit u, and the minimum
  // over many random directions (then refined by random local search) comes down close to epsilon.
  ClosureParameters p;
  const std::vector<Contact> cs = { contact(0.05, 0, 0.02, -1, 0, 0),
    contact(-0.05, 0, 0.02, 1, 0, 0), contact(0, 0.05, -0.02, 0, -1, 0),
    contact(0, -0.05, -0.02, 0, 1, 0) };
  const WrenchMatrix W = primitiveWrenches(cs, p, effectiveRho(cs, p));
  const UnionHullResult r = unionHullTest(W);
  ASSERT_TRUE(r.forceClosure);
  Random rng(3);
  auto h = [&](const Wrench& u) { return (W.transpose() * u.normalized()).maxCoeff(); };
  double best = 1e300;
  Wrench bestU = Wrench::Zero();
  for (int i = 0; i < 20000; ++i)
  {
    Wrench u;
    for (int a = 0; a < 6; ++a)
      u[a] = rng.normal();
    const double v = h(u);
    EXPECT_GE(v, r.epsilon - 1e-12);
    if (v < best)
    {
      best = v;
      bestU = u.normalized();
    }
  }
  for (double step = 0.1; step > 1e-7; step *= 0.7)
    for (int i = 0; i < 200; ++i)
    {
      Wrench u = bestU;
      for (int a = 0; a < 6; ++a)
        u[a] += step * rng.normal();
      const double v = h(u);
      EXPECT_GE(v, r.epsilon - 1e-12);
      if (v < best)
      {
        best = v;
        bestU = u.normalized();
      }
    }
  EXPECT_NEAR(best, r.epsilon, 0.02 * r.epsilon);
  // Every facet qhull reports supports the point set: h(normal_f) = -offset_f.
  const WrenchHullFacets hull = computeWrenchHull(W);
  ASSERT_TRUE(hull.ok);
  for (Eigen::Index f = 0; f < hull.offsets.size(); ++f)
    EXPECT_NEAR((W.transpose() * hull.normals.col(f)).maxCoeff(), -hull.offsets[f], 1e-9);
}

TEST(WrenchHull, QhullPrecisionErrorsAreAReasonNotAnAbortAndPrintNothing)
{
  // Points in a 5-D subspace (last coordinate 0): qhull's "initial simplex is flat".
  Random rng(1);
  WrenchMatrix flat(6, 20);
  for (int j = 0; j < 20; ++j)
  {
    for (int a = 0; a < 5; ++a)
      flat(a, j) = rng.normal();
    flat(5, j) = 0.0;
  }
  testing::internal::CaptureStderr();
  testing::internal::CaptureStdout();
  const WrenchHullFacets h = computeWrenchHull(flat);
  const std::string err = testing::internal::GetCapturedStderr();
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_FALSE(h.ok);
  EXPECT_NE(h.reason.find("qhull"), std::string::npos) << h.reason;
  EXPECT_EQ(h.reason.find('\n'), std::string::npos);
  EXPECT_TRUE(err.empty()) << err;
  EXPECT_TRUE(out.empty()) << out;
  // Too few points, duplicated points, non-finite points: reasons too.
  EXPECT_FALSE(computeWrenchHull(flat.leftCols(5)).ok);
  WrenchMatrix same(6, 10);
  same.colwise() = Wrench::Ones();
  EXPECT_FALSE(computeWrenchHull(same).ok);
  WrenchMatrix bad = flat;
  bad(5, 3) = NAN;
  EXPECT_FALSE(computeWrenchHull(bad).ok);
  // And a good hull afterwards still works (no state left behind): the unit cross-polytope
  // conv{+-e_a} has 64 facets at distance 1/sqrt(6).
  WrenchMatrix cross(6, 12);
  cross << Eigen::Matrix<double, 6, 6>::Identity(), -Eigen::Matrix<double, 6, 6>::Identity();
  const WrenchHullFacets c = computeWrenchHull(cross);
  ASSERT_TRUE(c.ok) << c.reason;
  EXPECT_EQ(c.offsets.size(), 64);
  EXPECT_NEAR((-c.offsets).minCoeff(), 1 / std::sqrt(6.0), 1e-12);
  EXPECT_NEAR((-c.offsets).maxCoeff(), 1 / std::sqrt(6.0), 1e-12);
  const UnionHullResult u = unionHullTest(cross);
  EXPECT_TRUE(u.forceClosure);
  EXPECT_NEAR(u.epsilon, 1 / std::sqrt(6.0), 1e-12);
}
