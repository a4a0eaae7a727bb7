#pragma once
// What a file dropped on (or opened in) the window is: a scene, a robot URDF, a hand file, an
// object, or nothing Graspbox opens. Decided from the name and, for YAML files, their first key.
#include <QString>

namespace graspbox::ui
{

enum class FileKind
{
  Scene,  ///< *.scene.yaml, or YAML with graspbox_scene
  Robot,  ///< *.urdf
  Hand,   ///< YAML with graspbox_hand (opened with the robot it names)
  Object, ///< *.object.yaml or a mesh core loads (stl, obj, ply, off, dae, gltf, glb)
  GraspSet, ///< *.jsonl (a batch file), or JSON whose first kilobytes hold "grasps" (a plan)
  Unknown
};

/// The kind of `path`. Reads the first few kilobytes of a .yaml/.yml file that is not named
/// *.scene.yaml or *.object.yaml; a YAML file that cannot be read or has neither key is Unknown.
FileKind fileKind(const QString& path);
/// "scene", "robot", "hand", "object", "grasp set", "unknown".
const char* fileKindName(FileKind kind);

} // namespace graspbox::ui
