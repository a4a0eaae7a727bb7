#pragma once
// Triangle meshes from files (STL ASCII/binary, OBJ, PLY ASCII/binary, OFF, Collada, glTF 2.0 and
// GLB), merged into one welded Mesh in metres. Other formats are refused: only these are checked
// against the limits of io/InputLimits.h before assimp reads them.
#include "geometry/Mesh.h"
#include "io/InputLimits.h"

#include <cstddef>
#include <string>
#include <vector>

namespace graspbox
{

struct MeshLoadOptions
{
  /// File units -> metres (0.001 for a file in millimetres). Finite, > 0.
  double unitScale = 1.0;
  /// Vertices closer than this (metres, after scaling) become one; 0 welds exact duplicates only.
  double weldTolerance = 0.0;
  /// Collada only: apply the file's <up_axis> the way assimp does (rotating a Z_UP file into
  /// assimp's Y-up). Off by default: the file's own axes are kept, as ROS tools do for URDF meshes.
  /// The <unit meter=...> of a Collada file is always applied.
  bool colladaUpAxis = false;
  /// File size, triangle and vertex limits (and the others of InputLimits) checked before and
  /// after assimp reads the file.
  InputLimits limits;
};

/// What loadMesh did beyond the result, for callers and tests that care.
struct MeshLoadStats
{
  std::size_t subMeshes = 0;                ///< meshes in the file's scene (after node transforms)
  std::size_t inputTriangles = 0;           ///< triangles read, before dropping degenerate ones
  std::size_t weldedVertices = 0;           ///< vertices removed by welding duplicate positions
  std::size_t degenerateTriangles = 0;      ///< zero-area triangles dropped (a warning is logged)
  std::vector<std::string> missingTextures; ///< texture files the materials name but are absent
};

/// Loads every triangle of `file` into one Mesh: node transforms are baked in, polygons are
/// triangulated, points and lines ignored, vertices with equal positions (across sub-meshes too)
/// welded so that closedness can be checked, coordinates multiplied by options.unitScale.
/// Zero-area triangles are dropped with a warning through util/Log.h; textures named by the
/// materials but absent are reported with a warning, never an error. Assimp's own logging stays
/// off. Before assimp sees the file, prescanMesh (io/MeshPrescan.h) checks its format and every
/// count in it against its size and options.limits; after, the triangles and vertices assimp built
/// are checked against the limits again. Throws LoadError (what() = "FILE: FAULT", one line) for a
/// missing or unreadable file, an unsupported format ("unsupported mesh format '.x' (supported:
/// ...)"), a file or a count over a limit or beyond the file's size (naming the limit), a malformed
/// file (with assimp's reason), no triangles, or any non-finite coordinate (with the count).
/// Throws InvalidArgument for a bad options.unitScale/weldTolerance.
Mesh loadMesh(
  const std::string& file, const MeshLoadOptions& options = {}, MeshLoadStats* stats = nullptr);

/// How far a loaded surface is from a closed 2-manifold. A welded mesh can be boundary-free (its
/// volume by the divergence theorem is exact) and still fail isClosed() where two sheets touch
/// along an edge (several YCB scans have such pinch points).
struct EdgeReport
{
  std::size_t edges = 0;            ///< undirected edges
  std::size_t boundaryEdges = 0;    ///< edges whose uses a->b and b->a do not balance
  std::size_t nonManifoldEdges = 0; ///< edges used by more than two triangles
  bool boundaryFree() const
  {
    return boundaryEdges == 0;
  }
};
EdgeReport checkEdges(const Mesh& mesh);

/// True when the file name's extension is one loadMesh reads (stl, obj, ply, off, dae, gltf, glb;
/// case-insensitive). A cheap dispatch test, not a guarantee.
bool isMeshFileName(const std::string& file);

} // namespace graspbox
