// The JSON values every document is made of (io/JsonValues): the 12-digit rounding against values
// worked out by hand, a pose read back from its own JSON, joint maps at both precisions, contacts.
#include "BoundedRequests.h"
#include "io/JsonValues.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace graspbox;

TEST(JsonValues, RoundTwelveKeepsTwelveSignificantDigits)
{
  EXPECT_EQ(round12(0.1 + 0.2), 0.3); // 0.30000000000000004 prints as 0.3
  EXPECT_EQ(round12(1.0 / 3.0), 0.333333333333);
  EXPECT_EQ(round12(-2.0 / 3.0), -0.666666666667);
  EXPECT_EQ(round12(123456.7890123456), 123456.789012);
  EXPECT_EQ(round12(0.0), 0.0);
}

TEST(JsonValues, APoseReadsBackFromItsJson)
{
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(Eigen::Vector3d(0.1, -0.2, 0.75));
  T.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()));
  const nlohmann::json j = poseJson(T);
  EXPECT_EQ(j.at("position").size(), 3u);
  EXPECT_EQ(j.at("rotation").size(), 3u);
  // The rotation rows are the matrix's rows; the quaternion is a unit one.
  EXPECT_EQ(j.at("rotation")[1][2].get<double>(), T.linear()(1, 2));
  const auto& q = j.at("quaternion_wxyz");
  EXPECT_NEAR(std::hypot(std::hypot(q[0].get<double>(), q[1].get<double>()),
                std::hypot(q[2].get<double>(), q[3].get<double>())),
    1.0, 1e-15);
  const Eigen::Isometry3d back = poseFromJson(j);
  EXPECT_LT((back.matrix() - T.matrix()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_THROW(poseFromJson(nlohmann::json::object()), nlohmann::json::exception);
}

TEST(JsonValues, JointMapsNameEveryVariableAtTheAskedPrecision)
{
  const Workspace ws = test::defaultWorkspace();
  const RobotModel& robot = *ws.robot;
  Eigen::VectorXd q = robot.neutral();
  q[0] = 1.0 / 3.0;
  const nlohmann::json full = jointMapJson(robot, q);
  const nlohmann::json twelve = jointMapJson(robot, q, JointDigits::Twelve);
  ASSERT_EQ(full.size(), static_cast<std::size_t>(robot.dof()));
  const std::string first = robot.joint(robot.variableJoint(0)).name;
  EXPECT_EQ(full.at(first).get<double>(), 1.0 / 3.0);
  EXPECT_EQ(twelve.at(first).get<double>(), 0.333333333333);
  Contact c;
  c.position = Eigen::Vector3d(1, 2, 3);
  c.normal = Eigen::Vector3d(0, 0, 1);
  c.link = robot.links().size() > 1 ? 1 : 0;
  const nlohmann::json cs = contactsJson(robot, { c, Contact{} });
  ASSERT_EQ(cs.size(), 2u);
  EXPECT_EQ(cs[0].at("link").get<std::string>(), robot.link(c.link).name);
  EXPECT_EQ(cs[0].at("position")[2].get<double>(), 3.0);
  EXPECT_EQ(cs[1].at("link").get<std::string>(), ""); // no link
}
