#pragma once
// Robots (and one-link objects) from URDF files.
#include "io/InputLimits.h"
#include "model/RobotModel.h"

#include <string>
#include <vector>

namespace graspbox
{

struct UrdfLoadOptions
{
  /// Folders searched for package://NAME/..., before $ROS_PACKAGE_PATH (see io/PackagePath.h).
  std::vector<std::string> packagePaths;
  /// Also search the colon-separated folders of $ROS_PACKAGE_PATH.
  bool useRosPackagePath = true;
  /// File size, XML depth and element count of the URDF, the triangles of all its meshes together
  /// (maxRobotTriangles) and every limit of each mesh (io/MeshLoader.h).
  InputLimits limits;
};

/// Reads a URDF into a RobotModel: links with their visual and collision geometry (box, cylinder,
/// sphere, mesh with its scale; several per link; material colours, also by name from the robot's
/// <material>s), inertial masses, and revolute/continuous/prismatic/fixed joints with origin, unit
/// axis, limits (lower, upper, velocity, effort) and <mimic>. Mesh filenames are resolved with
/// resolveResourcePath (package://, file://, relative to the URDF's folder) and loaded once each
/// through loadMesh (metres; the scale attribute applied). Textures that are absent only warn.
/// Throws LoadError (what() = "FILE: FAULT", one line, FILE the URDF) when the file is missing,
/// the XML is malformed ("malformed URDF: line N: ..."), a number is NaN or infinite, a joint is
/// floating or planar ("unsupported joint type"), an axis is zero, a mesh is missing or unreadable
/// (naming the mesh), or the tree is invalid (RobotModel's checks: a joint cycle, a link that is
/// its own parent or the child of two joints, ...). Before any XML parser runs, the text is checked
/// against options.limits (size, XML nesting depth, element count; "FILE: XML elements nested
/// deeper than 100 levels (InputLimits::maxXmlDepth)"); before any mesh is loaded, every mesh is
/// pre-scanned and their triangles summed ("... more than N triangles in all its meshes
/// (InputLimits::maxRobotTriangles)").
RobotModel loadUrdf(const std::string& file, const UrdfLoadOptions& options = {});

/// loadUrdf for a URDF already in memory: `sourceName` is the FILE of the errors, relative mesh
/// paths are resolved against `baseDir`.
RobotModel loadUrdfFromString(const std::string& xml, const std::string& sourceName,
  const std::string& baseDir, const UrdfLoadOptions& options = {});

} // namespace graspbox
