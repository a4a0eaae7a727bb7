#include "planner/ObjectPlacement.h"

#include "geometry/ConvexHull.h"
#include "planner/Workspace.h"
#include "util/Error.h"
#include "util/Format.h"

#include <cmath>
#include <limits>

namespace graspbox
{
namespace
{

constexpr double kFlatTolerance = 1e-6; // m: faces within this of the top count as the top

bool linkMatches(const std::string& wanted, const std::string& model, const std::string& link)
{
  return wanted.empty() || wanted == link || wanted == model + "/" + link;
}

/// Folds the upward-facing horizontal triangles of one world-frame mesh into `best`, the topmost
/// face of one link.
void foldTopFaces(const Mesh& m, const std::string& name, std::optional<SupportSurface>& best)
{
  const double cosMax = std::cos(M_PI / 180.0);
  for (const Eigen::Vector3i& t : m.triangles)
  {
    const Eigen::Vector3d& a = m.vertices[t[0]];
    const Eigen::Vector3d n = (m.vertices[t[1]] - a).cross(m.vertices[t[2]] - a);
    if (!(n.norm() > 0.0) || n.normalized().z() < cosMax)
      continue;
    const double z = (a.z() + m.vertices[t[1]].z() + m.vertices[t[2]].z()) / 3.0;
    if (best && z < best->z - kFlatTolerance)
      continue;
    if (!best || z > best->z + kFlatTolerance)
      best = SupportSurface{ name, z, Eigen::AlignedBox2d() };
    for (int k = 0; k < 3; ++k)
      best->extent.extend(m.vertices[t[k]].head<2>());
  }
}

/// Whether the robot's base stands on `s`: above its extent, less than 5 cm over it.
bool carriesRobot(const SupportSurface& s, const std::optional<Eigen::Vector3d>& robotBase)
{
  constexpr double kStandHeight = 0.05; // m
  return robotBase && s.extent.contains(robotBase->head<2>()) &&
    robotBase->z() > s.z - kFlatTolerance && robotBase->z() < s.z + kStandHeight;
}

/// Whether `a` is the better support: higher, or as high and larger.
bool betterSupport(const SupportSurface& a, const SupportSurface& b)
{
  if (std::abs(a.z - b.z) > kFlatTolerance)
    return a.z > b.z;
  return a.extent.volume() > b.extent.volume();
}

} // namespace

std::optional<SupportSurface> findSupportSurface(const std::vector<EnvironmentModel>& environment,
  const std::string& link, const std::optional<Eigen::Vector3d>& robotBase)
{
  std::optional<SupportSurface> best;
  for (const EnvironmentModel& env : environment)
    for (int l = 0; l < static_cast<int>(env.model->links().size()); ++l)
    {
      const Link& L = env.model->link(l);
      if (!linkMatches(link, env.model->name(), L.name))
        continue;
      std::optional<SupportSurface> top;
      for (const Geometry& g : L.collisions)
        foldTopFaces(g.toMesh().transformed(env.linkPoses[l] * g.origin),
          env.model->name() + "/" + L.name, top);
      if (top && !carriesRobot(*top, robotBase) && (!best || betterSupport(*top, *best)))
        best = top;
    }
  return best;
}

Eigen::Vector2d reachableSpot(const SupportSurface& support, const Eigen::Vector3d& robotBase)
{
  const Eigen::Vector2d c = support.extent.center();
  const Eigen::Vector2d half = 0.5 * support.extent.sizes();
  const Eigen::Vector2d toBase = robotBase.head<2>() - c;
  // Compare the base's offset in units of the surface's half extents.
  const int axis = std::abs(toBase.x()) * half.y() >= std::abs(toBase.y()) * half.x() ? 0 : 1;
  Eigen::Vector2d spot = c;
  spot[axis] += (toBase[axis] >= 0.0 ? 0.5 : -0.5) * half[axis];
  return spot;
}

Eigen::Vector3d restingCenterOfMass(const Mesh& mesh)
{
  if (isClosed(mesh))
    return computeMassProperties(mesh).centerOfMass;
  return computeMassProperties(convexHull(mesh.vertices)).centerOfMass;
}

ObjectPlacement supportAndRests(const ObjectModel& object,
  const std::vector<EnvironmentModel>& environment, const std::string& supportLink,
  const RestPoseOptions& options, const std::optional<Eigen::Vector3d>& robotBase)
{
  ObjectPlacement p;
  const std::optional<SupportSurface> support =
    findSupportSurface(environment, supportLink, robotBase);
  if (!support)
    throw InvalidArgument(supportLink.empty()
        ? "placing the object: the environment has no horizontal surface to rest it on"
        : "placing the object: support link '" + supportLink +
          "' has no upward-facing horizontal face (or does not exist)");
  p.support = *support;
  p.centerOfMass = restingCenterOfMass(object.mesh);
  p.rests = stableRestPoses(object.mesh, p.centerOfMass, options);
  if (p.rests.empty())
    throw InvalidArgument("placing the object: '" + object.name + "' has no stable resting pose");
  p.pose = object.pose;
  return p;
}

int nearestRest(const std::vector<RestPose>& rests, const Eigen::Matrix3d& rotation)
{
  int best = -1;
  double bestDown = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(rests.size()); ++i)
  {
    const double down = -(rotation * rests[i].faceNormal).z();
    if (down > bestDown)
    {
      bestDown = down;
      best = i;
    }
  }
  return best;
}

Eigen::Isometry3d settleOnSupport(
  const ObjectPlacement& placement, const Eigen::Isometry3d& pose, int rest)
{
  const int n = static_cast<int>(placement.rests.size());
  if (rest < 0)
    rest = nearestRest(placement.rests, pose.linear());
  if (rest < 0 || rest >= n)
    throw InvalidArgument("settling the object: rest " + std::to_string(rest) +
      " does not exist (" + std::to_string(n) + " stable rests)");
  const RestPose& r = placement.rests[rest];
  const Eigen::Vector3d com = pose * placement.centerOfMass;
  const Eigen::Isometry3d resting =
    restingPose(r, placement.centerOfMass, placement.support.z, com.head<2>());
  // The z rotation Rz(yaw) nearest M = R_pose R_rest^T maximises trace(Rz^T M).
  const Eigen::Matrix3d M = pose.linear() * r.rotation.transpose();
  const double yaw = std::atan2(M(1, 0) - M(0, 1), M(0, 0) + M(1, 1));
  // Turning about the vertical through the centre of mass keeps every height, so the lowest hull
  // point stays on the surface.
  const Eigen::Vector3d pivot = resting * placement.centerOfMass;
  Eigen::Isometry3d turn = Eigen::Isometry3d::Identity();
  turn.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  turn.translation() = pivot - turn.linear() * pivot;
  return turn * resting;
}

ObjectPlacement placeOnSupport(const ObjectModel& object,
  const std::vector<EnvironmentModel>& environment, const Eigen::Vector3d& robotBase,
  const ObjectPlacementRequest& request)
{
  ObjectPlacement p =
    supportAndRests(object, environment, request.supportLink, request.restOptions, robotBase);
  p.spot = request.spot ? *request.spot : reachableSpot(p.support, robotBase);
  if (!p.support.extent.contains(p.spot))
    throw InvalidArgument("placing the object: spot (" + formatNumber(p.spot.x(), 3) + ", " +
      formatNumber(p.spot.y(), 3) + ") lies off the support surface of " + p.support.link);
  p.restIndex = request.rest < 0 ? defaultRestIndex(p.rests) : request.rest;
  if (p.restIndex >= static_cast<int>(p.rests.size()))
    throw InvalidArgument("placing the object: rest " + std::to_string(request.rest) +
      " does not exist ('" + object.name + "' has " + std::to_string(p.rests.size()) +
      " stable rests, 0 to " + std::to_string(p.rests.size() - 1) + ")");
  p.pose = restingPose(p.rests[p.restIndex], p.centerOfMass, p.support.z, p.spot);
  Eigen::AlignedBox2d footprint;
  for (const Eigen::Vector3d& v : object.mesh.vertices)
    footprint.extend((p.pose * v).head<2>());
  if (!p.support.extent.contains(footprint))
    throw InvalidArgument("placing the object: '" + object.name + "' (footprint " +
      formatNumber(footprint.sizes().x(), 3) + " x " + formatNumber(footprint.sizes().y(), 3) +
      " m) does not fit on the support surface of " + p.support.link + " at (" +
      formatNumber(p.spot.x(), 3) + ", " + formatNumber(p.spot.y(), 3) + ")");
  return p;
}

} // namespace graspbox
