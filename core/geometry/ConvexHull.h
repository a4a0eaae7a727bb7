#pragma once
// Convex hulls of point sets in 3-D (reentrant qhull behind the interface).
#include "geometry/Mesh.h"

#include <Eigen/Core>

#include <vector>

namespace graspbox
{

/// The convex hull of `points` as a closed, outward-wound triangle mesh whose vertices are the
/// hull's extreme points (coplanar hull facets are triangulated). Throws GeometryError for fewer
/// than 4 points, non-finite coordinates, points that are all coplanar (or collinear, coincident),
/// or any failure reported by qhull; never aborts the process.
Mesh convexHull(const std::vector<Eigen::Vector3d>& points);

} // namespace graspbox
