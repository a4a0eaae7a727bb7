#pragma once
// Small robot models built in code for the kinematics tests: links and joints with the fields those
// tests set, and random joint vectors within the limits.
#include "model/RobotModel.h"
#include "util/Random.h"

#include <Eigen/Core>

#include <string>

namespace graspbox::test
{

inline Link makeLink(const std::string& name)
{
  Link l;
  l.name = name;
  return l;
}

/// A joint from `parent` to `child` at `xyz` in the parent frame (no rotation), moving about or
/// along `axis`, limits [lo, hi].
inline Joint makeJoint(const std::string& name, JointType type, int parent, int child,
  const Eigen::Vector3d& xyz, const Eigen::Vector3d& axis = Eigen::Vector3d::UnitZ(),
  double lo = -3.0, double hi = 3.0)
{
  Joint j;
  j.name = name;
  j.type = type;
  j.parentLink = parent;
  j.childLink = child;
  j.origin.translation() = xyz;
  j.axis = axis;
  j.lower = lo;
  j.upper = hi;
  return j;
}

/// Every variable uniform within its joint's limits, mimic variables derived.
inline Eigen::VectorXd randomWithinLimits(const RobotModel& m, Random& rng)
{
  Eigen::VectorXd q(m.dof());
  for (int v = 0; v < m.dof(); ++v)
  {
    const Joint& j = m.joint(m.variableJoint(v));
    q[v] = rng.uniform(j.lower, j.upper);
  }
  m.applyMimic(q);
  return q;
}

} // namespace graspbox::test
