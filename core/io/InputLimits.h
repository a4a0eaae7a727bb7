#pragma once
// The bounds every loader checks before it allocates anything a file asks for: file sizes, element
// counts (triangles, vertices, list lengths) and nesting depths. Limits and their reasons:
// docs/io.md, "Limits".
#include <cstdint>
#include <string>

namespace graspbox
{

/// Upper bounds on what a file may make a loader build. The defaults admit every real model the
/// project knows by a wide margin (a 5 M triangle mesh, a robot with 10 M triangles in all, hand
/// files with hundreds of styles) and refuse anything larger before it is read.
struct InputLimits
{
  // --- meshes (io/MeshLoader.h) and everything that loads meshes
  /// Bytes of one mesh file (also of an OBJ's material library and a glTF's external buffers).
  /// The default admits a binary STL of 5 M triangles (84 + 50 * 5e6 bytes).
  std::uint64_t maxMeshFileBytes = 256ull << 20;
  /// Triangles of one mesh file or one object, after triangulating polygons and instancing.
  std::uint64_t maxTriangles = 5'000'000;
  /// Vertices of one mesh file, as the file counts them (before welding).
  std::uint64_t maxVertices = 15'000'000;
  /// Bytes of an OBJ file's material library (.mtl).
  std::uint64_t maxMaterialFileBytes = 16ull << 20;

  // --- URDF (io/UrdfLoader.h)
  /// Bytes of a URDF file.
  std::uint64_t maxUrdfBytes = 16ull << 20;
  /// Triangles of all the meshes of one URDF together (each distinct file and scale counted once).
  std::uint64_t maxRobotTriangles = 10'000'000;

  // --- XML (URDF, Collada)
  /// Nesting depth of XML elements (a URDF needs 5, a Collada file rarely more than 20).
  int maxXmlDepth = 100;
  /// Elements in a URDF (a robot of 1,000 links needs about 20,000).
  std::uint64_t maxXmlElements = 200'000;
  /// Elements in a Collada file, and nodes after its <instance_node>s are expanded.
  std::uint64_t maxColladaElements = 2'000'000;

  // --- YAML (hand, scene, object sidecar and scenario files)
  /// Bytes of a YAML file.
  std::uint64_t maxYamlBytes = 4ull << 20;
  /// Nesting depth of YAML collections (a hand file needs 5).
  int maxYamlDepth = 64;
  /// Nodes of a YAML document with every alias expanded (a hand file of 100 styles has about
  /// 5,000).
  std::uint64_t maxYamlNodes = 1'000'000;
  /// Items in any one YAML or JSON list or map the project reads (names, postures, steps,
  /// contacts).
  std::uint64_t maxListItems = 4096;
  /// Fingers of a hand, and fingers of one grasp style.
  std::uint64_t maxFingers = 32;
  /// Grasp styles of a hand file.
  std::uint64_t maxStyles = 1024;

  // --- JSON (contacts files, glTF)
  /// Bytes of a JSON file (the JSON part of a glTF/GLB file included).
  std::uint64_t maxJsonBytes = 16ull << 20;
  /// Nesting depth of JSON arrays and objects (a contacts file needs 3, glTF about 6).
  int maxJsonDepth = 64;
  /// Values in a JSON document (numbers, strings, arrays, objects, ...).
  std::uint64_t maxJsonValues = 2'000'000;
};

/// The size in bytes of `file`, which must be an existing regular file of at most `maxBytes`.
/// `kind` names the file in the fault ("mesh", "URDF", ...). Throws LoadError ("FILE: FAULT", one
/// line): "no such file", "not a regular file", "cannot be opened for reading", or "the KIND file
/// is N bytes, more than the limit of M bytes (InputLimits::FIELD)".
std::uint64_t checkFileSize(
  const std::string& file, std::uint64_t maxBytes, const char* kind, const char* limitName);

/// The whole content of `file` after checkFileSize. Throws what checkFileSize throws, and
/// LoadError "cannot be read" on a read error.
std::string readBoundedFile(
  const std::string& file, std::uint64_t maxBytes, const char* kind, const char* limitName);

} // namespace graspbox
