#pragma once
// Everything loaded for one planning session: the robot with its hand description, the fixed
// environment (table), the object, and the current posture. The CLI and the GUI both load
// through loadWorkspace, so they see the same models.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "geometry/ObjectModel.h"
#include "hand/HandDescription.h"
#include "model/RobotModel.h"

namespace graspbox {

/// A fixed model of the environment (a URDF in world coordinates) and its link poses.
struct EnvironmentModel
{
  std::string sourceFile;
  std::shared_ptr<const RobotModel> model;
  std::vector<Eigen::Isometry3d> linkPoses;
};

struct Workspace
{
  std::string sceneFile;   ///< "" when the parts were named one by one
  std::string robotFile;
  std::string handFile;    ///< "" when the robot has no hand description
  std::string objectFile;  ///< "" when there is no object
  std::shared_ptr<const RobotModel> robot;
  std::shared_ptr<const HandDescription> hand;  ///< may be null
  std::vector<EnvironmentModel> environment;
  std::optional<ObjectModel> object;
  Eigen::VectorXd initialPosture;  ///< within limits, mimic joints derived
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
  /// Drop the scene's object/environment (e.g. `info --robot X` alone).
  bool noEnvironment = false;
  std::optional<double> mass;       ///< overrides the object's mass (kg)
  std::optional<double> unitScale;  ///< object mesh units -> metres
  std::vector<std::string> packagePaths;
};

/// The built-in default scene file (resources/scenes/default.scene.yaml).
std::string defaultSceneFile();

/// Loads what the request names. Throws LoadError naming the faulty file.
Workspace loadWorkspace(const WorkspaceRequest& request);

}  // namespace graspbox

namespace graspbox {
class CollisionWorld;

/// A collision world for the workspace's robot: the environment's collision geometry as
/// obstacles, the object (exact mesh, no convex pieces) at its pose, and the robot's always
/// ignored link pairs (adjacent, or colliding in every sampled posture; seeded, deterministic).
std::unique_ptr<CollisionWorld> makeCollisionWorld(const Workspace& ws, std::uint64_t seed = 1);
}  // namespace graspbox
