// Wrench conventions (contact frame, primitive wrenches, holding wrench, rho rule), input
// validation and the small simplex solver the fast hold test is built on.
#include "TestSupport.h"
#include "closure/ClosureTest.h"
#include "closure/SimplexSolver.h"
#include "closure/WrenchSpace.h"
#include "util/Error.h"
#include "util/Random.h"

#include <Eigen/Dense>

#include <cmath>
#include <gtest/gtest.h>

using namespace graspbox;
using graspbox::test::isApprox;

TEST(ContactFrame, IsARotationWithNormalAsThirdColumn)
{
  Random rng(7);
  std::vector<Eigen::Vector3d> normals = { Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY(),
    Eigen::Vector3d::UnitZ(), Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(0, 3, -4) };
  for (int i = 0; i < 200; ++i)
    normals.emplace_back(rng.normal(), rng.normal(), rng.normal());
  for (const auto& raw : normals)
  {
    const Eigen::Matrix3d U = contactFrame(raw);
    EXPECT_TRUE(isApprox(U.transpose() * U, Eigen::Matrix3d::Identity(), 1e-12));
    EXPECT_NEAR(U.determinant(), 1.0, 1e-12);
    EXPECT_TRUE(isApprox(U.col(2), raw.normalized(), 1e-12));
    EXPECT_TRUE(isApprox(contactFrame(raw), U, 0.0)) << "not deterministic";
  }
}

TEST(ContactFrame, FollowsTheDocumentedAxisRule)
{
  // n = z: the smallest component is x (first on ties), so t1 = x and t2 = z x x = y.
  const Eigen::Matrix3d U = contactFrame(Eigen::Vector3d(0, 0, 2));
  EXPECT_TRUE(isApprox(U.col(0), Eigen::Vector3d(1, 0, 0), 1e-15));
  EXPECT_TRUE(isApprox(U.col(1), Eigen::Vector3d(0, 1, 0), 1e-15));
  // n = (0.6, 0.8, 0)/1: smallest |component| is z, t1 = z, t2 = n x z = (0.8, -0.6, 0).
  const Eigen::Matrix3d V = contactFrame(Eigen::Vector3d(0.6, 0.8, 0.0));
  EXPECT_TRUE(isApprox(V.col(0), Eigen::Vector3d(0, 0, 1), 1e-15));
  EXPECT_TRUE(isApprox(V.col(1), Eigen::Vector3d(0.8, -0.6, 0), 1e-15));
}

TEST(ContactFrame, RejectsZeroAndNonFiniteNormals)
{
  EXPECT_THROW(contactFrame(Eigen::Vector3d::Zero()), InvalidArgument);
  EXPECT_THROW(contactFrame(Eigen::Vector3d(NAN, 0, 1)), InvalidArgument);
  EXPECT_THROW(contactFrame(Eigen::Vector3d(INFINITY, 0, 1)), InvalidArgument);
}

TEST(PrimitiveWrenches, MatchTheFormulaByHand)
{
  // One contact at p = (0.1, 0, 0), c = 0, inward normal -x, mu = 0.5, k = 4, rho = 0.2.
  // Frame of n = (-1,0,0): smallest |component| is y -> t1 = y, t2 = n x y = (-x) x y = -z.
  Contact c;
  c.position = Eigen::Vector3d(0.1, 0, 0);
  c.normal = Eigen::Vector3d(-1, 0, 0);
  ClosureParameters p;
  p.mu = 0.5;
  p.k = 4;
  const WrenchMatrix W = primitiveWrenches({ c }, p, 0.2);
  ASSERT_EQ(W.cols(), 4);
  // j = 0: f = n + 0.5 t1 = (-1, 0.5, 0); p x f = (0.1,0,0) x (-1,0.5,0) = (0, 0, 0.05); /0.2.
  Wrench w0;
  w0 << -1, 0.5, 0, 0, 0, 0.25;
  // j = 1: f = n + 0.5 t2 = (-1, 0, -0.5); p x f = (0, 0.05, 0); /0.2 -> (0, 0.25, 0).
  Wrench w1;
  w1 << -1, 0, -0.5, 0, 0.25, 0;
  // j = 2: f = (-1, -0.5, 0) -> torque (0, 0, -0.25); j = 3: f = (-1, 0, 0.5) -> (0, -0.25, 0).
  Wrench w2;
  w2 << -1, -0.5, 0, 0, 0, -0.25;
  Wrench w3;
  w3 << -1, 0, 0.5, 0, -0.25, 0;
  EXPECT_TRUE(isApprox(W.col(0), w0, 1e-12));
  EXPECT_TRUE(isApprox(W.col(1), w1, 1e-12));
  EXPECT_TRUE(isApprox(W.col(2), w2, 1e-12));
  EXPECT_TRUE(isApprox(W.col(3), w3, 1e-12));
}

TEST(PrimitiveWrenches, UseTheCentreOfMassAndContactMajorOrder)
{
  Contact a, b;
  a.position = Eigen::Vector3d(1, 2, 3);
  a.normal = Eigen::Vector3d(0, 0, -1);
  b.position = Eigen::Vector3d(-1, 0, 2);
  b.normal = Eigen::Vector3d(0, 1, 0);
  ClosureParameters p;
  p.k = 5;
  p.mu = 0.3;
  p.centerOfMass = Eigen::Vector3d(0.5, 0.5, 0.5);
  const WrenchMatrix W = primitiveWrenches({ a, b }, p, 2.0);
  ASSERT_EQ(W.cols(), 10);
  const Eigen::Matrix3d U = contactFrame(b.normal);
  const double th = 2 * M_PI * 3 / 5;
  const Eigen::Vector3d f = U.col(2) + 0.3 * (std::cos(th) * U.col(0) + std::sin(th) * U.col(1));
  Wrench expect;
  expect << f, (b.position - p.centerOfMass).cross(f) / 2.0;
  EXPECT_TRUE(isApprox(W.col(5 + 3), expect, 1e-12));
  // Every primitive has unit normal component and tangential length mu.
  for (int j = 0; j < 10; ++j)
  {
    const Eigen::Vector3d n = (j < 5 ? a.normal : b.normal).normalized();
    const Eigen::Vector3d fj = W.col(j).head<3>();
    EXPECT_NEAR(fj.dot(n), 1.0, 1e-12);
    EXPECT_NEAR((fj - n).norm(), 0.3, 1e-12);
  }
}

TEST(HoldingWrench, CancelsGravity)
{
  ClosureParameters p;
  p.mass = 0.5;
  p.gravity = Eigen::Vector3d(0, 0, -9.81);
  Wrench expect;
  expect << 0, 0, 0.5 * 9.81, 0, 0, 0;
  EXPECT_TRUE(isApprox(holdingWrench(p), expect, 1e-12));
  p.gravity = Eigen::Vector3d(9.81, 0, 0);
  expect << -0.5 * 9.81, 0, 0, 0, 0, 0;
  EXPECT_TRUE(isApprox(holdingWrench(p), expect, 1e-12));
}

TEST(Rho, DefaultsToTheFarthestContactFromTheCentreOfMass)
{
  Contact a, b;
  a.position = Eigen::Vector3d(0.1, 0, 0);
  b.position = Eigen::Vector3d(0, 0.3, 0.4);
  ClosureParameters p;
  EXPECT_DOUBLE_EQ(effectiveRho({ a, b }, p), 0.5);
  p.centerOfMass = Eigen::Vector3d(0, 0.3, 0.4);
  EXPECT_NEAR(effectiveRho({ a, b }, p), std::sqrt(0.01 + 0.09 + 0.16), 1e-15);
  p.rho = 0.25;
  EXPECT_DOUBLE_EQ(effectiveRho({ a, b }, p), 0.25);
}

TEST(ClosureInput, RejectsBadParametersAndContacts)
{
  Contact a, b;
  a.position = Eigen::Vector3d(0.05, 0, 0);
  a.normal = -Eigen::Vector3d::UnitX();
  b.position = Eigen::Vector3d(-0.05, 0, 0);
  b.normal = Eigen::Vector3d::UnitX();
  const std::vector<Contact> ok = { a, b };
  const ClosureParameters good;
  EXPECT_NO_THROW(validateClosureInput(ok, good));
  auto expectBad = [&](auto mutate)
  {
    ClosureParameters p = good;
    std::vector<Contact> cs = ok;
    mutate(p, cs);
    EXPECT_THROW(validateClosureInput(cs, p), InvalidArgument);
    EXPECT_THROW(evaluateClosure(cs, p), InvalidArgument);
  };
  expectBad([](ClosureParameters& p, auto&) { p.mu = 0; });
  expectBad([](ClosureParameters& p, auto&) { p.mu = -0.1; });
  expectBad([](ClosureParameters& p, auto&) { p.k = 2; });
  expectBad([](ClosureParameters& p, auto&) { p.f_max = 0; });
  expectBad([](ClosureParameters& p, auto&) { p.f_max = NAN; });
  expectBad([](ClosureParameters& p, auto&) { p.alpha = 0; });
  expectBad([](ClosureParameters& p, auto&) { p.rho = -1; });
  expectBad([](ClosureParameters& p, auto&) { p.mass = -1; });
  expectBad([](ClosureParameters& p, auto&) { p.gravity.x() = INFINITY; });
  expectBad([](ClosureParameters& p, auto&) { p.delta_f = NAN; });
  expectBad([](ClosureParameters&, std::vector<Contact>& cs) { cs[0].normal.setZero(); });
  expectBad([](ClosureParameters&, std::vector<Contact>& cs) { cs[1].position.y() = NAN; });
}

TEST(ClosureInput, FewerThanTwoContactsIsNotClosedWithAReason)
{
  Contact a;
  a.position = Eigen::Vector3d(0.05, 0, 0);
  a.normal = -Eigen::Vector3d::UnitX();
  for (const auto& cs : { std::vector<Contact>{}, std::vector<Contact>{ a } })
  {
    const ClosureReport r = evaluateClosure(cs, ClosureParameters());
    EXPECT_FALSE(r.closed);
    EXPECT_FALSE(r.forceClosure);
    EXPECT_FALSE(r.holds);
    EXPECT_FALSE(r.ellipsoid.ok);
    EXPECT_NE(r.reason.find("fewer than two contacts"), std::string::npos) << r.reason;
  }
  Contact b = a;
  a.position.setZero();
  b.position.setZero();
  const ClosureReport r = evaluateClosure({ a, b }, ClosureParameters());
  EXPECT_FALSE(r.closed);
  EXPECT_NE(r.reason.find("centre of mass"), std::string::npos) << r.reason;
}

TEST(Simplex, SolvesATextbookProgram)
{
  // max 3x + 5y s.t. x <= 4, 2y <= 12, 3x + 2y <= 18 -> x = 2, y = 6, value 36.
  Eigen::MatrixXd A(3, 5);
  A << 1, 0, 1, 0, 0, 0, 2, 0, 1, 0, 3, 2, 0, 0, 1;
  Eigen::VectorXd b(3), c(5);
  b << 4, 12, 18;
  c << 3, 5, 0, 0, 0;
  const SimplexResult r = solveLinearProgram(A, b, c);
  ASSERT_EQ(r.status, SimplexResult::Status::Optimal);
  EXPECT_NEAR(r.objective, 36.0, 1e-9);
  EXPECT_NEAR(r.x[0], 2.0, 1e-9);
  EXPECT_NEAR(r.x[1], 6.0, 1e-9);
}

TEST(Simplex, HandlesNegativeRightHandSidesEqualitiesAndRedundantRows)
{
  // min x + y (max -x - y) s.t. x - y = -1, 2x - 2y = -2 (redundant), x, y >= 0 -> x=0, y=1.
  Eigen::MatrixXd A(2, 2);
  A << 1, -1, 2, -2;
  Eigen::VectorXd b(2), c(2);
  b << -1, -2;
  c << -1, -1;
  const SimplexResult r = solveLinearProgram(A, b, c);
  ASSERT_EQ(r.status, SimplexResult::Status::Optimal);
  EXPECT_NEAR(r.objective, -1.0, 1e-9);
  EXPECT_NEAR(r.x[1], 1.0, 1e-9);
}

TEST(Simplex, ReportsInfeasibleAndUnbounded)
{
  Eigen::MatrixXd A(2, 2);
  A << 1, 1, 1, 1;
  Eigen::VectorXd b(2), c(2);
  b << 1, 2;
  c << 1, 0;
  EXPECT_EQ(solveLinearProgram(A, b, c).status, SimplexResult::Status::Infeasible);
  Eigen::MatrixXd B(1, 2);
  B << 1, -1;
  Eigen::VectorXd b1(1);
  b1 << 1;
  EXPECT_EQ(solveLinearProgram(B, b1, c).status, SimplexResult::Status::Unbounded);
  EXPECT_THROW(solveLinearProgram(B, b, c), InvalidArgument);
}

TEST(Simplex, MatchesBruteForceVertexEnumerationOnRandomPrograms)
{
  // max c.x s.t. A x <= b (x >= 0, with b > 0 so 0 is feasible), 2 variables: the optimum is at a
  // vertex, found here by intersecting every pair of constraint lines.
  Random rng(11);
  for (int trial = 0; trial < 100; ++trial)
  {
    const int m = 3 + static_cast<int>(rng.index(4));
    Eigen::MatrixXd A(m, 2);
    Eigen::VectorXd b(m);
    for (int i = 0; i < m; ++i)
    {
      A(i, 0) = rng.uniform(-0.5, 2.0);
      A(i, 1) = rng.uniform(-0.5, 2.0);
      b[i] = rng.uniform(0.5, 2.0);
    }
    A.row(0) << 1, 1; // keeps it bounded
    Eigen::Vector2d c(rng.uniform(-1, 1), rng.uniform(-1, 1));
    // All lines: constraints and the two axes.
    Eigen::MatrixXd L(m + 2, 2);
    Eigen::VectorXd r(m + 2);
    L << A, Eigen::MatrixXd::Identity(2, 2);
    r << b, 0, 0;
    double best = -1e300;
    for (int i = 0; i < m + 2; ++i)
      for (int j = i + 1; j < m + 2; ++j)
      {
        Eigen::Matrix2d M;
        M << L.row(i), L.row(j);
        if (std::abs(M.determinant()) < 1e-12)
          continue;
        const Eigen::Vector2d x = M.partialPivLu().solve(Eigen::Vector2d(r[i], r[j]));
        if (x.minCoeff() < -1e-12 || ((A * x - b).array() > 1e-12).any())
          continue;
        best = std::max(best, c.dot(x));
      }
    Eigen::MatrixXd S(m, 2 + m);
    S << A, Eigen::MatrixXd::Identity(m, m);
    Eigen::VectorXd cs = Eigen::VectorXd::Zero(2 + m);
    cs.head<2>() = c;
    const SimplexResult res = solveLinearProgram(S, b, cs);
    ASSERT_EQ(res.status, SimplexResult::Status::Optimal);
    EXPECT_NEAR(res.objective, best, 1e-9);
  }
}
