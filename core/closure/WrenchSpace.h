#pragma once
// Wrench conventions shared by every closure test (docs/closure.md, "Conventions"):
//  - contact frame U_i = [t1 t2 n_i] (contactFrame), right handed, deterministic from n_i;
//  - primitive force f_ij = n_i + mu (cos(2 pi j/k) t1 + sin(2 pi j/k) t2), j = 0..k-1
//    (unit normal component; the cone edge scaled by f_max is the largest force along it);
//  - soft-finger contacts (ContactModel::SoftFinger) add two generators per contact: the normal
//    force n_i with a torque of +-gamma about n_i (gamma = torsionalFriction, m), so a contact can
//    also apply |tau_n| <= gamma f_n about its normal;
//  - wrench of a force f at p: [f; (p - c) x f / rho], c the centre of mass, rho the torque scale;
//  - holding wrench w_hold = [-m g; 0]: what the fingers must apply to cancel gravity acting at c.
#include "closure/Contact.h"

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace graspbox
{

/// A 6-D wrench [force; torque / rho].
using Wrench = Eigen::Matrix<double, 6, 1>;
/// Wrenches as the columns of a 6 x m matrix.
using WrenchMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// Parameters of the closure problem (SI units).
struct ClosureParameters
{
  double mu = 0.5;      ///< Coulomb friction coefficient, > 0
  int k = 8;            ///< edges of each polyhedral friction cone, >= 3
  double f_max = 10.0;  ///< largest normal force of one contact, N, > 0
  double alpha = 0.5;   ///< normal semi-axis of the ellipsoid (eq. 2) as a fraction of f_max, > 0
  double delta_f = 0.1; ///< δ_f: the ellipsoid test accepts when n - f >= δ_f
  /// Point: the paper's point contact with friction. SoftFinger: also torsional friction about the
  /// normal, |tau_n| <= torsionalFriction * f_n (a fingertip pad), in every test alike.
  enum class ContactModel
  {
    Point,
    SoftFinger
  } contactModel = ContactModel::Point;
  double torsionalFriction = 0.005; ///< gamma of SoftFinger, m (> 0): torque per newton of f_n
  double rho = 0.0; ///< torque scale rho (m); 0: the largest distance from c to a contact
  Eigen::Vector3d centerOfMass = Eigen::Vector3d::Zero();     ///< c, metres
  double mass = 0.5;                                          ///< kg, >= 0
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81); ///< m/s^2
  /// How "holds" is decided (the final test of eq. 4-5): FastExact = the LP hold test
  /// (HoldTest.h); CombinationHull = the paper's hull of the (k+1)^n combinations (slow, same
  /// verdict). Independent of forceClosureTest.
  enum class FinalTest
  {
    FastExact,
    CombinationHull
  } finalTest = FinalTest::FastExact;
  /// How force closure and the epsilon are decided: ExpandingPolytope = the exact
  /// expanding-polytope search (ExpandingPolytope.h); UnionHull = qhull's hull of the n*k
  /// primitive wrenches (WrenchHull.h), the reference. Same verdicts, same epsilon.
  enum class ForceClosureTest
  {
    ExpandingPolytope,
    UnionHull
  } forceClosureTest = ForceClosureTest::ExpandingPolytope;
  /// Decide "holds" (the LP, tens of microseconds) before force closure and epsilon, and skip
  /// those when it fails: the verdict `closed` is the same, only a rejected set's epsilon is not
  /// computed (reported 0, with the reason). The search sets this; the default evaluates all.
  bool stopAtFirstFailure = false;
  /// Also require the sphere aggregate (the "sphere" of Sec. IV-A-1) to pass the δ_f margin.
  bool sphereInEllipsoidTest = false;
  /// Reciprocal condition number of G U^-1 G^T below which the ellipsoid test says "singular".
  double rcondThreshold = 1e-9;
  /// "Strictly inside": distances and LP margins, in units of f_max, must exceed this.
  double interiorTolerance = 1e-9;
  /// The combination hull is refused (verdict "not evaluated") above this many points.
  std::size_t maxCombinationPoints = 10000;
};

/// Contact frame U = [t1 t2 n] of a unit inward normal n: t1 is the unit projection, orthogonal to
/// n, of the coordinate axis along which |n| is smallest (the first such axis on ties), and
/// t2 = n x t1, so U is a rotation (det +1). Throws InvalidArgument for a zero or non-finite n
/// (n is normalised first).
Eigen::Matrix3d contactFrame(const Eigen::Vector3d& n);

/// Throws InvalidArgument when a parameter is outside its contract or a contact has a zero or
/// non-finite position/normal. Does not require a number of contacts.
void validateClosureInput(const std::vector<Contact>& contacts, const ClosureParameters& params);

/// The torque scale: params.rho when > 0, else the largest |p_i - c| over the contacts
/// (0 when there are no contacts or all lie at c).
double effectiveRho(const std::vector<Contact>& contacts, const ClosureParameters& params);

/// The wrench [f; (p - c) x f / rho] of force f applied at p.
Wrench wrenchOf(
  const Eigen::Vector3d& p, const Eigen::Vector3d& f, const Eigen::Vector3d& c, double rho);

/// Generators per contact: k (Point) or k + 2 (SoftFinger: the two torsion generators last).
int generatorsPerContact(const ClosureParameters& params);

/// The n*g primitive wrenches w_ij of unit normal component (multiply by f_max for newtons),
/// g = generatorsPerContact; column i*g + j is contact i, generator j. rho > 0.
WrenchMatrix primitiveWrenches(
  const std::vector<Contact>& contacts, const ClosureParameters& params, double rho);

/// w_hold = [-mass * gravity; 0] (N; the torque part is 0 because gravity acts at c).
Wrench holdingWrench(const ClosureParameters& params);

/// Rank of the columns of W (singular values above 1e-9 times the largest one; 0 for W = 0).
int wrenchRank(const WrenchMatrix& W);

/// Why conv(primitives) has no interior point at the origin because it is flat: "" when the
/// columns span 6 dimensions linearly and affinely, else the reason ("not force closure: ..."):
/// a linear rank below 6 (e.g. two opposite contacts leave the torque about their line), or an
/// affine rank below 6 (every column on one hyperplane that misses the origin).
std::string flatWrenchSetReason(const WrenchMatrix& primitives);

} // namespace graspbox
