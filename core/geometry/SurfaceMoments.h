#pragma once
// Area, first and second surface moments of triangles: what an OCP's covariance is made of
// (surfaceCovariance) and what the automatic split's sweep sums by prefix (CutSweep).
#include "geometry/Mesh.h"

#include <Eigen/Core>

namespace graspbox
{

/// Surface moments of a set of triangles about a fixed reference point: area, first moment and
/// second moment (the exact integrals over the triangles, as surfaceCovariance sums them).
struct SurfaceMoments
{
  double area = 0.0;
  Eigen::Vector3d m1 = Eigen::Vector3d::Zero();
  Eigen::Matrix3d m2 = Eigen::Matrix3d::Zero();

  SurfaceMoments& operator+=(const SurfaceMoments& o)
  {
    area += o.area;
    m1 += o.m1;
    m2 += o.m2;
    return *this;
  }
  SurfaceMoments& operator-=(const SurfaceMoments& o)
  {
    area -= o.area;
    m1 -= o.m1;
    m2 -= o.m2;
    return *this;
  }
  /// The area-weighted covariance (zero area: the zero matrix).
  Eigen::Matrix3d covariance() const;
};

/// Triangle t's moments about `ref`.
SurfaceMoments triangleMoments(const Mesh& mesh, int t, const Eigen::Vector3d& ref);

} // namespace graspbox
