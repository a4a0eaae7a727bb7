#pragma once
// Scene files (*.scene.yaml): which robot, hand file, environment and object make a scene.
// Format (paths relative to the scene file; docs/builtin-model.md):
//   graspbox_scene: 1
//   robot: ../robots/graspbox_arm_hand/arm_hand.urdf    # or composed (docs/scenes.md):
//   robot: {arm: ARM.urdf, base: {xyz, rpy}, hand: HAND.urdf, mount: {link, xyz, rpy}}
//   hand: ../robots/graspbox_arm_hand/hand.yaml      # optional
//   environment: [table.urdf]                         # URDFs in world coordinates, optional
//   object: ../objects/vase.object.yaml               # optional; or, with the object's pose,
//   object: {file: F, pose: {xyz, rpy}, mass: KG, unit_scale: S}   # mass and units overriding F's
//   initial_posture: {joint: angle_rad}               # optional; joints not named are 0
#include "model/RobotComposition.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace graspbox
{

struct SceneDescription
{
  std::string sourceFile;
  std::string robotFile; ///< absolute (resolved against the scene's folder)
  /// Composed robots: the arm URDF (absolute), with robotFile the hand URDF mounted on it by
  /// `mount`; "" for one URDF.
  std::string armFile;
  RobotMount mount;
  /// Where the robot's (the arm's) root is in the world; nullopt: at the origin.
  std::optional<Eigen::Isometry3d> basePose;
  std::string handFile;                      ///< "" when none
  std::vector<std::string> environmentFiles; ///< absolute
  std::string objectFile;                    ///< "" when none
  /// `object: {file, pose, mass, unit_scale}`: where the object stands in the world, its mass (kg)
  /// and its mesh units (-> m), each overriding the object file's; nullopt: the file's (and an
  /// object without a pose is put at rest on the support). A saved scene keeps the object where the
  /// user put it.
  std::optional<Eigen::Isometry3d> objectPose;
  std::optional<double> objectMass;
  std::optional<double> objectUnitScale;
  std::map<std::string, double> initialPosture;
  /// `support: {link: NAME, spot: [x, y]}`: where an object without a pose is put at rest (the
  /// environment link whose top face holds it, and the world x-y of its centre of mass). Both
  /// optional: "" is the environment's topmost horizontal surface, no spot its reachable half's
  /// centre (planner/ObjectPlacement.h).
  std::string supportLink;
  std::optional<Eigen::Vector2d> supportSpot;
};

/// Reads a scene file. Throws LoadError(file, fault) for a missing file, malformed YAML, a wrong
/// version, a missing `robot`, a referenced file that does not exist, or an object mass or unit
/// scale that is not a finite number > 0.
SceneDescription loadSceneFile(const std::string& file);

/// Writes `scene` in the format loadSceneFile reads, so that loading the result gives the same
/// files, posture and support (and sourceFile = `file`). Paths are written relative to the folder
/// of `file` (a relative path in `scene` is taken relative to the working folder first); the
/// optional keys are left out when empty (`object` is a plain file name without pose, mass and
/// unit scale); numbers are written as the shortest decimal that reads
/// back exactly. Atomic (util/AtomicFile.h): a failure, a kill or a full disk leaves either the old
/// `file` or the new one, complete. Throws InvalidArgument for an empty robotFile or a non-finite
/// number, and Error ("FILE: cannot write: REASON (the old file is kept)") when the file cannot be
/// written.
void saveSceneFile(const SceneDescription& scene, const std::string& file);

} // namespace graspbox
