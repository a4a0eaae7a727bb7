#pragma once
// The axes of an OCP (paper Sec. III-A): the eigenvectors of the surface's area-weighted
// covariance, with the mesh-frame rule where eigenvalues coincide (docs/geometry.md).
#include <Eigen/Core>

namespace graspbox
{

struct PcaAxes
{
  /// Columns by decreasing eigenvalue; not yet in computeOcp's canonical order and signs (which
  /// sort the axes by the box's extents afterwards).
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  /// The eigenvalue gaps (lambda_1 - lambda_0, lambda_2 - lambda_1; ascending eigenvalues) relative
  /// to the largest. Eigenvalues within 1e-7 of the largest count as equal: where two or three
  /// coincide (a body of revolution, a cube), the axes of that eigenspace come from the mesh
  /// frame's axes. Near that rule, or just above it, the axes depend on rounding.
  Eigen::Vector2d gaps = Eigen::Vector2d::Zero();
};

/// The axes for a symmetric covariance matrix (m^2).
PcaAxes pcaAxesOf(const Eigen::Matrix3d& cov);

} // namespace graspbox
