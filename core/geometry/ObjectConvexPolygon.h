#pragma once
// The object convex polygon (OCP) of the paper, Sec. III-A: an oriented box around one region of
// the object's surface, its axes the eigenvectors of the surface's covariance (a PCA box).
// Conventions (docs/geometry.md): the covariance is area weighted (exact second moment of each
// triangle), R_o's columns are sorted so that e_o decreases and form a right-handed frame, faces
// are numbered +x, -x, +y, -y, +z, -z of that frame.
#include "geometry/Mesh.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <vector>

namespace graspbox
{

struct ObjectConvexPolygon
{
  Eigen::Matrix3d R_o = Eigen::Matrix3d::Identity(); ///< box axes (columns) in the mesh frame
  Eigen::Vector3d p_o = Eigen::Vector3d::Zero();     ///< box centre in the mesh frame, m
  Eigen::Vector3d e_o =
    Eigen::Vector3d::Zero(); ///< edge lengths along R_o's columns, m, decreasing
  /// Per face (+x, -x, +y, -y, +z, -z of R_o): true when the face lies against another OCP of the
  /// same object; the palm is not put on such faces (paper Sec. III-B).
  std::array<bool, 6> faceTouchesOther{ { false, false, false, false, false, false } };
  int region = -1;            ///< index of this region in its split (-1: not from a split)
  std::vector<int> triangles; ///< indices of the mesh triangles that make this region

  /// Outward unit normal of face f (0..5) in the mesh frame.
  Eigen::Vector3d faceNormal(int f) const;
  /// Centre of face f in the mesh frame.
  Eigen::Vector3d faceCenter(int f) const;
  /// The two edge lengths of face f, in R_o's column order (so decreasing).
  Eigen::Vector2d faceEdges(int f) const;
  /// The 8 corners; bit 0 of the index is +x, bit 1 +y, bit 2 +z (the same order as makeBox).
  std::array<Eigen::Vector3d, 8> corners() const;
  /// True when x lies in the box grown by tol (m) on every side.
  bool contains(const Eigen::Vector3d& x, double tol = 0.0) const;
  /// e_o's product, m^3 (0 for a flat region).
  double volume() const;
  /// The box as a closed outward-wound mesh in the mesh frame (flat boxes are allowed here).
  Mesh toMesh() const;
};

/// The OCP of the given triangles of `mesh`: area-weighted PCA of that part of the surface, then
/// the smallest box in the PCA frame holding every vertex of those triangles. Axis signs are
/// deterministic: the largest-magnitude component of the first two axes is positive (the first on a
/// tie), the third is their cross product. Where two or three covariance eigenvalues coincide (a
/// body of revolution, a cube) the axes of that eigenspace are taken from the mesh frame's axes
/// (docs/geometry.md). A planar region is allowed and gets a zero edge.
/// Throws InvalidArgument for a triangle index outside the mesh, GeometryError for no triangles,
/// non-finite vertices or zero total area.
ObjectConvexPolygon computeOcp(const Mesh& mesh, const std::vector<int>& triangles);
/// The OCP of the whole mesh.
ObjectConvexPolygon computeOcp(const Mesh& mesh);

/// Area-weighted covariance (3x3, m^2) and mean (m) of the given triangles' surface, from the exact
/// second moment of each triangle. Throws like computeOcp.
void surfaceCovariance(
  const Mesh& mesh, const std::vector<int>& triangles, Eigen::Matrix3d& cov, Eigen::Vector3d& mean);

} // namespace graspbox
