#pragma once
// Time parameterisation of a joint path within per-joint velocity limits (docs/path.md, "Timing").
//
// Each segment is a polyline in joint space traversed from rest to rest. Its path parameter s
// advances by Δs = max_j |Δq_j| / v_j over a piece (v_j the joint's velocity limit times
// velocityScale), so that ds/dt = 1 is the fastest speed at which no joint exceeds its limit; s(t)
// follows a trapezoidal profile with ds/dt <= 1 and |d²s/dt²| <= pathAcceleration. Within a piece
// every joint moves in proportion to s, so |dq_j/dt| <= v_j everywhere (mimic joints included, as
// they are entries of q). The corners between pieces are not smoothed.
#include "model/RobotModel.h"

#include <Eigen/Core>

#include <vector>

namespace graspbox
{

struct TrajectoryPoint
{
  double t = 0.0;    ///< s from the start of the trajectory
  Eigen::VectorXd q; ///< every joint, mimic joints derived
};

struct TimingOptions
{
  double defaultVelocity = 1.0;  ///< rad/s (m/s) for joints whose URDF limit is 0 (> 0)
  double velocityScale = 1.0;    ///< fraction of the limits used, in (0, 1]
  double pathAcceleration = 4.0; ///< 1/s² of the path parameter (> 0); 4: full speed after 0.25 s
};

/// The velocity limit used for each variable: the URDF's, or defaultVelocity when that is 0,
/// times velocityScale. Throws InvalidArgument on bad options.
Eigen::VectorXd velocityLimits(const RobotModel& robot, const TimingOptions& options);

/// Times the points of consecutive segments (each a list of joint vectors), every segment from rest
/// to rest, the next starting when the previous one ends. A segment's first point is dropped when
/// it equals the previous segment's last one. Throws InvalidArgument on a wrong vector size or bad
/// options.
std::vector<TrajectoryPoint> timeParameterize(const RobotModel& robot,
  const std::vector<std::vector<Eigen::VectorXd>>& segments, const TimingOptions& options = {});

} // namespace graspbox
