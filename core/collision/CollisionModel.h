#pragma once
// The collision model: the built, immutable geometry of a robot's links, the environment's
// obstacles and the grasped object, with the link pairs never checked, on FCL (kept private to the
// .cpp). It holds no robot state: its queries take the link poses, and a CollisionWorld
// (collision/CollisionWorld.h) is the per-call state that owns them, in the Model/Data style of
// Pinocchio. A model is built (constructor, addObstacle, setObject, setAllowedPairs) and then
// shared as std::shared_ptr<const CollisionModel> by any number of worlds on any threads; a copy
// shares the built geometry (BVHs, convex shapes, meshes) and can be built on further, e.g. with
// another object.
//
// Links with no collision geometry are skipped by every query. Primitives (box, cylinder along
// local z, sphere) are FCL shapes; mesh geometry is a BVH of the mesh in Geometry::mesh.
//
// Distances (metres):
// - Between two primitives or a primitive and a convex piece of the object: FCL's signed distance
//   (GJK/EPA through libccd): > 0 separated, < 0 the negated penetration depth.
// - When a triangle mesh is involved (mesh link, mesh obstacle, or the object's exact mesh):
//   the distance between the two surfaces, primitives tessellated into meshes (a sphere with 16
//   rings x 32 segments, a cylinder with 32 segments: up to about 1% of the radius too far).
//   Intersecting surfaces give 0 (FCL computes no penetration depth for meshes); a link lying
//   wholly inside the object mesh (or the object inside the link) gives minus the distance
//   between the surfaces, found by a ray-parity inside test.
// A query that has nothing to measure (link without geometry, no object) returns distance
// +infinity and valid() false.
#include "geometry/Mesh.h"
#include "model/RobotModel.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace graspbox
{

struct DistanceRequest
{
  /// Measure against the object's convex pieces (fast, signed) instead of its exact mesh. Falls
  /// back to the exact mesh when the object has no pieces.
  bool useConvexPieces = true;
  /// On the exact mesh: measured exactly only up to this distance (m). A link farther away gets
  /// this value as a lower bound, marked `beyond`, without points; the bounded BVH traversal
  /// drops every pair of bounding volumes farther apart at once, which is most of a far query.
  double exactUpTo = std::numeric_limits<double>::infinity();
};

struct DistanceResult
{
  double distance = std::numeric_limits<double>::infinity(); ///< m; see the header comment
  Eigen::Vector3d pointOnLink = Eigen::Vector3d::Zero();     ///< world frame
  Eigen::Vector3d pointOnObject = Eigen::Vector3d::Zero();   ///< world frame (or obstacle)
  /// Outward unit normal of the object's (obstacle's) surface at pointOnObject, world frame.
  /// Exact mesh: the normal of the nearest triangle (FCL's primitive index). Convex pieces and
  /// primitives: the direction pointOnLink - pointOnObject when separated, its opposite when
  /// penetrating, and the normal of the nearest face when the two points coincide.
  Eigen::Vector3d objectNormal = Eigen::Vector3d::Zero();
  int linkGeometry = -1;   ///< index into Link::collisions of the nearest geometry
  int objectPiece = -1;    ///< convex piece used, -1 for the exact mesh (or an obstacle)
  int objectTriangle = -1; ///< triangle of the object's (obstacle's) mesh, -1 when none
  /// The link is at least `distance` away (DistanceRequest::exactUpTo); no points or normal.
  bool beyond = false;
  bool valid() const
  {
    return distance < std::numeric_limits<double>::infinity();
  }
};

struct CollisionCheckRequest
{
  bool self = true;        ///< link-link pairs, except the allowed ones
  bool environment = true; ///< link-obstacle pairs
  bool object = true;      ///< link-object pairs (exact mesh)
  /// Links not checked against the object (the fingers meant to touch it).
  std::vector<int> objectExcludedLinks;
  bool stopAtFirst = false; ///< return after the first colliding pair
};

struct CollisionReport
{
  bool inCollision = false;
  /// Names of the colliding pairs: (link, link), (link, obstacle name) or (link, "object").
  std::vector<std::pair<std::string, std::string>> pairs;
};

/// World pose of every link of the model's robot, in link order (forwardKinematics).
using LinkPoses = std::vector<Eigen::Isometry3d>;

class CollisionModel
{
public:
  /// Builds the FCL geometry of every link's collision geometries. No obstacle, no object, no
  /// allowed pair. Throws InvalidArgument for a null model.
  explicit CollisionModel(std::shared_ptr<const RobotModel> robot);
  ~CollisionModel();
  /// A model sharing this one's built geometry, to build on (another object, more obstacles).
  CollisionModel(const CollisionModel& other);
  CollisionModel& operator=(const CollisionModel& other);
  CollisionModel(CollisionModel&&) noexcept;
  CollisionModel& operator=(CollisionModel&&) noexcept;

  // Building (before the model is shared).

  /// An environment obstacle: a triangle mesh (in its own frame) placed at `pose`; returns its
  /// index. Throws InvalidArgument for an empty or non-finite mesh.
  int addObstacle(const std::string& name, const Mesh& mesh, const Eigen::Isometry3d& pose);
  /// An obstacle of primitive or mesh geometry, placed at pose * shape.origin.
  int addObstacle(const std::string& name, const Geometry& shape, const Eigen::Isometry3d& pose);
  void setObstaclePose(int obstacle, const Eigen::Isometry3d& pose);
  void clearObstacles();
  /// The grasped object: its exact mesh (a BVH) and optional convex pieces (each a closed convex
  /// mesh, e.g. convex hulls of its parts), all in the object frame, placed at `pose`. Replaces
  /// any previous object. `piecesEncloseMesh`: the caller vouches that every triangle of the mesh
  /// lies in one of the pieces (as the hulls of a partition of its triangles do), so that a link's
  /// distance to the pieces is a lower bound of its distance to the mesh
  /// (objectPiecesEncloseMesh). Throws InvalidArgument for an empty or non-finite mesh or piece.
  void setObject(const Mesh& mesh, const std::vector<Mesh>& convexPieces,
    const Eigen::Isometry3d& pose, bool piecesEncloseMesh = false);
  /// The object's pose (its built geometry kept). Throws InvalidArgument without an object.
  void setObjectPose(const Eigen::Isometry3d& pose);
  void clearObject();
  /// Link pairs never checked for self-collision (order within a pair irrelevant). Replaces the
  /// previous set. Throws InvalidArgument on a bad index.
  void setAllowedPairs(const std::vector<std::pair<int, int>>& pairs);
  void allowPair(int a, int b);

  // Reading.

  const RobotModel& robot() const;
  int linkCount() const;
  /// True when the link has at least one collision geometry.
  bool linkHasGeometry(int link) const;
  int obstacleCount() const;
  const std::string& obstacleName(int obstacle) const;
  bool hasObject() const;
  /// Number of the object's convex pieces (0 without an object).
  int objectPieceCount() const;
  /// True when the object has pieces and they were set as enclosing its mesh (setObject).
  bool objectPiecesEncloseMesh() const;
  /// Objects whose mesh has more triangles than this get a surface cover (linkObjectSurfaceBound):
  /// below it an exact distance costs little more than the cover's.
  static constexpr int kSurfaceCoverMinTriangles = 4096;
  /// True when the object's mesh has a surface cover.
  bool objectHasSurfaceCover() const;
  bool isAllowed(int a, int b) const;

  /// Starts building, on one background thread, the BVHs that distance and collision queries
  /// between these links and the object will use and that are not built yet (the object's exact
  /// mesh and surface cover, the links' primitives' tessellations), so that they are ready when
  /// the queries come:
  /// each is built once, by whichever thread comes first, and a query that needs one the thread
  /// is building waits for it. Only when the time is spent changes, never a result, which is why
  /// it is const. Destroying the model waits for the thread. Throws InvalidArgument on a bad link
  /// index.
  void prebuildDistanceGeometry(const std::vector<int>& links) const;

  // Queries, for the robot at `poses` (one per link; CollisionWorld checks them).

  /// Smallest distance between the link's collision geometries and the object.
  DistanceResult linkObjectDistance(
    const LinkPoses& poses, int link, const DistanceRequest& request = {}) const;
  /// A lower bound of the distance between the link's collision geometries and the triangles of
  /// the object's mesh: their distance to boxes around patches of at most 64 neighbouring
  /// triangles (geometry/PatchBoxes.h), built on the first call and shared by copies. Tens of
  /// times cheaper than the exact distance on a scanned mesh and, unlike the convex pieces, close
  /// to it where the surface is concave. A bound on the distance to the surface only: a link
  /// wholly inside the object's solid may get a large one. The search stops once the bound is at
  /// most `enough` (a smaller lower bound then). +inf without a cover (objectHasSurfaceCover) or
  /// for a link without geometry.
  double linkObjectSurfaceBound(const LinkPoses& poses, int link,
    double enough = -std::numeric_limits<double>::infinity()) const;
  /// Whether the link's geometry touches or penetrates the object's exact mesh (a link wholly
  /// inside it counts). False for a link without geometry or without an object.
  bool linkCollidesObject(const LinkPoses& poses, int link) const;
  /// Smallest distance between the link and one obstacle (pointOnObject, objectNormal and
  /// objectTriangle then refer to the obstacle).
  DistanceResult linkObstacleDistance(const LinkPoses& poses, int link, int obstacle) const;
  /// Whether two links' geometries touch (ignores the allowed pairs).
  bool linksCollide(const LinkPoses& poses, int a, int b) const;
  /// The checks the request asks for.
  CollisionReport checkRobot(
    const LinkPoses& poses, const CollisionCheckRequest& request = {}) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace graspbox
