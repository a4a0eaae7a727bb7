#pragma once
// The fast exact hold test: is a wrench strictly inside the set the contacts can apply,
// P = { f_max sum_ij lambda_ij w_ij : lambda_ij >= 0, sum_j lambda_ij <= 1 for every contact i },
// without building the (k+1)^n-point combination hull? One small LP (docs/closure.md, and the
// proof at the top of HoldTest.cpp). P is exactly the paper's combination hull.
#include "closure/WrenchSpace.h"

#include <Eigen/Core>

#include <string>

namespace graspbox
{

struct HoldResult
{
  bool holds = false; ///< target in the interior of P
  bool inSet = false; ///< target in the closed set P
  double margin =
    0.0;              ///< t* of the LP (0 <= t* <= 1/(k+1)); > tolerance iff interior (with rank 6)
  int rank = 0;       ///< rank of the primitive wrenches (6 needed for an interior)
  int iterations = 0; ///< simplex pivots
  std::string reason; ///< why not holds; "" when it holds
};

/// Decides target (N, [force; torque/rho]) in int P. primitives: n*k columns, contact-major, unit
/// normal component (primitiveWrenches). Throws InvalidArgument on bad sizes or non-finite input.
HoldResult holdTestFast(const WrenchMatrix& primitives, int k, double f_max, const Wrench& target,
  double tolerance = 1e-9);

/// The largest s >= 0 (N) with s * direction / |direction| in P, by one LP; e.g. with the
/// direction of w_hold, s / |g| is the largest mass the grasp can carry. Returns 0 when the
/// direction is 0. Throws InvalidArgument on bad sizes.
double maxWrenchAlong(const WrenchMatrix& primitives, int k, double f_max, const Wrench& direction);

} // namespace graspbox
