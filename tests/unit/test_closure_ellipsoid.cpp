// The ellipsoid test (eq. 2-3) against a direct numerical minimisation over the contact forces.
#include "TestSupport.h"
#include "closure/ClosureTest.h"
#include "closure/EllipsoidTest.h"
#include "util/Random.h"

#include <Eigen/Dense>

#include <cmath>
#include <gtest/gtest.h>

using namespace graspbox;

namespace
{
std::vector<Contact> randomContacts(Random& rng, int n)
{
  std::vector<Contact> cs;
  for (int i = 0; i < n; ++i)
  {
    Eigen::Vector3d d(rng.normal(), rng.normal(), rng.normal());
    d.normalize();
    Contact c;
    c.position = Eigen::Vector3d(0.06, 0.04, 0.03).cwiseProduct(d);
    c.normal = -d + 0.3 * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
    cs.push_back(c);
  }
  return cs;
}

// sum_i (f_i - f_max n_i)^T U_i S U_i^T (f_i - f_max n_i), built from the contact frames alone.
double ellipsoidSum(
  const std::vector<Contact>& cs, const ClosureParameters& p, const Eigen::VectorXd& f)
{
  double sum = 0;
  for (std::size_t i = 0; i < cs.size(); ++i)
  {
    const Eigen::Matrix3d U = contactFrame(cs[i].normal);
    const Eigen::Vector3d local =
      U.transpose() * (f.segment<3>(3 * static_cast<Eigen::Index>(i)) - p.f_max * U.col(2));
    sum += std::pow(local.x() / (p.mu * p.f_max), 2) + std::pow(local.y() / (p.mu * p.f_max), 2) +
      std::pow(local.z() / (p.alpha * p.f_max), 2);
  }
  return sum;
}

// The G of the paper written out entry by entry: force rows sum f_i, torque rows (p_i - c) x f_i /
// rho.
Eigen::MatrixXd handG(const std::vector<Contact>& cs, const Eigen::Vector3d& c, double rho)
{
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(6, 3 * static_cast<Eigen::Index>(cs.size()));
  for (std::size_t i = 0; i < cs.size(); ++i)
    for (int a = 0; a < 3; ++a)
    {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      e[a] = 1;
      const Eigen::Index col = 3 * static_cast<Eigen::Index>(i) + a;
      G.block<3, 1>(0, col) = e;
      G.block<3, 1>(3, col) = (cs[i].position - c).cross(e) / rho;
    }
  return G;
}

// min over G f = w of ellipsoidSum, by parameterising the null space of G: f = f0 + Z y, and
// minimising the quadratic in y with its normal equations (a method independent of eq. 3).
struct Minimum
{
  double value;
  Eigen::VectorXd f, f0;
  Eigen::MatrixXd Z;
};
Minimum minimiseNumerically(
  const std::vector<Contact>& cs, const ClosureParameters& p, const Wrench& w, double rho)
{
  const Eigen::MatrixXd G = handG(cs, p.centerOfMass, rho);
  const Eigen::Index m = G.cols();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(G, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::VectorXd f0 = svd.solve(Eigen::VectorXd(w));
  const Eigen::MatrixXd Z = svd.matrixV().rightCols(m - 6);
  // Quadratic: sum (f - f_max N)^T A (f - f_max N), A blockdiag; gradient in y zero.
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m, m);
  Eigen::VectorXd N(m);
  for (std::size_t i = 0; i < cs.size(); ++i)
  {
    const Eigen::Matrix3d U = contactFrame(cs[i].normal);
    const Eigen::Vector3d s(1 / std::pow(p.mu * p.f_max, 2), 1 / std::pow(p.mu * p.f_max, 2),
      1 / std::pow(p.alpha * p.f_max, 2));
    const Eigen::Index o = 3 * static_cast<Eigen::Index>(i);
    A.block<3, 3>(o, o) = U * s.asDiagonal() * U.transpose();
    N.segment<3>(o) = U.col(2);
  }
  const Eigen::VectorXd d0 = f0 - p.f_max * N;
  const Eigen::VectorXd y = (Z.transpose() * A * Z).ldlt().solve(-Z.transpose() * A * d0);
  Minimum out;
  out.f = f0 + Z * y;
  out.value = ellipsoidSum(cs, p, out.f);
  out.f0 = f0;
  out.Z = Z;
  return out;
}
} // namespace

TEST(EllipsoidTest, EqualsTheNumericalMinimumOverForcesThatProduceTheWrench)
{
  Random rng(2024);
  int compared = 0;
  for (int trial = 0; trial < 150; ++trial)
  {
    const int n = 3 + static_cast<int>(rng.index(4));
    const auto cs = randomContacts(rng, n);
    ClosureParameters p;
    p.mu = rng.uniform(0.2, 1.0);
    p.alpha = rng.uniform(0.2, 0.9);
    p.f_max = rng.uniform(2.0, 20.0);
    p.centerOfMass = 0.01 * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
    const double rho = effectiveRho(cs, p) * rng.uniform(0.5, 2.0);
    Wrench w;
    for (int i = 0; i < 6; ++i)
      w[i] = rng.normal() * p.f_max;
    const EllipsoidResult r = ellipsoidTest(cs, p, w, rho);
    ASSERT_TRUE(r.reason.empty() || r.reason.find("singular") == std::string::npos) << r.reason;
    const Minimum m = minimiseNumerically(cs, p, w, rho);
    EXPECT_NEAR(r.f, m.value, 1e-8 * (1 + m.value)) << "trial " << trial;
    EXPECT_NEAR(r.value, n - m.value, 1e-8 * (1 + m.value));
    EXPECT_EQ(r.ok, n - m.value >= p.delta_f);
    // The minimiser produces w, and moving along the null space never lowers the sum.
    EXPECT_TRUE(graspbox::test::isApprox(handG(cs, p.centerOfMass, rho) * m.f, w, 1e-8 * p.f_max));
    for (int s = 0; s < 5; ++s)
    {
      Eigen::VectorXd y(m.Z.cols());
      for (Eigen::Index j = 0; j < y.size(); ++j)
        y[j] = rng.normal() * p.f_max * 0.1;
      EXPECT_GE(ellipsoidSum(cs, p, m.f + m.Z * y), r.f - 1e-9 * (1 + r.f));
    }
    ++compared;
  }
  EXPECT_EQ(compared, 150);
}

TEST(EllipsoidTest, GraspMatrixMatchesTheEntryByEntryDefinition)
{
  Random rng(5);
  const auto cs = randomContacts(rng, 4);
  const Eigen::Vector3d c(0.01, -0.02, 0.005);
  EXPECT_TRUE(graspbox::test::isApprox(graspMatrix(cs, c, 1 / 0.07), handG(cs, c, 0.07), 1e-12));
}

TEST(EllipsoidTest, BalancedSymmetricGraspWithNoLoadGivesZero)
{
  // Four contacts in opposite pairs: sum f_max n_i = 0 and sum p_i x n_i = 0, so with w = 0 the
  // forces f_i = f_max n_i (every ellipsoid's centre) are in equilibrium: f = 0, n - f = 4.
  std::vector<Contact> cs(4);
  cs[0].position = { 0.05, 0, 0.01 };
  cs[0].normal = { -1, 0, 0 };
  cs[1].position = { -0.05, 0, 0.01 };
  cs[1].normal = { 1, 0, 0 };
  cs[2].position = { 0, 0.05, -0.01 };
  cs[2].normal = { 0, -1, 0 };
  cs[3].position = { 0, -0.05, -0.01 };
  cs[3].normal = { 0, 1, 0 };
  ClosureParameters p;
  const EllipsoidResult r = ellipsoidTest(cs, p, Wrench::Zero(), 0.06);
  EXPECT_TRUE(r.ok) << r.reason;
  EXPECT_NEAR(r.f, 0.0, 1e-12);
  EXPECT_NEAR(r.value, 4.0, 1e-12);
  EXPECT_NEAR(r.sphereValue, 4.0, 1e-12);
}

TEST(EllipsoidTest, HeavyLoadFailsTheMargin)
{
  std::vector<Contact> cs(3);
  cs[0].position = { 0.05, 0, 0 };
  cs[0].normal = { -1, 0, 0 };
  cs[1].position = { -0.05, 0.02, 0 };
  cs[1].normal = { 1, 0, 0 };
  cs[2].position = { -0.05, -0.02, 0 };
  cs[2].normal = { 1, 0, 0 };
  ClosureParameters p;
  p.mass = 100.0;
  const ClosureReport rep = evaluateClosure(cs, p);
  EXPECT_FALSE(rep.ellipsoid.ok);
  EXPECT_LT(rep.ellipsoid.value, p.delta_f);
  EXPECT_NE(rep.ellipsoid.reason.find("delta_f"), std::string::npos) << rep.ellipsoid.reason;
  // Same contacts, a light object: the min over forces equals the independent minimisation.
  p.mass = 0.1;
  const ClosureReport light = evaluateClosure(cs, p);
  const Minimum m = minimiseNumerically(cs, p, holdingWrench(p), light.rho);
  EXPECT_NEAR(light.ellipsoid.f, m.value, 1e-8 * (1 + m.value));
}

TEST(EllipsoidTest, TwoContactsAreSingularWithAReason)
{
  std::vector<Contact> cs(2);
  cs[0].position = { 0.05, 0, 0 };
  cs[0].normal = { -1, 0, 0 };
  cs[1].position = { -0.05, 0, 0 };
  cs[1].normal = { 1, 0, 0 };
  const EllipsoidResult r = ellipsoidTest(cs, ClosureParameters(), Wrench::Zero(), 0.05);
  EXPECT_FALSE(r.ok);
  EXPECT_LT(r.rcond, 1e-9);
  EXPECT_NE(r.reason.find("singular"), std::string::npos) << r.reason;
  // Three collinear contacts: the same rank defect (no torque about their common line).
  cs.push_back(Contact{ Eigen::Vector3d(0.01, 0, 0), Eigen::Vector3d(0, 0, 1), -1 });
  const EllipsoidResult c = ellipsoidTest(cs, ClosureParameters(), Wrench::Zero(), 0.05);
  EXPECT_FALSE(c.ok);
  EXPECT_NE(c.reason.find("singular"), std::string::npos) << c.reason;
}

TEST(EllipsoidTest, SphereAggregateIsTheMinimumOfTheSquaredForces)
{
  // Sphere |f_i| <= f_max "in the same fashion": n - min_{G f = w} sum |f_i|^2 / f_max^2. The
  // least-norm solution of G f = w (pseudo-inverse) is that minimiser.
  Random rng(9);
  const auto cs = randomContacts(rng, 4);
  ClosureParameters p;
  Wrench w;
  for (int i = 0; i < 6; ++i)
    w[i] = rng.normal() * 5;
  const double rho = effectiveRho(cs, p);
  const Eigen::MatrixXd G = handG(cs, p.centerOfMass, rho);
  const Eigen::VectorXd fmin = G.completeOrthogonalDecomposition().solve(Eigen::VectorXd(w));
  const EllipsoidResult r = ellipsoidTest(cs, p, w, rho);
  EXPECT_NEAR(r.sphereValue, 4.0 - fmin.squaredNorm() / (p.f_max * p.f_max), 1e-9);
}

TEST(EllipsoidTest, SphereCanRejectWhenAskedFor)
{
  // With mu = alpha = 2 the ellipsoid's U^-1 is 4 f_max^2 I, so f = f_s / 4 exactly on a balanced
  // grasp (G N = 0); scale w so that f_s = 6: the ellipsoid passes (n - f = 2.5) but the sphere
  // does not (n - f_s = -2).
  std::vector<Contact> cs(4);
  cs[0].position = { 0.05, 0, 0.01 };
  cs[0].normal = { -1, 0, 0 };
  cs[1].position = { -0.05, 0, 0.01 };
  cs[1].normal = { 1, 0, 0 };
  cs[2].position = { 0, 0.05, -0.01 };
  cs[2].normal = { 0, -1, 0 };
  cs[3].position = { 0, -0.05, -0.01 };
  cs[3].normal = { 0, 1, 0 };
  ClosureParameters p;
  p.mu = 2.0;
  p.alpha = 2.0;
  const double rho = 0.06;
  Wrench w;
  w << 1, -2, 3, 0.5, 0.1, -0.4;
  const Eigen::MatrixXd G = handG(cs, p.centerOfMass, rho);
  const double fs = w.dot((G * G.transpose()).ldlt().solve(w)) / (p.f_max * p.f_max);
  w *= std::sqrt(6.0 / fs);
  const EllipsoidResult off = ellipsoidTest(cs, p, w, rho);
  EXPECT_NEAR(off.sphereValue, -2.0, 1e-9);
  EXPECT_NEAR(off.value, 2.5, 1e-9);
  EXPECT_TRUE(off.ok);
  p.sphereInEllipsoidTest = true;
  const EllipsoidResult on = ellipsoidTest(cs, p, w, rho);
  EXPECT_FALSE(on.ok);
  EXPECT_NE(on.reason.find("sphere"), std::string::npos) << on.reason;
}
