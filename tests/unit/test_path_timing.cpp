// Joint interpolation and the trapezoidal time parameterisation of path/TimeParameterization.h, on
// a two-joint model built in code with hand-computed times.
#include "TestSupport.h"
#include "path/ApproachPlanner.h"
#include "path/TimeParameterization.h"
#include "util/Error.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace graspbox;

namespace
{

// base -> j1 (revolute z, 2 rad/s) -> j2 (revolute z, no velocity limit: the default applies).
RobotModel twoJoints()
{
  std::vector<Link> links(3);
  links[0].name = "base";
  links[1].name = "l1";
  links[2].name = "l2";
  std::vector<Joint> joints(2);
  joints[0].name = "j1";
  joints[0].type = JointType::Revolute;
  joints[0].parentLink = 0;
  joints[0].childLink = 1;
  joints[0].lower = -3;
  joints[0].upper = 3;
  joints[0].velocity = 2.0;
  joints[1] = joints[0];
  joints[1].name = "j2";
  joints[1].parentLink = 1;
  joints[1].childLink = 2;
  joints[1].velocity = 0.0;
  return RobotModel("two", links, joints);
}

Eigen::VectorXd v2(double a, double b)
{
  return (Eigen::VectorXd(2) << a, b).finished();
}

} // namespace

TEST(InterpolateJoints, StepsAreEqualAndWithinTheBound)
{
  const auto pts = interpolateJoints(v2(0, 0), v2(0.1, -0.05), 0.03);
  // ceil(0.1 / 0.03) = 4 equal steps.
  ASSERT_EQ(pts.size(), 5u);
  EXPECT_TRUE(test::isApprox(pts[1], v2(0.025, -0.0125), 1e-15));
  EXPECT_TRUE(test::isApprox(pts.back(), v2(0.1, -0.05), 0.0));
  EXPECT_EQ(interpolateJoints(v2(1, 2), v2(1, 2), 0.03).size(), 1u);
  // Exactly a multiple of the step: no extra step.
  EXPECT_EQ(interpolateJoints(v2(0, 0), v2(0.06, 0), 0.03).size(), 3u);
  EXPECT_THROW(interpolateJoints(v2(0, 0), v2(1, 0), 0.0), InvalidArgument);
}

TEST(TimeParameterization, DefaultVelocityReplacesAMissingLimit)
{
  const RobotModel m = twoJoints();
  const Eigen::VectorXd v = velocityLimits(m, TimingOptions{});
  EXPECT_EQ(v[0], 2.0);
  EXPECT_EQ(v[1], 1.0);
  TimingOptions half;
  half.velocityScale = 0.5;
  half.defaultVelocity = 3.0;
  EXPECT_TRUE(test::isApprox(velocityLimits(m, half), v2(1.0, 1.5), 0.0));
}

TEST(TimeParameterization, TrapezoidTimesMatchHandComputedValues)
{
  const RobotModel m = twoJoints();
  TimingOptions o;
  o.pathAcceleration = 4.0;
  // One piece 0 -> (1, 1): s advances by max(1/2, 1/1) = 1 (j2 at its 1 rad/s default is the
  // slower). Trapezoid with peak 1 and acceleration 4: 0.25 s up, 0.5 s cruise, 0.25 s down: T
  // = 1.25.
  auto traj = timeParameterize(m, { { v2(0, 0), v2(1, 1) } }, o);
  ASSERT_EQ(traj.size(), 2u);
  EXPECT_DOUBLE_EQ(traj[1].t, 1.25);
  // Densified: at s = 0.125 (the end of the acceleration, 1/(2a)) t = 0.25; at s = 0.5, t = 0.625.
  traj = timeParameterize(m, { { v2(0, 0), v2(0.125, 0.125), v2(0.5, 0.5), v2(1, 1) } }, o);
  ASSERT_EQ(traj.size(), 4u);
  EXPECT_NEAR(traj[1].t, 0.25, 1e-12);
  EXPECT_NEAR(traj[2].t, 0.625, 1e-12);
  EXPECT_NEAR(traj[3].t, 1.25, 1e-12);
  // A short segment never reaches full speed: j1 alone by 0.1 rad at 2 rad/s gives s = 0.05, a
  // triangle of 2 sqrt(0.05 / 4) s.
  traj = timeParameterize(m, { { v2(0, 0), v2(0.1, 0) } }, o);
  EXPECT_NEAR(traj[1].t, 2.0 * std::sqrt(0.05 / 4.0), 1e-12);
}

TEST(TimeParameterization, SegmentsFollowEachOtherFromRestToRest)
{
  const RobotModel m = twoJoints();
  TimingOptions o;
  // Two segments joined at (1, 1): the shared point appears once, the second starts at 1.25 s.
  const auto traj = timeParameterize(m, { { v2(0, 0), v2(1, 1) }, { v2(1, 1), v2(1, 2) } }, o);
  ASSERT_EQ(traj.size(), 3u);
  EXPECT_DOUBLE_EQ(traj[1].t, 1.25);
  EXPECT_DOUBLE_EQ(traj[2].t, 2.5);
  EXPECT_THROW(timeParameterize(m, { { Eigen::VectorXd::Zero(3) } }, o), InvalidArgument);
  o.velocityScale = 0.0;
  EXPECT_THROW(timeParameterize(m, { { v2(0, 0) } }, o), InvalidArgument);
}
