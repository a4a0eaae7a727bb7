#pragma once
// The JSON values Graspbox's documents are made of (plans, paths, traces, contacts, reports), one
// set of helpers for every writer and reader: vectors, poses, joint maps, contacts, and the
// 12-significant-digit rounding that keeps a text stable across platforms' last-bit differences.
// Not a public header: nlohmann's types stay inside core (tests/unit/test_architecture.cpp).
#include "closure/Contact.h"
#include "model/RobotModel.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <nlohmann/json.hpp>
#include <vector>

namespace graspbox
{

/// v to 12 significant digits (what "%.12g" prints, read back).
double round12(double v);

/// [x, y, z]; J is nlohmann::json (keys sorted) or nlohmann::ordered_json (keys as written).
template<class J = nlohmann::json>
J vectorJson(const Eigen::Vector3d& v)
{
  return J::array({ v.x(), v.y(), v.z() });
}

/// {"position": [x, y, z], "rotation": [[3 x 3 rows]], "quaternion_wxyz": [w, x, y, z]}
nlohmann::json poseJson(const Eigen::Isometry3d& T);
/// The pose of poseJson (its position and quaternion_wxyz). Throws nlohmann's exceptions on a
/// missing or mistyped key (callers turn them into LoadError naming the file).
Eigen::Isometry3d poseFromJson(const nlohmann::json& j);

/// How joint values are written: as computed (the plan's joints, which a path or an export reads
/// back exactly) or rounded to 12 significant digits (the path's trajectories, compared as text).
enum class JointDigits
{
  Full,
  Twelve
};
/// {joint name: value} for every variable of the robot, in variable order's names.
nlohmann::json jointMapJson(
  const RobotModel& robot, const Eigen::VectorXd& q, JointDigits digits = JointDigits::Full);

/// [{"position", "normal", "link"}] with the contact link's name ("" for none).
nlohmann::json contactsJson(const RobotModel& robot, const std::vector<Contact>& contacts);

} // namespace graspbox
