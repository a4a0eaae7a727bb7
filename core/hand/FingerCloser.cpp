#include "hand/FingerCloser.h"

#include "model/Kinematics.h"
#include "util/Error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace graspbox
{

namespace
{

/// Upper bound on the distance of any point of the links' collision geometry from the axis of
/// `joint` at the given link poses.
double leverArm(const RobotModel& robot, const std::vector<Eigen::Isometry3d>& poses, int joint,
  const std::vector<int>& links)
{
  const Joint& j = robot.joint(joint);
  const Eigen::Isometry3d jointFrame = poses[j.parentLink] * j.origin;
  const Eigen::Vector3d axisPoint = jointFrame.translation();
  const Eigen::Vector3d axis = (jointFrame.linear() * j.axis).normalized();
  double r = 0.0;
  for (int l : links)
    for (const Geometry& g : robot.link(l).collisions)
    {
      const Mesh m = g.toMesh();
      for (const auto& v : m.vertices)
      {
        const Eigen::Vector3d p = poses[l] * (g.origin * v) - axisPoint;
        r = std::max(r, (p - axis * axis.dot(p)).norm());
      }
    }
  return r;
}

struct Nearest
{
  double distance = std::numeric_limits<double>::infinity();
  int link = -1;
  DistanceResult result;
};

DistanceResult measure(const CollisionWorld& world, int link, bool convex, int& queries,
  double upTo = std::numeric_limits<double>::infinity())
{
  DistanceRequest req;
  req.useConvexPieces = convex;
  req.exactUpTo = upTo;
  ++queries;
  return world.linkObjectDistance(link, req);
}

/// The nearest of the links (the first of them on a tie). A scan that only asks whether any link
/// touches (`touching` given) tries the link that touched last first and ends at the first that
/// touches: while a finger is opened step by step, that one usually still does. When none
/// touches, the answer is the nearest as without it.
Nearest nearest(const CollisionWorld& world, const std::vector<int>& links, bool convex,
  int& queries, int* touching = nullptr, double upTo = std::numeric_limits<double>::infinity())
{
  Nearest n;
  int nearestAt = -1;
  const int first = touching && *touching >= 0 ? *touching : 0;
  const int count = static_cast<int>(links.size());
  for (int k = 0; k < count; ++k)
  {
    const int i = (first + k) % count;
    const DistanceResult r = measure(world, links[i], convex, queries, upTo);
    if (!r.valid())
      continue;
    if (r.distance < n.distance || (r.distance == n.distance && i < nearestAt))
    {
      n.distance = r.distance;
      n.link = links[i];
      n.result = r;
      nearestAt = i;
    }
    if (touching && !(r.distance > 0.0))
    {
      *touching = i;
      return n;
    }
  }
  return n;
}

/// The nearest of the links on the exact mesh, as nearest(). When the convex pieces enclose the
/// mesh, a link's distance to them bounds its distance to the mesh from below: the links are
/// measured on the mesh in the order of their bounds, and once a bound exceeds the nearest mesh
/// distance found the rest are skipped (the same answer with fewer mesh queries, which cost ten
/// times the pieces' on a scanned object).
Nearest nearestOnMesh(
  const CollisionWorld& world, const std::vector<int>& links, double upTo, int& queries)
{
  if (!world.collisionModel().objectPiecesEncloseMesh())
    return nearest(world, links, false, queries, nullptr, upTo);
  std::vector<std::pair<double, int>> bounds;
  for (int i = 0; i < static_cast<int>(links.size()); ++i)
  {
    const DistanceResult r = measure(world, links[i], true, queries);
    bounds.emplace_back(r.valid() ? r.distance : -std::numeric_limits<double>::infinity(), i);
  }
  std::sort(bounds.begin(), bounds.end());
  constexpr double kHullSlack = 1e-9; // m: a hull's facets may pass this close inside its points
  Nearest n;
  int nearestAt = -1;
  for (const auto& [bound, i] : bounds)
  {
    if (bound - kHullSlack > n.distance)
      break;
    // Exactly only up to the nearest found: a farther link comes back beyond it, unused.
    const DistanceResult r = measure(world, links[i], false, queries, std::min(upTo, n.distance));
    if (r.valid() &&
      (r.distance < n.distance || (r.distance == n.distance && !r.beyond && i < nearestAt)))
    {
      n.distance = r.distance;
      n.link = links[i];
      n.result = r;
      nearestAt = i;
    }
  }
  return n;
}

/// The nearest of the links on the exact mesh, for links known to be outside the object (the
/// closing loop, after the start was checked). When the object's surface cover bounds every link
/// beyond the tolerance, no contact is possible at this posture: the nearest bound stands in for
/// the distance, which keeps the next step conservative, and no mesh is measured. Grazing
/// closings (the tip passing a rim or a handle) then cost no mesh query at all.
Nearest nearestExact(
  const CollisionWorld& world, const std::vector<int>& links, double tol, double upTo, int& queries)
{
  const CollisionModel& model = world.collisionModel();
  if (!model.objectHasSurfaceCover())
    return nearestOnMesh(world, links, upTo, queries);
  Nearest bound;
  for (int l : links)
  {
    ++queries;
    const double d = model.linkObjectSurfaceBound(world.linkPoses(), l, tol);
    if (!(d > tol))
      return nearestOnMesh(world, links, upTo, queries);
    if (d < bound.distance)
    {
      bound.distance = d;
      bound.link = l;
    }
  }
  bound.result.distance = bound.distance;
  return bound;
}

/// nearest() on the pieces or on the mesh.
Nearest nearestOn(const CollisionWorld& world, const std::vector<int>& links, bool exact,
  double upTo, int& queries, int* touching)
{
  return exact ? nearestOnMesh(world, links, upTo, queries)
               : nearest(world, links, true, queries, touching);
}

} // namespace

namespace
{
// How far (m) a point of the contact links moves at most per radian of the closing joint, at the
// world's current posture: the lever arm, times (1 + sum |multiplier|) for the mimic joints that
// follow the closing joint (they move the tip faster than the lever arm alone says).
double motionBound(const RobotModel& robot, const CollisionWorld& world, int joint,
  const std::vector<int>& contactLinks)
{
  const double r = leverArm(robot, world.linkPoses(), joint, contactLinks);
  double follow = 1.0;
  for (int v = 0; v < robot.dof(); ++v)
  {
    const Joint& m = robot.joint(robot.variableJoint(v));
    if (m.isMimic() && m.mimicJoint == joint)
      follow += std::abs(m.mimicMultiplier);
  }
  return std::max(r * follow, 1e-3);
}
} // namespace

CloseResult closeFinger(const RobotModel& robot, CollisionWorld& world, const Eigen::VectorXd& q0,
  const CloseRequest& request)
{
  if (request.closingVariable < 0 || request.closingVariable >= robot.dof())
    throw InvalidArgument("closeFinger: closing variable out of range");
  for (int l : request.contactLinks)
    if (l < 0 || l >= static_cast<int>(robot.links().size()))
      throw InvalidArgument("closeFinger: contact link out of range");
  CloseResult out;
  out.q = q0;
  if (request.contactLinks.empty())
  {
    out.reason = "no contact link";
    return out;
  }
  const int joint = robot.variableJoint(request.closingVariable);
  const Joint& J = robot.joint(joint);
  const double sign = request.closingSign >= 0 ? 1.0 : -1.0;
  const double limit = sign > 0 ? J.upper : J.lower;

  Eigen::VectorXd q = q0;
  world.setJointValues(q);
  const double rmax = motionBound(robot, world, joint, request.contactLinks);

  bool exact = !request.useConvexPieces;
  const double tol = request.contactTolerance;
  // On a scanned mesh (one with a surface cover) the exact distances are asked only up to a
  // little beyond the tolerance: a farther link just gets a conservative step of that length.
  constexpr double kExactReach = 1.25; // x tol
  const double upTo = world.collisionModel().objectHasSurfaceCover()
    ? kExactReach * tol
    : std::numeric_limits<double>::infinity();
  int touching = -1;
  Nearest n = nearestOn(world, request.contactLinks, exact, upTo, out.queries, &touching);
  // A start inside the object (a sampled offset pushed the finger in): open the finger in small
  // steps until it is free, then close from there.
  const double openLimit = sign > 0 ? J.lower : J.upper;
  for (int k = 0; !(n.distance > 0.0) && k < 40; ++k)
  {
    const double room = sign * (q[request.closingVariable] - openLimit);
    if (room <= 1e-12)
      break;
    q[request.closingVariable] -= sign * std::min(room, 0.05);
    robot.applyMimic(q);
    world.setJointValues(q);
    n = nearestOn(world, request.contactLinks, exact, upTo, out.queries, &touching);
  }
  auto othersTouch = [&]
  {
    for (int l : request.fingerLinks)
      if (world.linkCollidesObject(l))
        return true;
    return false;
  };
  if ((!(n.distance > 0.0) || othersTouch()) && request.openPosture.size() == q.size())
  {
    const Eigen::VectorXd start = q;
    for (int k = 1; k <= 10 && (!(n.distance > 0.0) || othersTouch()); ++k)
    {
      for (int v : request.fingerVariables)
        q[v] = start[v] + (request.openPosture[v] - start[v]) * (k / 10.0);
      robot.applyMimic(q);
      world.setJointValues(q);
      n = nearestOn(world, request.contactLinks, exact, upTo, out.queries, &touching);
    }
  }
  if (!(n.distance > 0.0))
  {
    out.reason = "a contact link starts inside the object and opening does not free it";
    return out;
  }
  for (out.steps = 0; out.steps < request.maxSteps; ++out.steps)
  {
    if (n.distance <= tol)
    {
      if (!exact)
      {
        // The convex pieces are reached: measure on the real surface from here on.
        exact = true;
        n = nearestExact(world, request.contactLinks, tol, upTo, out.queries);
        if (!(n.distance > 0.0))
        {
          out.reason = "penetrates the exact mesh";
          return out;
        }
        continue;
      }
      out.contact = true;
      out.q = q;
      out.link = n.link;
      out.distance = n.result;
      return out;
    }
    const double current = q[request.closingVariable];
    const double remaining = sign * (limit - current);
    if (remaining <= 1e-12)
    {
      out.reason = "joint limit reached without contact";
      out.q = q;
      return out;
    }
    // Conservative advancement: no point of the contact links moves more than rmax * step.
    const double step = std::min(remaining, std::max(n.distance / rmax, 0.25 * tol / rmax));
    q[request.closingVariable] = current + sign * step;
    robot.applyMimic(q);
    world.setJointValues(q);
    n = exact ? nearestExact(world, request.contactLinks, tol, upTo, out.queries)
              : nearest(world, request.contactLinks, true, out.queries, &touching);
    if (!(n.distance > 0.0))
    {
      out.reason = "penetrated the object"; // only reachable through the minimum step
      out.q = q;
      return out;
    }
  }
  out.reason = "no contact within " + std::to_string(request.maxSteps) + " steps";
  out.q = q;
  return out;
}

} // namespace graspbox
