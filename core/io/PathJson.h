#pragma once
// The path planner's results as documents (formats: docs/path.md, "Outputs").
#include "path/ApproachPlanner.h"

#include <string>
#include <vector>

namespace graspbox
{

/// JSON of a result: {"found", "status", "reason", "planner", "segments": [{"name", "waypoints"}],
/// "trajectory": [{"t", "q": {joint: value}}], "roadmap": {"vertices": [[x, y, z]...] (palm
/// positions), "edges": [[i, j]...]}, "stats": {...}, "trace": [...], and "timing_ms": {...} when
/// withTiming}. Without timing the text is reproducible for a seed (deterministic planners).
std::string pathResultToJson(const RobotModel& robot, const PathResult& result, bool withTiming);

/// CSV of a trajectory: a header "t,<joint name>..." (every movable joint, in variable order), then
/// one line per point; 12 significant digits.
std::string trajectoryToCsv(
  const RobotModel& robot, const std::vector<TrajectoryPoint>& trajectory);

} // namespace graspbox
