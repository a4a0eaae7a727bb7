#pragma once
// Roll-pitch-yaw in the URDF convention (fixed axes x, y, z: R = Rz(yaw) Ry(pitch) Rx(roll)), the
// one convention of every file the project reads and writes (URDF origins, GRCs, scenes, object
// poses, the CLI's pose options).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace graspbox
{

/// R = Rz(rpy.z) Ry(rpy.y) Rx(rpy.x).
Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy);

/// (roll, pitch, yaw) of a rotation, pitch in [-pi/2, pi/2]; at pitch +-pi/2, where only yaw -+
/// roll is defined, roll is 0. rotationFromRpy(rpyFromRotation(R)) == R to rounding.
Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& R);

/// The pose translation `xyz`, rotation rotationFromRpy(rpy).
Eigen::Isometry3d poseFromXyzRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy);

/// poseFromXyzRpy from value lists as the command line and the Python module take them: each
/// empty (zero) or 3 values. Throws InvalidArgument naming `what` for another count or a
/// non-finite value.
Eigen::Isometry3d poseFromValues(
  const std::vector<double>& xyz, const std::vector<double>& rpy, const std::string& what);

} // namespace graspbox
