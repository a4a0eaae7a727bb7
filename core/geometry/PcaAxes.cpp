// The OCP's PCA axes from an area-weighted covariance, with the rule for coinciding eigenvalues.
#include "geometry/PcaAxes.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <limits>

namespace graspbox
{

namespace
{

/// The unit vector of the plane with normal n closest to a mesh-frame axis (x, then y, then z on a
/// tie).
Eigen::Vector3d worldAxisInPlane(const Eigen::Vector3d& n)
{
  Eigen::Vector3d best = Eigen::Vector3d::Zero();
  double bestNorm = -1.0;
  for (int k = 0; k < 3; ++k)
  {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(k);
    const Eigen::Vector3d p = e - e.dot(n) * n;
    if (p.norm() > bestNorm + 1e-12)
    {
      bestNorm = p.norm();
      best = p;
    }
  }
  return best.normalized();
}

} // namespace

PcaAxes pcaAxesOf(const Eigen::Matrix3d& cov)
{
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  const Eigen::Vector3d lam = es.eigenvalues(); // ascending
  const Eigen::Matrix3d V = es.eigenvectors();
  const double eps = 1e-7 * std::max(lam[2], 0.0);
  PcaAxes out;
  Eigen::Matrix3d& axes = out.axes; // columns by decreasing eigenvalue
  if (lam[2] - lam[0] <= eps)
  {
    axes.setIdentity(); // isotropic (a cube, a sphere): the mesh frame
  }
  else if (lam[1] - lam[0] <= eps)
  {
    // One distinct large eigenvalue (a long cylinder): the cross-section's axes are free.
    const Eigen::Vector3d u = V.col(2);
    const Eigen::Vector3d w = worldAxisInPlane(u);
    axes.col(0) = u;
    axes.col(1) = w;
    axes.col(2) = u.cross(w);
  }
  else if (lam[2] - lam[1] <= eps)
  {
    // One distinct small eigenvalue (a disc): the axes in its plane are free.
    const Eigen::Vector3d u = V.col(0);
    const Eigen::Vector3d w = worldAxisInPlane(u);
    axes.col(0) = w;
    axes.col(1) = u.cross(w);
    axes.col(2) = u;
  }
  else
  {
    axes.col(0) = V.col(2);
    axes.col(1) = V.col(1);
    axes.col(2) = V.col(0);
  }
  const double scale = std::max(lam[2], std::numeric_limits<double>::min());
  out.gaps = Eigen::Vector2d(lam[1] - lam[0], lam[2] - lam[1]) / scale;
  return out;
}

} // namespace graspbox
