#pragma once
// Closing one finger onto the object (paper Sec. IV-C): the finger's assigned joint is turned
// step by step until one of its contact links is within a tolerance of the object, with no
// penetration. Our step rule is conservative advancement: with r_max an upper bound on how far any
// point of the contact links lies from the closing joint's axis, turning the joint by d / r_max
// moves no point of them by more than d, the current distance, so a step can never pass through
// the surface; the steps shrink as the link nears the object and the loop ends once the distance
// is within the tolerance. Distances are measured on the object's convex pieces (a superset of the
// real surface, so the steps stay safe and fast) and, once the pieces are reached, on the exact
// mesh, from which the contact point and normal are taken.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "collision/CollisionWorld.h"
#include "model/RobotModel.h"

namespace graspbox {

struct CloseRequest
{
  int closingVariable = -1;       ///< q index of the joint that closes the finger
  double closingSign = 1.0;       ///< +1: increasing the joint closes the finger
  std::vector<int> contactLinks;  ///< links that may touch the object
  double contactTolerance = 2e-3; ///< m: contact when 0 < distance <= this
  int maxSteps = 200;
  bool useConvexPieces = true;    ///< coarse distances on the convex pieces (when the world has them)
};

struct CloseResult
{
  bool contact = false;
  Eigen::VectorXd q;             ///< the posture reached (the start when it never moved)
  int link = -1;                 ///< the contact link that touches
  DistanceResult distance;       ///< exact-mesh distance of that link at q
  int steps = 0;
  int queries = 0;               ///< distance queries made
  std::string reason;            ///< why no contact ("" on contact)
};

/// Closes the finger from q. The world's robot state is left at the returned posture. The start
/// posture must not have a contact link inside the object (then contact = false, "starts inside
/// the object"). Throws InvalidArgument for an out-of-range variable or link.
CloseResult closeFinger(const RobotModel& robot, CollisionWorld& world, const Eigen::VectorXd& q,
  const CloseRequest& request);

}  // namespace graspbox
