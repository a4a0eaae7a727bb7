#include "io/JsonValues.h"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace graspbox
{

double round12(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return std::strtod(buf, nullptr);
}

nlohmann::json poseJson(const Eigen::Isometry3d& T)
{
  const Eigen::Quaterniond qt(T.linear());
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 3; ++r)
    rows.push_back(nlohmann::json::array({ T.linear()(r, 0), T.linear()(r, 1), T.linear()(r, 2) }));
  return { { "position", vectorJson(T.translation()) }, { "rotation", rows },
    { "quaternion_wxyz", nlohmann::json::array({ qt.w(), qt.x(), qt.y(), qt.z() }) } };
}

Eigen::Isometry3d poseFromJson(const nlohmann::json& j)
{
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const auto& p = j.at("position");
  T.translation() =
    Eigen::Vector3d(p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>());
  const auto& q = j.at("quaternion_wxyz");
  T.linear() = Eigen::Quaterniond(
    q.at(0).get<double>(), q.at(1).get<double>(), q.at(2).get<double>(), q.at(3).get<double>())
                 .normalized()
                 .toRotationMatrix();
  return T;
}

nlohmann::json jointMapJson(const RobotModel& robot, const Eigen::VectorXd& q, JointDigits digits)
{
  nlohmann::json out = nlohmann::json::object();
  for (int v = 0; v < robot.dof() && v < q.size(); ++v)
    out[robot.joint(robot.variableJoint(v)).name] =
      digits == JointDigits::Twelve ? round12(q[v]) : q[v];
  return out;
}

nlohmann::json contactsJson(const RobotModel& robot, const std::vector<Contact>& contacts)
{
  nlohmann::json a = nlohmann::json::array();
  for (const Contact& c : contacts)
    a.push_back({ { "position", vectorJson(c.position) }, { "normal", vectorJson(c.normal) },
      { "link", c.link >= 0 ? robot.link(c.link).name : std::string() } });
  return a;
}

} // namespace graspbox
