#pragma once
// Stable resting poses of a rigid object on a horizontal support: the object rests on a face of
// its convex hull, and the rest is stable when the centre of mass projects (along the face's
// normal) inside the support polygon (the hull's vertices that touch the support, within a
// tolerance) by a margin. The file's own upright (resting on its -z side) is always a candidate. Used to place an object that comes without a pose
// (planner/ObjectPlacement.h). Conventions: object frame as in ObjectModel; the support's normal is
// world +z; metres.
#include "geometry/Mesh.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace graspbox
{

struct RestPoseOptions
{
  /// A rest is listed only when the centre of mass projects at least this far inside the support
  /// polygon's boundary (m): thinner margins (the facets along a faceted cylinder's side, noise on
  /// a scanned surface) are rests the object rolls off.
  double minMargin = 0.002;
  /// Hull vertices within this distance of the support plane touch it (m): the support polygon is
  /// their convex hull in the plane. A scan's flat bottom is many facets a fraction of a millimetre
  /// apart; this makes it one face.
  double contactTolerance = 1e-3;
  /// Rests whose face normals lie within this angle (rad) of each other are one rest (the one with
  /// the larger margin is kept; the file's own upright is preferred).
  double mergeAngle = 0.15;
  /// Hull facets whose normals differ by less than this angle (rad) and whose planes lie within
  /// planeTolerance (m) are one candidate face.
  double angleTolerance = 1e-6;
  double planeTolerance = 1e-7;
};

struct RestPose
{
  /// Rotation of the object frame in the world's orientation while resting: it turns faceNormal
  /// to world -z with the smallest rotation (the identity when faceNormal is already -z).
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d faceNormal = -Eigen::Vector3d::UnitZ(); ///< outward, object frame
  double faceOffset = 0.0; ///< the face's plane: faceNormal . x = faceOffset (object frame)
  double faceArea = 0.0;   ///< area of the support polygon, m^2
  double comHeight = 0.0;  ///< centre of mass above the support, m
  double margin = 0.0; ///< distance from the projected centre of mass to the support polygon's boundary
  bool upright = false;    ///< the object frame's own orientation (faceNormal = -z)
};

/// The stable rests of `mesh` (object frame) with centre of mass `com`, ordered by comHeight (lowest
/// first; equal heights by the face's normal, x then y then z, so the order is reproducible).
/// Throws GeometryError when the mesh cannot bound a solid (empty, flat, non-finite) or `com` is not
/// finite. Empty when no face is stable (a com outside the hull).
std::vector<RestPose> stableRestPoses(
  const Mesh& mesh, const Eigen::Vector3d& com, const RestPoseOptions& options = {});

/// Index into `rests` of the default rest: the upright one when it is stable, else 0 (the lowest
/// centre of mass); -1 when `rests` is empty.
int defaultRestIndex(const std::vector<RestPose>& rests);

/// The object's pose resting with `rest` on a horizontal support at height `supportZ`, its centre
/// of mass above (spot.x, spot.y): rotation rest.rotation, lowest hull point at supportZ.
Eigen::Isometry3d restingPose(const RestPose& rest, const Eigen::Vector3d& com, double supportZ,
  const Eigen::Vector2d& spot);

} // namespace graspbox
