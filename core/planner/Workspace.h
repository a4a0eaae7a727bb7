#pragma once
// Everything loaded for one planning session: the robot with its hand description, the fixed
// environment (table), the object, and the current posture. The CLI and the GUI both load
// through loadWorkspace, so they see the same models.
#include "geometry/ObjectConvexPolygon.h"
#include "geometry/ObjectModel.h"
#include "hand/HandDescription.h"
#include "model/RobotComposition.h"
#include "model/RobotModel.h"
#include "planner/ObjectPlacement.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace graspbox
{

/// A fixed model of the environment (a URDF in world coordinates) and its link poses.
struct EnvironmentModel
{
  std::string sourceFile;
  std::shared_ptr<const RobotModel> model;
  std::vector<Eigen::Isometry3d> linkPoses;
};

/// Derived data of a workspace that no seed changes, computed on first use (Workspace.cpp).
struct WorkspaceModels;

struct Workspace
{
  std::string sceneFile;  ///< "" when the parts were named one by one
  std::string robotFile;  ///< the robot URDF; with armFile, the hand URDF mounted on the arm
  std::string armFile;    ///< the arm URDF of a composed robot ("" for one URDF)
  std::string handFile;   ///< "" when the robot has no hand description
  std::string objectFile; ///< "" when there is no object
  std::shared_ptr<const RobotModel> robot;
  std::shared_ptr<const HandDescription> hand; ///< may be null
  std::vector<EnvironmentModel> environment;
  std::optional<ObjectModel> object;
  /// How the object was put on its support when it came without a pose (or a rest was asked for):
  /// the support surface, the stable rests and the one chosen. nullopt when the pose was given.
  std::optional<ObjectPlacement> placement;
  Eigen::VectorXd initialPosture; ///< within limits, mimic joints derived
  /// What planning derives from the parts, built once by loadWorkspace, withObject and
  /// withNewHand (or buildModels) and immutable from then on, shared by copies: the robot's and
  /// the environment's collision model with the self-collision filter and, with an object, the
  /// object's OCPs and collision model (its convex pieces). It is keyed by what it was built from:
  /// the robot and environment instances, the object's mesh and split planes (not its pose: a
  /// moved object shares the built geometry at its new pose). A workspace edited after (another
  /// robot, another mesh) no longer matches; makeCollisionModel and makeSearchModel then build
  /// what the call needs and keep nothing. Null: nothing built.
  std::shared_ptr<const WorkspaceModels> models;
};

struct WorkspaceRequest
{
  /// A scene file; "" with no other file named means the built-in default scene.
  std::string sceneFile;
  /// Override (or, without a scene, name) the robot URDF; the hand file is then taken from
  /// `handFile`, or none.
  std::string robotFile;
  std::string handFile;
  std::string objectFile;
  /// With robotFile: the arm URDF on which robotFile (then the hand's URDF) is mounted by `mount`
  /// (model/RobotComposition.h), and where the arm's base is in the world.
  std::string armFile;
  RobotMount mount;
  std::optional<Eigen::Isometry3d> basePose;
  /// Drop the scene's object/environment (e.g. `info --robot X` alone).
  bool noEnvironment = false;
  /// Keep the scene's environment but not its object (a base for withObject).
  bool noObject = false;
  std::optional<double> mass;      ///< overrides the object's mass (kg; the scene's, the file's)
  std::optional<double> unitScale; ///< object mesh units -> metres (overrides the scene's too)
  /// The object frame in the world (overrides the scene's and the file's pose, and the placement).
  std::optional<Eigen::Isometry3d> objectPose;
  /// Rest the object on its support in its N-th stable rest (ObjectPlacement::rests), even when
  /// the file gives a pose.
  std::optional<int> objectRest;
  std::vector<std::string> packagePaths;
  /// Build the workspace's models (Workspace::models) while loading; off for a caller that only
  /// reads the parts (a start posture, a robot for a wizard, an export).
  bool buildModels = true;
};

/// The built-in default scene file (resources/scenes/default.scene.yaml).
std::string defaultSceneFile();

/// Loads what the request names. Throws LoadError naming the faulty file.
Workspace loadWorkspace(const WorkspaceRequest& request);

/// `base` (its robot, hand, environment and posture, shared) with the object of
/// `object.objectFile` loaded and placed as loadWorkspace places it (object.mass, unitScale,
/// objectPose, objectRest and packagePaths apply; the support from base's scene file). The robot's
/// collision world (BVHs, self-collision filter) is shared with base's cache: many objects on one
/// robot load it once. The result plans exactly as loadWorkspace of base's request with the
/// object would. Throws LoadError naming the object file.
Workspace withObject(const Workspace& base, const WorkspaceRequest& object);

/// The robot part of `request`: its robot and arm files, mount, base pose and package paths; the
/// rest (scene, hand, object, overrides) left empty.
WorkspaceRequest robotRequestOf(const WorkspaceRequest& request);

/// `base`'s environment and object with another robot and a new hand description: what the
/// window's File > New Hand opens. The robot is what loadWorkspace(robotRequest) loads (its robot,
/// arm, mount and base pose; no scene, no hand file), floated (floatingRobot) when `hand.floating`;
/// `hand` is resolved against it (resolveHandDescription). The result names the robot's URDFs and
/// no hand file (the hand is unsaved); its posture is the robot's neutral one with the hand's open
/// posture. Throws LoadError or InvalidArgument with core's one-line reason (robotRequest names no
/// robot file, a URDF that fails to load, a mount that cannot be composed, a hand that does not
/// resolve). `loaded`, when given, is that robot as loadWorkspace(robotRequest) loaded it before
/// (not floated): it is used instead of loading the URDFs again.
Workspace withNewHand(const Workspace& base, const WorkspaceRequest& robotRequest,
  HandDescription hand, std::shared_ptr<const RobotModel> loaded = nullptr);

/// The support under the workspace's object and the object's stable rests, for moving it on the
/// support (the window's "Place on support", a drag that keeps it resting): ws.placement when core
/// placed the object, else the scene's support surface (its `support.link`) and the rests of the
/// object as it stands (restIndex: the rest nearest its orientation; spot: its centre of mass's
/// x-y; pose: its pose). Throws InvalidArgument without an object, and with core's reason when
/// there is no support surface or no stable rest.
ObjectPlacement objectSupport(const Workspace& ws);

/// ws's models built for its parts as they are now (Workspace::models): for a workspace whose
/// robot, environment or object was replaced by hand. Thread safe on distinct workspaces.
void buildModels(Workspace& ws);

/// Where the arm's base stands in the world (the hand file's arm base link at the neutral posture;
/// the robot's root without an arm): what the object's placement keeps its spot near and the
/// support it does not take (findSupportSurface).
Eigen::Vector3d armBasePosition(const Workspace& ws);

} // namespace graspbox

namespace graspbox
{
class CollisionModel;
class CollisionWorld;

/// The collision model of the workspace's robot: the environment's collision geometry as
/// obstacles, the object (exact mesh, no convex pieces) at its pose, and the robot's always
/// ignored link pairs (adjacent, or colliding in every one of 200 sampled postures; sampled with
/// the fixed seed kSelfCollisionSeed: a property of the robot, the same for every plan). Immutable
/// and shared: the workspace's models' (Workspace::models) when they match its robot and
/// environment, else built for this call; withObject adds the object to a copy (false: left out,
/// for a caller that adds its own, as the grasp search does with its convex pieces). Thread safe.
std::shared_ptr<const CollisionModel> makeCollisionModel(
  const Workspace& ws, bool withObject = true);
/// Per-call state over makeCollisionModel(ws, withObject): the robot at ws.initialPosture.
std::unique_ptr<CollisionWorld> makeCollisionWorld(const Workspace& ws, bool withObject = true);

/// What the grasp search starts from (SearchProblem::collision): a model as makeCollisionModel
/// makes it, holding the object with its convex pieces (objectConvexPieces; none when
/// useConvexPieces is false), and the object's OCPs (objectOcps). The workspace's models' when
/// they match its object (mesh and split planes; at another pose a copy that shares their
/// geometry), with convex pieces; otherwise built for this call. Throws InvalidArgument without an
/// object.
struct SearchModel
{
  std::shared_ptr<const CollisionModel> collision;
  std::vector<ObjectConvexPolygon> ocps;
  /// What making it cost this call, ms (StageTimes): the robot's model, the OCPs, the object's
  /// collision geometry (each 0 when the workspace's models had it).
  double robotWorldMs = 0, ocpMs = 0, objectWorldMs = 0;
};
SearchModel makeSearchModel(const Workspace& ws, bool useConvexPieces);

/// Seed of the self-collision filter's posture samples.
constexpr std::uint64_t kSelfCollisionSeed = 1;
} // namespace graspbox
