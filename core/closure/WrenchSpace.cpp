#include "closure/WrenchSpace.h"

#include "util/Error.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <cmath>
#include <string>

namespace graspbox
{
namespace
{
bool finite(const Eigen::Vector3d& v)
{
  return v.allFinite();
}

void require(bool condition, const std::string& message)
{
  if (!condition)
    throw InvalidArgument("closure: " + message);
}
} // namespace

Eigen::Matrix3d contactFrame(const Eigen::Vector3d& nIn)
{
  require(finite(nIn), "contact normal is not finite");
  const double len = nIn.norm();
  require(len > 1e-12, "contact normal is zero");
  const Eigen::Vector3d n = nIn / len;
  int axis = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(n[i]) < std::abs(n[axis]))
      axis = i;
  const Eigen::Vector3d a = Eigen::Vector3d::Unit(axis);
  const Eigen::Vector3d t1 = (a - a.dot(n) * n).normalized();
  const Eigen::Vector3d t2 = n.cross(t1);
  Eigen::Matrix3d U;
  U.col(0) = t1;
  U.col(1) = t2;
  U.col(2) = n;
  return U;
}

void validateClosureInput(const std::vector<Contact>& contacts, const ClosureParameters& p)
{
  require(std::isfinite(p.mu) && p.mu > 0.0, "mu must be > 0 and finite");
  require(p.k >= 3 && p.k <= 64, "k must be in [3, 64]");
  require(std::isfinite(p.f_max) && p.f_max > 0.0, "f_max must be > 0 and finite");
  require(std::isfinite(p.alpha) && p.alpha > 0.0, "alpha must be > 0 and finite");
  require(std::isfinite(p.delta_f), "delta_f must be finite");
  require(p.contactModel == ClosureParameters::ContactModel::Point ||
      (std::isfinite(p.torsionalFriction) && p.torsionalFriction > 0.0),
    "torsional friction (gamma) must be > 0 and finite for soft-finger contacts");
  require(std::isfinite(p.rho) && p.rho >= 0.0, "rho must be >= 0 and finite (0: default rule)");
  require(finite(p.centerOfMass), "center of mass is not finite");
  require(std::isfinite(p.mass) && p.mass >= 0.0, "mass must be >= 0 and finite");
  require(finite(p.gravity), "gravity is not finite");
  require(
    std::isfinite(p.rcondThreshold) && p.rcondThreshold >= 0.0, "rcond threshold must be >= 0");
  require(std::isfinite(p.interiorTolerance) && p.interiorTolerance >= 0.0,
    "interior tolerance must be >= 0");
  for (std::size_t i = 0; i < contacts.size(); ++i)
  {
    const std::string which = "contact " + std::to_string(i) + ": ";
    require(finite(contacts[i].position), which + "position is not finite");
    require(finite(contacts[i].normal), which + "normal is not finite");
    require(contacts[i].normal.norm() > 1e-12, which + "normal is zero");
  }
}

double effectiveRho(const std::vector<Contact>& contacts, const ClosureParameters& params)
{
  if (params.rho > 0.0)
    return params.rho;
  double r = 0.0;
  for (const Contact& c : contacts)
    r = std::max(r, (c.position - params.centerOfMass).norm());
  return r;
}

Wrench wrenchOf(
  const Eigen::Vector3d& p, const Eigen::Vector3d& f, const Eigen::Vector3d& c, double rho)
{
  Wrench w;
  w.head<3>() = f;
  w.tail<3>() = (p - c).cross(f) / rho;
  return w;
}

WrenchMatrix primitiveWrenches(
  const std::vector<Contact>& contacts, const ClosureParameters& params, double rho)
{
  require(rho > 0.0 && std::isfinite(rho), "rho must be > 0");
  require(params.k >= 3, "k must be >= 3");
  const int k = params.k;
  const int g = generatorsPerContact(params);
  WrenchMatrix W(6, static_cast<Eigen::Index>(contacts.size()) * g);
  for (std::size_t i = 0; i < contacts.size(); ++i)
  {
    const Eigen::Matrix3d U = contactFrame(contacts[i].normal);
    const Eigen::Index first = static_cast<Eigen::Index>(i) * g;
    for (int j = 0; j < k; ++j)
    {
      const double theta = 2.0 * M_PI * j / k;
      const Eigen::Vector3d f =
        U.col(2) + params.mu * (std::cos(theta) * U.col(0) + std::sin(theta) * U.col(1));
      W.col(first + j) = wrenchOf(contacts[i].position, f, params.centerOfMass, rho);
    }
    if (g == k)
      continue;
    // Soft finger: the normal force with a torsion of +-gamma f_n about the normal.
    const Wrench normal = wrenchOf(contacts[i].position, U.col(2), params.centerOfMass, rho);
    for (int s = 0; s < 2; ++s)
    {
      W.col(first + k + s) = normal;
      W.col(first + k + s).tail<3>() +=
        (s == 0 ? 1.0 : -1.0) * params.torsionalFriction * U.col(2) / rho;
    }
  }
  return W;
}

int generatorsPerContact(const ClosureParameters& params)
{
  return params.contactModel == ClosureParameters::ContactModel::SoftFinger ? params.k + 2
                                                                            : params.k;
}

Wrench holdingWrench(const ClosureParameters& params)
{
  Wrench w = Wrench::Zero();
  w.head<3>() = -params.mass * params.gravity;
  return w;
}

int wrenchRank(const WrenchMatrix& W)
{
  if (W.cols() == 0)
    return 0;
  // The singular values of W are the square roots of the eigenvalues of the 6x6 W W^T; the SVD of
  // W itself is taken for accuracy (W has few columns).
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(W);
  const auto& s = svd.singularValues();
  if (s.size() == 0 || s[0] <= 0.0)
    return 0;
  int r = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i)
    if (s[i] > 1e-9 * s[0])
      ++r;
  return r;
}

std::string flatWrenchSetReason(const WrenchMatrix& primitives)
{
  // The centred columns lie in the span of the columns, so affine rank 6 implies linear rank 6:
  // one decomposition settles the usual, full case.
  const WrenchMatrix centred = primitives.colwise() - primitives.rowwise().mean();
  if (wrenchRank(centred) == 6)
    return "";
  const int rank = wrenchRank(primitives);
  if (rank < 6)
    return "not force closure: the primitive wrenches span only " + std::to_string(rank) +
      " of 6 dimensions";
  // Linear rank 6 but affine rank 5: all points on one hyperplane that misses the origin (e.g.
  // every contact pushing along the same normal), so the origin is outside; qhull would only say
  // "flat".
  return "not force closure: the primitive wrenches lie in a hyperplane that misses the origin";
}

} // namespace graspbox
