#pragma once
// The glTF part of prescanMesh (io/MeshPrescan.h), for io/ only. See the .cpp for what is checked.
#include "io/MeshPrescan.h"

namespace graspbox
{

/// Checks a glTF file of `size` bytes (already within limits.maxMeshFileBytes) against the limits;
/// throws LoadError(file, fault) on the first excess.
MeshPrescan prescanGltf(const std::string& file, std::uint64_t size, const InputLimits& limits);

} // namespace graspbox
