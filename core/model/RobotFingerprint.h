#pragma once
// A 64-bit fingerprint of everything a robot's kinematics and collision geometry depend on (names,
// joint types, origins, axes, limits, mimic relations, geometry kinds, sizes, origins and mesh
// vertices and triangles), for caches of data derived from the robot alone (FNV-1a over the values'
// bytes; equal robots give equal fingerprints on any machine of the same byte order).
#include "model/RobotModel.h"

#include <cstdint>

namespace graspbox
{

std::uint64_t robotFingerprint(const RobotModel& robot);

} // namespace graspbox
