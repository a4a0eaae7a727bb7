// Surface moments of triangles and the covariance they give.
#include "geometry/SurfaceMoments.h"

namespace graspbox
{

Eigen::Matrix3d SurfaceMoments::covariance() const
{
  if (!(area > 0.0))
    return Eigen::Matrix3d::Zero();
  const Eigen::Vector3d mu = m1 / area;
  Eigen::Matrix3d cov = m2 / area - mu * mu.transpose();
  return 0.5 * (cov + cov.transpose());
}

SurfaceMoments triangleMoments(const Mesh& mesh, int t, const Eigen::Vector3d& ref)
{
  const Eigen::Vector3i& tri = mesh.triangles[t];
  const Eigen::Vector3d a = mesh.vertices[tri[0]] - ref;
  const Eigen::Vector3d b = mesh.vertices[tri[1]] - ref;
  const Eigen::Vector3d c = mesh.vertices[tri[2]] - ref;
  const Eigen::Vector3d s = a + b + c;
  SurfaceMoments m;
  m.area = 0.5 * (b - a).cross(c - a).norm();
  m.m1 = m.area * s / 3.0;
  // Exact: integral of x x^T over a triangle = A/12 (a a^T + b b^T + c c^T + s s^T).
  m.m2 = m.area / 12.0 *
    (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  return m;
}

} // namespace graspbox
