#include "planner/ObjectPlacement.h"

#include "geometry/ConvexHull.h"
#include "planner/Workspace.h"
#include "util/Error.h"
#include "util/Format.h"

#include <cmath>

namespace graspbox
{
namespace
{

constexpr double kFlatTolerance = 1e-6; // m: faces within this of the top count as the top

bool linkMatches(const std::string& wanted, const std::string& model, const std::string& link)
{
  return wanted.empty() || wanted == link || wanted == model + "/" + link;
}

/// Folds the upward-facing horizontal triangles of one world-frame mesh into `best`.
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

} // namespace

std::optional<SupportSurface> findSupportSurface(
  const std::vector<EnvironmentModel>& environment, const std::string& link)
{
  std::optional<SupportSurface> best;
  for (const EnvironmentModel& env : environment)
    for (int l = 0; l < static_cast<int>(env.model->links().size()); ++l)
    {
      const Link& L = env.model->link(l);
      if (!linkMatches(link, env.model->name(), L.name))
        continue;
      for (const Geometry& g : L.collisions)
        foldTopFaces(g.toMesh().transformed(env.linkPoses[l] * g.origin),
          env.model->name() + "/" + L.name, best);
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

ObjectPlacement placeOnSupport(const ObjectModel& object,
  const std::vector<EnvironmentModel>& environment, const Eigen::Vector3d& robotBase,
  const ObjectPlacementRequest& request)
{
  ObjectPlacement p;
  const std::optional<SupportSurface> support = findSupportSurface(environment, request.supportLink);
  if (!support)
    throw InvalidArgument(request.supportLink.empty()
        ? "placing the object: the environment has no horizontal surface to rest it on"
        : "placing the object: support link '" + request.supportLink +
          "' has no upward-facing horizontal face (or does not exist)");
  p.support = *support;
  p.spot = request.spot ? *request.spot : reachableSpot(p.support, robotBase);
  if (!p.support.extent.contains(p.spot))
    throw InvalidArgument("placing the object: spot (" + formatNumber(p.spot.x(), 3) + ", " +
      formatNumber(p.spot.y(), 3) + ") lies off the support surface of " + p.support.link);
  p.centerOfMass = restingCenterOfMass(object.mesh);
  p.rests = stableRestPoses(object.mesh, p.centerOfMass, request.restOptions);
  if (p.rests.empty())
    throw InvalidArgument("placing the object: '" + object.name + "' has no stable resting pose");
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
