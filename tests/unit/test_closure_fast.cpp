// The fast exact force-closure test and epsilon (the expanding-polytope search) against the qhull
// union hull, the independent reference, on random and degenerate contact sets; analytic
// polytopes; and bad input.
#include "closure/ClosureTest.h"
#include "closure/ExpandingPolytope.h"
#include "closure/WrenchHull.h"
#include "util/Error.h"
#include "util/Random.h"

#include <Eigen/Geometry>

#include <cmath>
#include <gtest/gtest.h>
#include <iostream>
#include <limits>
#include <string>

using namespace graspbox;

namespace
{
Contact contact(const Eigen::Vector3d& p, const Eigen::Vector3d& n)
{
  return Contact{ p, n, -1 };
}

Eigen::Vector3d randomUnit(Random& rng)
{
  Eigen::Vector3d v(rng.normal(), rng.normal(), rng.normal());
  return v.norm() > 1e-9 ? v.normalized() : Eigen::Vector3d::UnitX();
}

// The families of contact sets the comparison runs on.
enum class Family
{
  Sphere,       ///< points on a sphere, inward normals with noise
  Coplanar,     ///< every contact in the plane z = 0
  Parallel,     ///< every normal the same
  Antiparallel, ///< opposite pairs: p, n and -p, -n
  Repeated,     ///< some contacts repeated exactly
  Count
};

const char* familyName(Family f)
{
  switch (f)
  {
    case Family::Sphere:
      return "sphere";
    case Family::Coplanar:
      return "coplanar";
    case Family::Parallel:
      return "parallel";
    case Family::Antiparallel:
      return "antiparallel";
    case Family::Repeated:
      return "repeated";
    case Family::Count:
      break;
  }
  return "?";
}

std::vector<Contact> makeContacts(Random& rng, Family family, int n)
{
  std::vector<Contact> cs;
  const double radius = rng.uniform(0.02, 0.1);
  const Eigen::Vector3d common = randomUnit(rng);
  for (int i = 0; i < n; ++i)
  {
    Eigen::Vector3d d = randomUnit(rng);
    if (family == Family::Coplanar)
    {
      d.z() = 0.0;
      d = d.norm() > 1e-9 ? d.normalized() : Eigen::Vector3d::UnitX();
    }
    Eigen::Vector3d normal = (-d + 0.3 * randomUnit(rng)).normalized();
    if (family == Family::Coplanar && i % 2 == 0)
      normal = -d; // in-plane normals too: torque only about z from those
    if (family == Family::Parallel)
      normal = common;
    cs.push_back(contact(radius * d, normal));
    if (family == Family::Antiparallel && i + 1 < n)
    {
      cs.push_back(contact(-radius * d, -normal));
      ++i;
    }
    if (family == Family::Repeated && i > 0 && rng.uniform() < 0.5)
      cs.back() = cs[static_cast<std::size_t>(rng.index(static_cast<std::uint64_t>(i)))];
  }
  return cs;
}

struct Tally
{
  int cases = 0, closed = 0, usedUnionHull = 0;
};
} // namespace

TEST(ExpandingPolytope, AgreesWithTheUnionHullOnRandomAndDegenerateSets)
{
  Random rng(15);
  Tally all;
  Tally byFamily[static_cast<int>(Family::Count)];
  double worst = 0.0;
  for (int t = 0; t < 600; ++t)
  {
    const auto family = static_cast<Family>(t % static_cast<int>(Family::Count));
    // Mostly small sets (the search's sizes), every twelfth one up to 8 contacts x 16 edges.
    const bool big = t % 12 == 0;
    const int n = 2 + static_cast<int>(rng.index(big ? 7 : 4));
    ClosureParameters p;
    p.k = 3 + static_cast<int>(rng.index(big ? 14 : 8));
    p.mu = rng.uniform(0.05, 2.0);
    p.centerOfMass = Eigen::Vector3d(rng.uniform(-0.01, 0.01), rng.uniform(-0.01, 0.01), 0.0);
    const std::vector<Contact> cs = makeContacts(rng, family, n);
    const double rho = effectiveRho(cs, p);
    ASSERT_GT(rho, 0.0);
    const WrenchMatrix W = primitiveWrenches(cs, p, rho);
    const UnionHullResult ref = unionHullTest(W);
    const ExpandingPolytopeResult fast = expandingPolytopeTest(W);
    const std::string where = std::string(familyName(family)) + " case " + std::to_string(t) +
      ": n " + std::to_string(n) + ", k " + std::to_string(p.k) + ", mu " + std::to_string(p.mu);
    ASSERT_EQ(fast.forceClosure, ref.forceClosure)
      << where << "; " << fast.reason << " | " << ref.reason;
    ASSERT_NEAR(fast.epsilon, ref.epsilon, 1e-9 + 1e-6 * ref.epsilon) << where;
    EXPECT_EQ(fast.reason.empty(), ref.reason.empty()) << where;
    EXPECT_LE(fast.iterations, W.cols() + 1) << where; // bounded: one added point per column
    worst = std::max(worst, std::abs(fast.epsilon - ref.epsilon));
    for (Tally* tally : { &all, &byFamily[static_cast<int>(family)] })
    {
      ++tally->cases;
      tally->closed += ref.forceClosure ? 1 : 0;
      tally->usedUnionHull += fast.usedUnionHull ? 1 : 0;
    }
  }
  std::cout << "cases " << all.cases << ", force closure " << all.closed
            << ", taken from the union hull " << all.usedUnionHull << ", largest |delta eps| "
            << worst << "\n";
  for (int f = 0; f < static_cast<int>(Family::Count); ++f)
    std::cout << "  " << familyName(static_cast<Family>(f)) << ": " << byFamily[f].cases
              << " cases, " << byFamily[f].closed << " force closure\n";
  // Both verdicts occur often enough for the agreement to mean something, and the search itself
  // (not its fallback to the reference) answered nearly all of them.
  EXPECT_GE(all.closed, 150);
  EXPECT_GE(all.cases - all.closed, 150);
  EXPECT_GE(byFamily[static_cast<int>(Family::Coplanar)].closed, 10);
  EXPECT_GE(byFamily[static_cast<int>(Family::Repeated)].closed, 10);
  EXPECT_LE(all.usedUnionHull, all.cases / 50);
}

// Analytic polytopes, as degenerate as input gets (non-simplicial facets with up to 32 points).
TEST(ExpandingPolytope, CrossPolytopeAndHypercubeHaveTheirInradius)
{
  WrenchMatrix cross(6, 12);
  for (int i = 0; i < 6; ++i)
  {
    cross.col(2 * i) = 0.7 * Wrench::Unit(i);
    cross.col(2 * i + 1) = -0.7 * Wrench::Unit(i);
  }
  const ExpandingPolytopeResult c = expandingPolytopeTest(cross);
  EXPECT_TRUE(c.forceClosure);
  EXPECT_NEAR(c.epsilon, 0.7 / std::sqrt(6.0), 1e-12);
  EXPECT_FALSE(c.usedUnionHull);

  WrenchMatrix cube(6, 64);
  for (int v = 0; v < 64; ++v)
    for (int i = 0; i < 6; ++i)
      cube(i, v) = (v >> i) & 1 ? 0.5 : -0.5;
  const ExpandingPolytopeResult h = expandingPolytopeTest(cube);
  EXPECT_TRUE(h.forceClosure);
  EXPECT_NEAR(h.epsilon, 0.5, 1e-12);

  // Shifted so that the origin lies on a facet: not force closure, epsilon 0.
  WrenchMatrix shifted = cube.colwise() + Wrench::Unit(2) * 0.5;
  const ExpandingPolytopeResult s = expandingPolytopeTest(shifted);
  EXPECT_FALSE(s.forceClosure);
  EXPECT_EQ(s.epsilon, 0.0);
  EXPECT_NE(s.reason.find("not strictly inside"), std::string::npos) << s.reason;
}

TEST(ExpandingPolytope, EvaluateClosureAgreesWithTheUnionHullMode)
{
  const std::vector<Contact> cs = { contact({ 0.05, 0.0, 0.02 }, { -1, 0, 0 }),
    contact({ -0.05, 0.0, 0.02 }, { 1, 0, 0 }), contact({ 0.0, 0.05, -0.02 }, { 0, -1, 0 }),
    contact({ 0.0, -0.05, -0.02 }, { 0, 1, 0 }) };
  ClosureParameters fastParams;
  ClosureParameters hullParams;
  hullParams.forceClosureTest = ClosureParameters::ForceClosureTest::UnionHull;
  const ClosureReport fast = evaluateClosure(cs, fastParams);
  const ClosureReport hull = evaluateClosure(cs, hullParams);
  EXPECT_EQ(fast.forceClosureTest, ClosureParameters::ForceClosureTest::ExpandingPolytope);
  EXPECT_EQ(hull.forceClosureTest, ClosureParameters::ForceClosureTest::UnionHull);
  EXPECT_TRUE(fast.forceClosure && hull.forceClosure);
  EXPECT_EQ(fast.closed, hull.closed);
  EXPECT_EQ(fast.holds, hull.holds);
  EXPECT_NEAR(fast.epsilon, hull.epsilon, 1e-12);
  EXPECT_EQ(fast.reason, hull.reason);
  EXPECT_EQ(hull.hullFacets, 544); // qhull's merged facets (docs/closure.md)
  EXPECT_GT(fast.hullFacets, 0);
}

TEST(ExpandingPolytope, FlatAndCoincidingSetsGiveTheUnionHullsVerdictAndReason)
{
  ClosureParameters p;
  // Two opposite contacts: rank 5 (no torque about their line).
  const std::vector<Contact> two = { contact({ 0.05, 0, 0 }, { -1, 0, 0 }),
    contact({ -0.05, 0, 0 }, { 1, 0, 0 }) };
  // Three contacts at one point: every wrench is [f; p x f], rank 3.
  const std::vector<Contact> same(3, contact({ 0.03, 0.01, 0 }, { -1, 0, 0 }));
  // Every normal the same: affinely flat (f . n = 1 for every wrench).
  const std::vector<Contact> parallel = { contact({ 0.05, 0, 0 }, { 0, 0, 1 }),
    contact({ 0, 0.05, 0 }, { 0, 0, 1 }), contact({ -0.05, 0, 0 }, { 0, 0, 1 }),
    contact({ 0, -0.05, 0.01 }, { 0, 0, 1 }) };
  for (const auto* cs : { &two, &same, &parallel })
  {
    const WrenchMatrix W = primitiveWrenches(*cs, p, effectiveRho(*cs, p));
    const ExpandingPolytopeResult fast = expandingPolytopeTest(W);
    const UnionHullResult ref = unionHullTest(W);
    EXPECT_FALSE(fast.forceClosure);
    EXPECT_FALSE(ref.forceClosure);
    EXPECT_EQ(fast.epsilon, 0.0);
    EXPECT_EQ(fast.reason, ref.reason);
    EXPECT_FALSE(fast.reason.empty());
  }
}

TEST(ExpandingPolytope, BadInputIsRejectedWithTheReason)
{
  WrenchMatrix W = WrenchMatrix::Random(6, 20);
  W(3, 7) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(expandingPolytopeTest(W), InvalidArgument);
  W(3, 7) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(expandingPolytopeTest(W), InvalidArgument);

  const std::vector<Contact> cs = { contact({ 0.05, 0, 0 }, { -1, 0, 0 }),
    contact({ -0.05, 0, 0 }, { 1, 0, 0 }), contact({ 0, 0.05, 0 }, { 0, -1, 0 }) };
  auto expectInvalid = [&cs](ClosureParameters p, const std::string& words)
  {
    try
    {
      evaluateClosure(cs, p);
      ADD_FAILURE() << "no exception for " << words;
    }
    catch (const InvalidArgument& e)
    {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  ClosureParameters p;
  p.mu = 0.0;
  expectInvalid(p, "mu");
  p = ClosureParameters();
  p.k = 2;
  expectInvalid(p, "k must be");
  p = ClosureParameters();
  p.f_max = 0.0;
  expectInvalid(p, "f_max");
  p = ClosureParameters();
  p.f_max = -1.0;
  expectInvalid(p, "f_max");
  std::vector<Contact> nan = cs;
  nan[1].position.y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(evaluateClosure(nan, ClosureParameters()), InvalidArgument);
}
