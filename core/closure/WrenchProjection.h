#pragma once
// A 3-D view of the wrench set the contacts can apply (paper Fig. 10(d)): the force part or the
// torque part of the set {sum_i f_max sum_j λ_ij w_ij : λ_ij >= 0, sum_j λ_ij <= 1} (each contact's
// force in its polyhedral cone with normal component at most f_max), projected onto three of the
// six wrench coordinates, as a convex mesh, with the holding wrench w_hold projected the same way.
#include "closure/Contact.h"
#include "closure/WrenchSpace.h"
#include "geometry/Mesh.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace graspbox
{

enum class WrenchSubspace
{
  Force, ///< rows 0-2: newtons
  Torque ///< rows 3-5: torque / rho, newtons
};

struct WrenchProjection
{
  bool valid = false;
  std::string reason; ///< why not valid (flat set, too few contacts)
  Mesh hull;          ///< the projected set's convex hull (closed, outward wound)
  Eigen::Vector3d holding = Eigen::Vector3d::Zero(); ///< w_hold projected
};

/// The projection is the Minkowski sum of the contacts' projected sets conv{0, f_max w_i1 ..
/// f_max w_ik}, built one contact at a time (keeping only hull vertices), so it is exact and stays
/// small. Throws InvalidArgument for invalid contacts or parameters (validateClosureInput).
WrenchProjection projectWrenchSet(
  const std::vector<Contact>& contacts, const ClosureParameters& params, WrenchSubspace subspace);

} // namespace graspbox
