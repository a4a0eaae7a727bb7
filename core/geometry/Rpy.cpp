#include "geometry/Rpy.h"

#include "util/Error.h"

#include <cmath>

namespace graspbox
{

Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy)
{
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
    Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
    Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
    .toRotationMatrix();
}

Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& R)
{
  const double pitch = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
  if (std::abs(R(2, 0)) < 1.0 - 1e-12)
    return { std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0)) };
  // Gimbal lock: put it all in yaw.
  return { 0.0, pitch, std::atan2(-R(0, 1), R(1, 1)) };
}

Eigen::Isometry3d poseFromXyzRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy)
{
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = xyz;
  T.linear() = rotationFromRpy(rpy);
  return T;
}

Eigen::Isometry3d poseFromValues(
  const std::vector<double>& xyz, const std::vector<double>& rpy, const std::string& what)
{
  for (const std::vector<double>* v : { &xyz, &rpy })
    if (!v->empty() && v->size() != 3)
      throw InvalidArgument(what + ": xyz and rpy take 3 values each");
  auto vec = [](const std::vector<double>& v)
  { return v.empty() ? Eigen::Vector3d::Zero().eval() : Eigen::Vector3d(v[0], v[1], v[2]); };
  const Eigen::Isometry3d T = poseFromXyzRpy(vec(xyz), vec(rpy));
  if (!T.matrix().allFinite())
    throw InvalidArgument(what + ": the values must be finite");
  return T;
}

} // namespace graspbox
