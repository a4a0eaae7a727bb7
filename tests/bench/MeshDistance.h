#pragma once
// Distance from a point to an object's mesh by brute force over its triangles, written for the
// benchmarks and tests as a second method beside the planner's collision distance.
#include "geometry/ObjectModel.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <limits>

namespace graspbox::bench
{

/// Distance from p to segment ab.
inline double distanceToSegment(
  const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

/// Distance from p to triangle abc: to its plane when p projects inside it (barycentric
/// coordinates all >= 0), else to the nearest of its three edges. (A formulation of its own, not
/// the Voronoi-region walk the collision code uses.)
inline double distanceToTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
  const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double area2 = n.squaredNorm();
  if (area2 > 0.0)
  {
    const Eigen::Vector3d q = p - n * (n.dot(p - a) / area2); // p projected on the plane
    const double u = (c - b).cross(q - b).dot(n) / area2;
    const double v = (a - c).cross(q - c).dot(n) / area2;
    const double w = 1.0 - u - v;
    if (u >= 0.0 && v >= 0.0 && w >= 0.0)
      return (q - p).norm();
  }
  return std::min(
    { distanceToSegment(p, a, b), distanceToSegment(p, b, c), distanceToSegment(p, c, a) });
}

/// Distance from world point p to the object's mesh at its pose.
inline double distanceToMesh(const ObjectModel& object, const Eigen::Vector3d& p)
{
  const Eigen::Vector3d local = object.pose.inverse() * p;
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3i& t : object.mesh.triangles)
  {
    best = std::min(best,
      distanceToTriangle(
        local, object.mesh.vertices[t[0]], object.mesh.vertices[t[1]], object.mesh.vertices[t[2]]));
  }
  return best;
}

} // namespace graspbox::bench
