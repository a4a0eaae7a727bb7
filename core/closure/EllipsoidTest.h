#pragma once
// The quick force-closure test of Sec. IV-A-1 (eq. 2-3): each contact's friction cone replaced by
// an ellipsoid centred at f_max n_i with semi-axes mu f_max (tangential) and alpha f_max (normal),
// and the n per-contact conditions relaxed to their sum (docs/closure.md).
#include "closure/Contact.h"
#include "closure/WrenchSpace.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace graspbox
{

struct EllipsoidResult
{
  double value = 0.0; ///< n - f; the test asks value >= δ_f
  double f = 0.0;     ///< f(p_1..p_n) of eq. 3 (0 when singular)
  bool ok = false;    ///< value >= δ_f (and the sphere too when asked) and G U^-1 G^T regular
  double rcond = 0.0; ///< reciprocal condition number of G U^-1 G^T (smallest/largest eigenvalue)
  double sphereValue = 0.0; ///< n - w^T (G G^T)^-1 w / f_max^2 (the sphere |f_i| <= f_max)
  std::string reason;       ///< why not ok; "" when ok
};

/// The grasp matrix G = [I ... I; gamma [p_1 - c]x ... gamma [p_n - c]x] (6 x 3n).
Eigen::MatrixXd graspMatrix(
  const std::vector<Contact>& contacts, const Eigen::Vector3d& c, double gamma);

/// Evaluates eq. 3, f = (w - f_max G N)^T (G U^-1 G^T)^-1 (w - f_max G N) with gamma = 1/rho,
/// U^-1 = blockdiag(U_i S^-1 U_i^T), S^-1 = diag((mu f_max)^2, (mu f_max)^2, (alpha f_max)^2).
/// f equals the minimum over contact forces with G f = w of sum_i (f_i - f_max n_i)^T U_i S U_i^T
/// (f_i - f_max n_i). w is the wrench the fingers must apply in the same convention as G f,
/// [force; torque / rho] (e.g. holdingWrench). Fewer than two contacts or
/// rcond < params.rcondThreshold give ok = false with the reason. Throws InvalidArgument on invalid
/// input or rho <= 0.
EllipsoidResult ellipsoidTest(const std::vector<Contact>& contacts, const ClosureParameters& params,
  const Wrench& w, double rho);

} // namespace graspbox
