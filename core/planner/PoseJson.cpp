// JSON of a pose and a vector, shared by the plan and the info reports, and a pose read back. No header: nlohmann's types
// stay out of the public headers (tests/unit/test_architecture.cpp); the .cpp files of planner/
// that write JSON declare these two functions themselves.
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

namespace graspbox
{

nlohmann::json vectorJson(const Eigen::Vector3d& v)
{
  return nlohmann::json::array({ v.x(), v.y(), v.z() });
}

/// {"position": [x, y, z], "rotation": [[3 x 3 rows]], "quaternion_wxyz": [w, x, y, z]}
nlohmann::json poseJson(const Eigen::Isometry3d& T)
{
  const Eigen::Quaterniond qt(T.linear());
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 3; ++r)
    rows.push_back(nlohmann::json::array({ T.linear()(r, 0), T.linear()(r, 1), T.linear()(r, 2) }));
  return { { "position", vectorJson(T.translation()) }, { "rotation", rows },
    { "quaternion_wxyz", nlohmann::json::array({ qt.w(), qt.x(), qt.y(), qt.z() }) } };
}

/// The pose of poseJson (its position and quaternion_wxyz). Throws nlohmann's exceptions on a
/// missing or mistyped key (callers turn them into LoadError).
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

} // namespace graspbox
