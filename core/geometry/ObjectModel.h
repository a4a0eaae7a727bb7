#pragma once
// The object to grasp: its surface in its own frame, its mass, where it stands in the world, and
// optional hand-made split planes for its OCPs (the paper split the vase by hand, Fig. 4).
#include "geometry/Mesh.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace graspbox
{

/// A plane n . x = offset in the object frame; splitting keeps the points on either side apart.
struct SplitPlane
{
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0.0;
};

struct ObjectModel
{
  std::string name;
  std::string sourceFile; ///< where it was loaded from ("" when built in code)
  Mesh mesh;              ///< in the object frame, metres
  double mass = 0.0;      ///< kg, > 0
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity(); ///< object frame in the world
  /// The pose came from the file or the caller; false: the workspace places the object at rest on
  /// its support (planner/ObjectPlacement.h).
  bool poseGiven = false;
  std::vector<SplitPlane> splitPlanes;                    ///< empty: OCPs are found automatically
};

} // namespace graspbox
