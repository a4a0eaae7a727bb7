#pragma once
// Scene files (*.scene.yaml): which robot, hand file, environment and object make a scene.
// Format (paths relative to the scene file; docs/builtin-model.md):
//   graspbox_scene: 1
//   robot: ../robots/graspbox_arm_hand/arm_hand.urdf
//   hand: ../robots/graspbox_arm_hand/hand.yaml      # optional
//   environment: [table.urdf]                         # URDFs in world coordinates, optional
//   object: ../objects/vase.object.yaml               # optional
//   initial_posture: {joint: angle_rad}               # optional; joints not named are 0
#include <map>
#include <string>
#include <vector>

namespace graspbox
{

struct SceneDescription
{
  std::string sourceFile;
  std::string robotFile;                     ///< absolute (resolved against the scene's folder)
  std::string handFile;                      ///< "" when none
  std::vector<std::string> environmentFiles; ///< absolute
  std::string objectFile;                    ///< "" when none
  std::map<std::string, double> initialPosture;
};

/// Reads a scene file. Throws LoadError(file, fault) for a missing file, malformed YAML, a wrong
/// version, a missing `robot`, or a referenced file that does not exist.
SceneDescription loadSceneFile(const std::string& file);

} // namespace graspbox
