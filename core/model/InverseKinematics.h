#pragma once
// Numerical inverse kinematics of one tip point of a RobotModel: damped least squares with
// adaptive (Levenberg-Marquardt) damping, joint-limit clamping after every step and random
// restarts. Request in, result out; never throws for an unreachable target (success = false).
#include "model/RobotModel.h"
#include "util/Random.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace graspbox
{

struct IkRequest
{
  int tipLink = -1;                                         ///< link whose point is placed
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity(); ///< world pose wanted for the tip frame
  /// Variables that may move (indices into q). Must be non-mimic variables; mimic variables that
  /// follow them move along. Empty: every independent variable between the root and tipLink.
  std::vector<int> variables;
  /// The point placed at target.translation(), in the tip link frame (m). The orientation goal is
  /// the tip link's rotation equal to target.linear().
  Eigen::Vector3d pointInTip = Eigen::Vector3d::Zero();
  bool positionOnly = false;          ///< ignore the orientation (fingertip IK)
  int maxIterations = 100;            ///< per attempt (>= 1)
  int restarts = 8;                   ///< extra attempts from random values within limits (>= 0)
  double positionTolerance = 1e-4;    ///< m
  double orientationTolerance = 1e-3; ///< rad (angle of the rotation error)
  double damping = 1e-2;              ///< initial damping lambda of the DLS step (> 0)
};

struct IkResult
{
  bool success = false;
  /// The best joint vector found (clamped into the limits, mimic variables derived); the seed's
  /// values for the variables that may not move.
  Eigen::VectorXd q;
  double positionError = 0.0;    ///< m, of the returned q
  double orientationError = 0.0; ///< rad, of the returned q (0 in position-only mode)
  int iterations = 0;            ///< total over all attempts
  /// "" on success; else one line: the attempts made and how far the best one is from the target.
  std::string reason;
};

/// Solves for q with the tip point at the target (and the tip orientation, unless positionOnly).
/// The first attempt starts from the seed (clamped, mimic applied); each restart draws the moving
/// variables uniformly within their limits from `rng` (continuous joints in [-pi, pi)), so equal
/// seeds and generators give equal results. At most (1 + restarts) * maxIterations iterations.
/// Continuous joints of the result are wrapped into [-pi, pi).
/// Throws InvalidArgument on a bad seed size, tip link, variable index, mimic variable in
/// `variables`, or non-positive maxIterations/damping.
IkResult solveIk(
  const RobotModel& model, const Eigen::VectorXd& seed, const IkRequest& request, Random& rng);

} // namespace graspbox
