#include "path/TimeParameterization.h"

#include "util/Error.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace graspbox
{

namespace
{

void checkOptions(const TimingOptions& o)
{
  if (!(o.defaultVelocity > 0.0) || !std::isfinite(o.defaultVelocity))
    throw InvalidArgument("timing: defaultVelocity must be > 0");
  if (!(o.velocityScale > 0.0) || o.velocityScale > 1.0)
    throw InvalidArgument("timing: velocityScale must be in (0, 1]");
  if (!(o.pathAcceleration > 0.0) || !std::isfinite(o.pathAcceleration))
    throw InvalidArgument("timing: pathAcceleration must be > 0");
}

// Time at which a rest-to-rest trapezoid (peak speed 1, acceleration a) over total length S has
// covered s.
double trapezoidTime(double s, double S, double a)
{
  s = std::clamp(s, 0.0, S);
  if (S <= 0.0)
    return 0.0;
  const double sAcc = 0.5 / a; // distance to reach speed 1
  if (S >= 2.0 * sAcc)
  {
    const double T = S + 1.0 / a;
    if (s <= sAcc)
      return std::sqrt(2.0 * s / a);
    if (s <= S - sAcc)
      return 1.0 / a + (s - sAcc);
    return T - std::sqrt(2.0 * (S - s) / a);
  }
  const double T = 2.0 * std::sqrt(S / a);
  if (s <= 0.5 * S)
    return std::sqrt(2.0 * s / a);
  return T - std::sqrt(2.0 * (S - s) / a);
}

} // namespace

Eigen::VectorXd velocityLimits(const RobotModel& robot, const TimingOptions& options)
{
  checkOptions(options);
  Eigen::VectorXd v(robot.dof());
  for (int i = 0; i < robot.dof(); ++i)
  {
    const double limit = robot.joint(robot.variableJoint(i)).velocity;
    v[i] = (limit > 0.0 ? limit : options.defaultVelocity) * options.velocityScale;
  }
  return v;
}

std::vector<TrajectoryPoint> timeParameterize(const RobotModel& robot,
  const std::vector<std::vector<Eigen::VectorXd>>& segments, const TimingOptions& options)
{
  const Eigen::VectorXd vmax = velocityLimits(robot, options);
  std::vector<TrajectoryPoint> out;
  double t0 = 0.0;
  for (const auto& segment : segments)
  {
    std::vector<const Eigen::VectorXd*> points;
    for (const auto& q : segment)
    {
      if (q.size() != robot.dof() || !q.allFinite())
        throw InvalidArgument("timing: joint vector of size " + std::to_string(q.size()) +
          " (expected " + std::to_string(robot.dof()) + ") or not finite");
      points.push_back(&q);
    }
    if (points.empty())
      continue;
    std::size_t first = 0;
    if (!out.empty() && (out.back().q - *points[0]).cwiseAbs().maxCoeff() == 0.0)
      first = 1;
    // Path parameter at each point.
    std::vector<double> s(points.size(), 0.0);
    for (std::size_t k = 1; k < points.size(); ++k)
      s[k] = s[k - 1] + ((*points[k] - *points[k - 1]).cwiseAbs().cwiseQuotient(vmax)).maxCoeff();
    const double S = s.back();
    for (std::size_t k = first; k < points.size(); ++k)
      out.push_back({ t0 + trapezoidTime(s[k], S, options.pathAcceleration), *points[k] });
    t0 += trapezoidTime(S, S, options.pathAcceleration);
  }
  return out;
}

} // namespace graspbox
