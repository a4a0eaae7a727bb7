#pragma once
// Boxes around small patches of a mesh's triangles: a cover of the surface by convex pieces whose
// distance to a body bounds the body's distance to the triangles from below, closer than the
// object's convex pieces (the hulls of whole OCP regions), which bridge concavities.
#include "geometry/Mesh.h"

#include <Eigen/Geometry>

#include <vector>

namespace graspbox
{

struct PatchBox
{
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity(); ///< box centre and axes, mesh frame
  Eigen::Vector3d halfExtents = Eigen::Vector3d::Zero();  ///< m, each at least minHalfExtent
  std::vector<int> triangles;                             ///< the patch's triangle indices
};

struct PatchLimits
{
  int maxTriangles = 64;       ///< per patch, >= 1
  double minHalfExtent = 1e-7; ///< m: a flat patch still gets a solid box
};

/// The triangles split recursively at the median of their centroids along the longest side of the
/// centroids' bounds while a part holds more than `maxTriangles`. Each part's box has the
/// principal axes of its vertices and encloses every vertex of its triangles, each half extent at
/// least `minHalfExtent`. Every triangle is in exactly one patch; the same mesh gives the same
/// boxes. Throws InvalidArgument for maxTriangles < 1 or a negative minHalfExtent; an empty mesh
/// gives no boxes.
std::vector<PatchBox> patchBoxes(const Mesh& mesh, const PatchLimits& limits = {});

} // namespace graspbox
