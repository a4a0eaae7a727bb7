#pragma once
// The Collada part of prescanMesh (io/MeshPrescan.h), for io/ only. See the .cpp for what is
// checked.
#include "io/MeshPrescan.h"

namespace graspbox
{

/// Checks a Collada file of `size` bytes (already within limits.maxMeshFileBytes) against the
/// limits; throws LoadError(file, fault) on the first excess.
MeshPrescan prescanCollada(const std::string& file, std::uint64_t size, const InputLimits& limits);

} // namespace graspbox
