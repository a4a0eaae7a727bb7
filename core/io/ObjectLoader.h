#pragma once
// Objects to grasp: a mesh file, a *.object.yaml sidecar, or a one-link URDF (e.g. the YCB models).
#include "geometry/ObjectModel.h"
#include "io/InputLimits.h"

#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <vector>

namespace graspbox
{

/// Values given on the command line; each one overrides the file's.
struct ObjectLoadOptions
{
  std::optional<double> mass;            ///< kg, > 0
  std::optional<double> unitScale;       ///< mesh units -> metres (0.001 for a mm file), > 0
  std::optional<Eigen::Isometry3d> pose; ///< object frame in the world
  std::optional<std::string> name;
  /// package:// search folders for URDF objects (then $ROS_PACKAGE_PATH).
  std::vector<std::string> packagePaths;
  /// Limits on the sidecar, the URDF and the mesh (io/InputLimits.h); maxTriangles is the limit on
  /// the object's size (default 5 M triangles).
  InputLimits limits;
};

/// Loads an object from
///  (a) a mesh file (any loadMesh format); a sidecar <dir>/<stem>.object.yaml is read if present
///      (the same holds for a URDF: <stem>.object.yaml beside it);
///  (b) a sidecar *.object.yaml (keys graspbox_object: 1, name, mesh [relative to the sidecar; a
///      mesh file or a one-link URDF], mass [kg], unit_scale, pose {position, rpy}, split_planes
///      [{normal, offset}]); unknown keys warn;
///  (c) a one-link URDF: the link's visual meshes (primitives tessellated) placed by their visual
///      origins give the surface in the link frame, which is the object frame; <inertial><mass>
///      gives the mass. Without visuals the collision geometry is used.
/// Precedence: options > sidecar > URDF. Split-plane offsets are metres in the object frame;
/// normals are normalised (offsets with them). The surface is checked with requireSolid; a surface
/// that is not closed only warns.
/// Throws LoadError ("FILE: FAULT", one line) for unreadable files, malformed YAML, a mass that is
/// not > 0 ("mass must be > 0 kg"), no mass anywhere (telling to pass --mass), a bad unit scale,
/// pose or split plane, an empty or flat surface (naming the mesh file), and any file over
/// options.limits (naming the limit).
ObjectModel loadObject(const std::string& file, const ObjectLoadOptions& options = {});

/// True when `file` names a sidecar (ends with .object.yaml, .object.yml, or .yaml/.yml).
bool isObjectSidecarName(const std::string& file);

} // namespace graspbox
