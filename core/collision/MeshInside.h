#pragma once
// Whether a point lies inside a closed triangle mesh, by ray parity: the crossings of one fixed
// ray from the point with the mesh's triangles (Moller-Trumbore), odd = inside. MeshInsideGrid
// buckets the triangles by their shadow on the plane across the ray, so that a query tests only
// the triangles whose shadow can hold the point's (a few of thousands): the same crossings as
// testing every triangle, in far less time.
#include "geometry/Mesh.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace graspbox
{

/// The ray's direction (unit; not along any axis or diagonal, so that axis-aligned meshes do not
/// put the ray through their edges).
const Eigen::Vector3d& insideRayDirection();

/// 1 when the ray from p along insideRayDirection() crosses triangle t of m, else 0.
int rayCrosses(const Mesh& m, std::size_t t, const Eigen::Vector3d& p);

/// Ray parity against every triangle of a closed mesh (geometry frame).
bool insideMesh(const Mesh& m, const Eigen::Vector3d& p);

/// The triangles of one mesh bucketed by their shadows; built once, then only read (thread safe).
class MeshInsideGrid
{
public:
  explicit MeshInsideGrid(const Mesh& mesh);
  /// insideMesh(mesh, p) for the mesh the grid was built from.
  bool inside(const Mesh& mesh, const Eigen::Vector3d& p) const;
  /// The triangles a query at p tests (in ascending order).
  std::vector<std::uint32_t> candidates(const Eigen::Vector3d& p) const;

private:
  bool cell(const Eigen::Vector3d& p, std::size_t& index) const;

  Eigen::Vector3d u_, v_; ///< the plane across the ray
  double minU_ = 0.0, minV_ = 0.0, cellU_ = 1.0, cellV_ = 1.0;
  int cells_ = 1;                    ///< per side
  std::vector<std::uint32_t> start_; ///< cells_ * cells_ + 1 offsets into tris_
  std::vector<std::uint32_t> tris_;
};

} // namespace graspbox
