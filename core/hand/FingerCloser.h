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
#include "collision/CollisionWorld.h"
#include "model/RobotModel.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace graspbox
{

struct CloseRequest
{
  int closingVariable = -1;       ///< q index of the joint that closes the finger
  double closingSign = 1.0;       ///< +1: increasing the joint closes the finger
  std::vector<int> contactLinks;  ///< links that may touch the object
  double contactTolerance = 2e-3; ///< m: contact when 0 < distance <= this
  int maxSteps = 200;
  bool useConvexPieces = true; ///< coarse distances on the convex pieces (when the world has them)
  /// When the closing joint alone cannot free a contact link that starts inside the object, the
  /// finger's variables are blended towards these values (a whole posture; only `fingerVariables`
  /// are used) in tenths until it is free. Empty: no such fallback.
  Eigen::VectorXd openPosture;
  std::vector<int> fingerVariables;
  /// Other links of the finger: the start counts as free only when none of them touches the
  /// object either (then the blend towards openPosture is used too).
  std::vector<int> fingerLinks;
};

struct CloseResult
{
  bool contact = false;
  Eigen::VectorXd q;       ///< the posture reached (the start when it never moved)
  int link = -1;           ///< the contact link that touches
  DistanceResult distance; ///< exact-mesh distance of that link at q
  int steps = 0;
  int queries = 0;    ///< distance queries made
  std::string reason; ///< why no contact ("" on contact)
};

/// Closes the finger from q. The world's robot state is left at the returned posture. When a
/// contact link starts inside the object the finger is first opened (0.05 rad steps, at most 40)
/// until it is free. Throws InvalidArgument for an out-of-range variable or link.
CloseResult closeFinger(const RobotModel& robot, CollisionWorld& world, const Eigen::VectorXd& q,
  const CloseRequest& request);

} // namespace graspbox
