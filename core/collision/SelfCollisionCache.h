#pragma once
// The always-ignored link pairs of a robot (collision/SelfCollisionFilter.h) kept on disk between
// runs, keyed by the robot's fingerprint, the sampling seed and the sample count: the filter's 200
// postures are the largest part of a cold start (docs/PERFORMANCE.md). The folder is
// $GRASPBOX_CACHE_DIR, else $XDG_CACHE_HOME/graspbox, else ~/.cache/graspbox; GRASPBOX_NO_CACHE=1
// (or no such folder that can be made) computes every time. A file that does not match the robot
// (a link name it lacks, a malformed line) is ignored and rewritten; writes are atomic.
#include "model/RobotModel.h"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace graspbox
{

/// computeAlwaysIgnoredPairs(robot, Random(seed), samples), read from the cache when it is there.
std::vector<std::pair<int, int>> cachedAlwaysIgnoredPairs(
  const RobotModel& robot, std::uint64_t seed, int samples = 200);

/// The cache folder in use ("" when caching is off).
std::string selfCollisionCacheDir();

} // namespace graspbox
