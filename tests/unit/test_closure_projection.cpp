// The 3-D projection of the applicable wrench set (the wrench view of Fig. 10(d)).
#include "closure/ClosureTest.h"
#include "closure/WrenchProjection.h"
#include "geometry/ObjectConvexPolygon.h"
#include "util/Error.h"

#include <gtest/gtest.h>

using namespace graspbox;

namespace
{
std::vector<Contact> sideGrasp()
{
  // Two opposite contacts on a 0.1 m cube's sides and two more front and back, pushing inwards.
  return { { { 0.05, 0, 0 }, { -1, 0, 0 }, -1 }, { { -0.05, 0, 0 }, { 1, 0, 0 }, -1 },
    { { 0, 0.05, 0.01 }, { 0, -1, 0 }, -1 }, { { 0, -0.05, -0.01 }, { 0, 1, 0 }, -1 } };
}
} // namespace

TEST(WrenchProjection, ForceExtentsAreTheSumsOfEachContactsLargestComponent)
{
  ClosureParameters p;
  p.mu = 0.5;
  p.k = 8;
  p.f_max = 10.0;
  const WrenchProjection w = projectWrenchSet(sideGrasp(), p, WrenchSubspace::Force);
  ASSERT_TRUE(w.valid) << w.reason;
  const Eigen::AlignedBox3d b = w.hull.bounds();
  // Vertically each contact adds at most mu f_max (the cone edge with sin = 1, k = 8): 4 x 5 N.
  EXPECT_NEAR(b.max().z(), 4 * p.mu * p.f_max, 1e-9);
  EXPECT_NEAR(b.min().z(), -4 * p.mu * p.f_max, 1e-9);
  // Along x: the +x pusher gives f_max, the two y pushers mu f_max each.
  EXPECT_NEAR(b.max().x(), p.f_max + 2 * p.mu * p.f_max, 1e-9);
  EXPECT_TRUE(isClosed(w.hull));
  // w_hold = (0, 0, m g): inside for 0.5 kg.
  EXPECT_NEAR(w.holding.z(), p.mass * 9.81, 1e-12);
  EXPECT_TRUE(computeOcp(w.hull).contains(w.holding));
}

TEST(WrenchProjection, IsANecessaryConditionOfTheHoldTest)
{
  // The projection forgets the torques, so holding implies that the force projection reaches
  // m g upwards, not the converse; above the lifting capacity 4 mu f_max neither holds.
  ClosureParameters p;
  int held = 0;
  for (double mass : { 0.5, 1.0, 1.5, 1.9, 2.1, 3.0 })
  {
    p.mass = mass;
    const WrenchProjection w = projectWrenchSet(sideGrasp(), p, WrenchSubspace::Force);
    const bool reaches = w.hull.bounds().max().z() > mass * 9.81;
    const bool holds = evaluateClosure(sideGrasp(), p).holds;
    held += holds;
    if (holds)
      EXPECT_TRUE(reaches) << mass;
    if (mass * 9.81 > 4 * p.mu * p.f_max)
    {
      EXPECT_FALSE(reaches) << mass;
      EXPECT_FALSE(holds) << mass;
    }
  }
  EXPECT_GE(held, 2); // the light masses are held
}

TEST(WrenchProjection, OneContactIsFlatInTorqueButNotAnError)
{
  ClosureParameters p;
  const WrenchProjection w =
    projectWrenchSet({ { { 0.05, 0, 0 }, { -1, 0, 0 }, -1 } }, p, WrenchSubspace::Torque);
  EXPECT_FALSE(w.valid);
  EXPECT_FALSE(w.reason.empty());
  EXPECT_THROW(projectWrenchSet({ { { 0, 0, 0 }, { 0, 0, 0 }, -1 } }, p, WrenchSubspace::Force),
    InvalidArgument);
}
