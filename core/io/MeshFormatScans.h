#pragma once
// The pre-scans of the simple mesh formats (STL, OBJ, PLY, OFF) behind prescanMesh
// (io/MeshPrescan.h), for io/ only: each checks one format's
// counts against the file's size and the limits and throws LoadError(file, fault) on the first
// excess. `size` is the file's size in bytes, already within limits.maxMeshFileBytes.
#include "io/MeshPrescan.h"

namespace graspbox
{

MeshPrescan prescanStl(const std::string& file, std::uint64_t size, const InputLimits& limits);
MeshPrescan prescanObj(const std::string& file, std::uint64_t size, const InputLimits& limits);
MeshPrescan prescanPly(const std::string& file, std::uint64_t size, const InputLimits& limits);
MeshPrescan prescanOff(const std::string& file, std::uint64_t size, const InputLimits& limits);

/// Throws LoadError when triangles > limits.maxTriangles or vertices > limits.maxVertices.
void checkMeshCounts(const std::string& file, const std::string& format, std::uint64_t triangles,
  std::uint64_t vertices, const InputLimits& limits);

} // namespace graspbox
