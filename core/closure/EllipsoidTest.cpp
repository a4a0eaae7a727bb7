#include "closure/EllipsoidTest.h"

#include "util/Error.h"
#include "util/Format.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <sstream>

namespace graspbox
{
namespace
{
Eigen::Matrix3d skew(const Eigen::Vector3d& p)
{
  Eigen::Matrix3d m;
  m << 0.0, -p.z(), p.y(), p.z(), 0.0, -p.x(), -p.y(), p.x(), 0.0;
  return m;
}

} // namespace

Eigen::MatrixXd graspMatrix(
  const std::vector<Contact>& contacts, const Eigen::Vector3d& c, double gamma)
{
  const Eigen::Index n = static_cast<Eigen::Index>(contacts.size());
  Eigen::MatrixXd G(6, 3 * n);
  for (Eigen::Index i = 0; i < n; ++i)
  {
    G.block<3, 3>(0, 3 * i).setIdentity();
    G.block<3, 3>(3, 3 * i) = gamma * skew(contacts[static_cast<std::size_t>(i)].position - c);
  }
  return G;
}

EllipsoidResult ellipsoidTest(const std::vector<Contact>& contacts, const ClosureParameters& params,
  const Wrench& w, double rho)
{
  validateClosureInput(contacts, params);
  if (!(rho > 0.0) || !std::isfinite(rho))
    throw InvalidArgument("closure: rho must be > 0");
  if (!w.allFinite())
    throw InvalidArgument("closure: wrench is not finite");
  EllipsoidResult r;
  const std::size_t n = contacts.size();
  if (n < 2)
  {
    r.value = -1.0;
    r.reason = "ellipsoid: fewer than two contacts";
    return r;
  }
  const double fm = params.f_max;
  const Eigen::MatrixXd G = graspMatrix(contacts, params.centerOfMass, 1.0 / rho);
  // U^-1 = blockdiag(U_i S^-1 U_i^T); G U^-1 G^T accumulated block by block, as are G N.
  const Eigen::Vector3d sInv(
    std::pow(params.mu * fm, 2), std::pow(params.mu * fm, 2), std::pow(params.alpha * fm, 2));
  const bool soft = params.contactModel == ClosureParameters::ContactModel::SoftFinger;
  Eigen::Matrix<double, 6, 6> M = Eigen::Matrix<double, 6, 6>::Zero();
  Wrench GN = Wrench::Zero();
  for (std::size_t i = 0; i < n; ++i)
  {
    const Eigen::Matrix3d U = contactFrame(contacts[i].normal);
    const Eigen::Matrix3d Ai = U * sInv.asDiagonal() * U.transpose();
    const auto Gi = G.middleCols<3>(3 * static_cast<Eigen::Index>(i));
    M.noalias() += Gi * Ai * Gi.transpose();
    GN.noalias() += Gi * U.col(2);
    if (soft)
    {
      // The torsion about n_i, a fourth force component with semi-axis gamma f_max (centre 0):
      // its column of the grasp matrix is [0; n_i / rho].
      Wrench gt = Wrench::Zero();
      gt.tail<3>() = U.col(2) / rho;
      M.noalias() += std::pow(params.torsionalFriction * fm, 2) * gt * gt.transpose();
    }
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(M, Eigen::EigenvaluesOnly);
  const double lmax = eig.eigenvalues().maxCoeff();
  const double lmin = eig.eigenvalues().minCoeff();
  r.rcond = lmax > 0.0 ? std::max(0.0, lmin) / lmax : 0.0;
  if (!(r.rcond >= params.rcondThreshold))
  {
    r.value = -1.0;
    r.reason = "ellipsoid: G U^-1 G^T is singular (reciprocal condition number " +
      formatNumber(r.rcond, 6) + " < " + formatNumber(params.rcondThreshold, 6) +
      "; fewer than three non-collinear contacts?)";
    return r;
  }
  const Wrench res = w - fm * GN;
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(M);
  r.f = res.dot(ldlt.solve(res));
  r.value = static_cast<double>(n) - r.f;
  // The sphere |f_i| <= f_max "in the same fashion": min over G f = w of sum |f_i|^2 / f_max^2.
  const Eigen::Matrix<double, 6, 6> GGt = G * G.transpose();
  r.sphereValue = static_cast<double>(n) - w.dot(GGt.ldlt().solve(w)) / (fm * fm);
  const bool ellipsoidOk = r.value >= params.delta_f;
  const bool sphereOk = !params.sphereInEllipsoidTest || r.sphereValue >= params.delta_f;
  r.ok = ellipsoidOk && sphereOk;
  if (!ellipsoidOk)
    r.reason = "ellipsoid: n - f = " + formatNumber(r.value, 6) +
      " < delta_f = " + formatNumber(params.delta_f, 6);
  else if (!sphereOk)
    r.reason = "ellipsoid: sphere n - f_s = " + formatNumber(r.sphereValue, 6) +
      " < delta_f = " + formatNumber(params.delta_f, 6);
  return r;
}

} // namespace graspbox
