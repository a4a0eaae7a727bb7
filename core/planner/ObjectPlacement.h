#pragma once
// Placing an object that comes without a pose: at rest on the scene's support surface (the
// environment's topmost horizontal face, or a named link's), in a stable resting pose
// (geometry/RestingPose.h), its centre of mass above a spot on that surface.
#include "geometry/ObjectModel.h"
#include "geometry/RestingPose.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <vector>

namespace graspbox
{

struct EnvironmentModel; // planner/Workspace.h

/// An upward-facing horizontal face of the environment's collision geometry.
struct SupportSurface
{
  std::string link;           ///< "<environment model>/<link>"
  double z = 0.0;             ///< world height of the surface, m
  Eigen::AlignedBox2d extent; ///< world x-y bounds of the face
};

/// The support surface: of each environment link (or only of `link`, "<model>/<link>" or just
/// "<link>"), its topmost upward-facing horizontal face (normal within 1 degree of +z, the x-y
/// bounds of that link's faces at that height); of those, the highest, and at equal height the
/// larger. A face the robot stands on (`robotBase` above its extent, less than 5 cm over it: a
/// pedestal) is not a support. nullopt when there is none.
std::optional<SupportSurface> findSupportSurface(const std::vector<EnvironmentModel>& environment,
  const std::string& link = "", const std::optional<Eigen::Vector3d>& robotBase = std::nullopt);

/// The centre of the half of `support` nearer `robotBase` (x-y), split across the axis along which
/// the base lies farther from the surface's centre: the part of the surface an arm standing at
/// robotBase reaches best.
Eigen::Vector2d reachableSpot(const SupportSurface& support, const Eigen::Vector3d& robotBase);

struct ObjectPlacementRequest
{
  std::string supportLink;             ///< "" : the topmost horizontal surface
  std::optional<Eigen::Vector2d> spot; ///< world x-y of the centre of mass; default reachableSpot
  int rest = -1;                       ///< index into the stable rests; -1: defaultRestIndex
  RestPoseOptions restOptions;
};

struct ObjectPlacement
{
  SupportSurface support;
  Eigen::Vector2d spot = Eigen::Vector2d::Zero();
  Eigen::Vector3d centerOfMass = Eigen::Vector3d::Zero(); ///< object frame
  std::vector<RestPose> rests;                            ///< stable rests, lowest first
  int restIndex = -1;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity(); ///< the object frame in the world
};

/// The centre of mass used for resting: the solid's when the mesh is closed, else its convex
/// hull's (open scans). Throws GeometryError for a mesh that bounds no solid.
Eigen::Vector3d restingCenterOfMass(const Mesh& mesh);

/// The support surface (`supportLink` as in ObjectPlacementRequest) and the object's stable rests,
/// without placing the object: restIndex -1, spot (0, 0), pose the object's; `robotBase` as in
/// findSupportSurface. Throws InvalidArgument with the reason when there is no support surface or
/// no stable rest.
ObjectPlacement supportAndRests(const ObjectModel& object,
  const std::vector<EnvironmentModel>& environment, const std::string& supportLink = "",
  const RestPoseOptions& options = {},
  const std::optional<Eigen::Vector3d>& robotBase = std::nullopt);

/// The rest of `rests` nearest the object frame's world orientation `rotation`: the one whose
/// support face `rotation` turns most nearly to world -z (ties: the lower index); -1 when `rests`
/// is empty.
int nearestRest(const std::vector<RestPose>& rests, const Eigen::Matrix3d& rotation);

/// `pose` (the object frame in the world) brought to rest on placement's support in rest `rest`
/// (-1: the rest nearest pose's orientation): turned about the vertical by the yaw that best
/// matches pose's orientation (the z rotation nearest, in the Frobenius norm, to pose's rotation
/// times the rest's inverse), its centre of mass above pose's centre of mass, its lowest hull point
/// on the surface. What "Place on support" and a drag that keeps the object resting do. Throws
/// InvalidArgument when `rest` is out of range or there are no rests.
Eigen::Isometry3d settleOnSupport(
  const ObjectPlacement& placement, const Eigen::Isometry3d& pose, int rest = -1);

/// Places `object` at rest on the support (see the header comment). Throws InvalidArgument with
/// the reason when there is no support surface, the object has no stable rest, `rest` is out of
/// range, the spot lies off the surface, or the resting object's footprint does not fit on it.
ObjectPlacement placeOnSupport(const ObjectModel& object,
  const std::vector<EnvironmentModel>& environment, const Eigen::Vector3d& robotBase,
  const ObjectPlacementRequest& request = {});

} // namespace graspbox
