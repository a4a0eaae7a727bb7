#pragma once
// One point contact between a finger link and the object, as the closure tests see it.
#include <Eigen/Core>

namespace graspbox
{

/// A contact point on the object's surface.
struct Contact
{
  Eigen::Vector3d position =
    Eigen::Vector3d::Zero(); ///< p_i, metres, same frame as the centre of mass
  Eigen::Vector3d normal =
    Eigen::Vector3d::UnitZ(); ///< n_i, inward (into the object); normalised on use
  int link = -1;              ///< the robot link touching, -1 when unknown
};

} // namespace graspbox
