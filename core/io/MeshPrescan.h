#pragma once
// The check of a mesh file before assimp reads it: the format must be one the project can bound,
// and every count in the file (header counts, list lengths, accessor sizes, instancing) must fit in
// the file's size and in the limits of io/InputLimits.h. Reads headers, or streams the file in
// pieces of 1 MiB where the format has no counts (OBJ, ASCII STL): memory stays small whatever the
// file. Formats and checks: docs/io.md, "Limits".
#include "io/InputLimits.h"

#include <cstdint>
#include <string>
#include <vector>

namespace graspbox
{

/// What the file says it holds, as far as the pre-scan could tell without parsing the geometry.
struct MeshPrescan
{
  std::string format;      ///< "binary STL", "ASCII STL", "OBJ", "ASCII PLY", ...
  std::uint64_t bytes = 0; ///< file size
  std::uint64_t triangles =
    0;                        ///< triangles the file claims (polygons counted as n - 2 where known)
  std::uint64_t vertices = 0; ///< vertices the file claims (before welding)
  /// Files beside it that the format reads and that exist (an OBJ's material libraries), as
  /// paths usable from the working directory.
  std::vector<std::string> sideFiles;
};

/// The extensions loadMesh accepts, lower case with the dot: .stl .obj .ply .off .dae .gltf .glb.
const std::vector<std::string>& supportedMeshExtensions();

/// "stl, obj, ply, off, dae, gltf, glb", for messages.
std::string supportedMeshFormatList();

/// Checks `file` against `limits` before anything is allocated from its content. Throws LoadError
/// ("FILE: FAULT", one line) for a missing or non-regular file, a file over
/// limits.maxMeshFileBytes, an extension not in supportedMeshExtensions ("unsupported mesh format
/// '.x' (supported: ...)"), a count the file cannot hold ("header claims N vertices (at least M
/// bytes) but the file has K bytes"), a count over maxTriangles or maxVertices, nesting over
/// maxXmlDepth (Collada), glTF accessors, buffer views or buffers out of their bounds, and an ASCII
/// STL facet without exactly 3 vertices.
MeshPrescan prescanMesh(const std::string& file, const InputLimits& limits);

} // namespace graspbox
