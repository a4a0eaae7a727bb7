#pragma once
// The grasp search's trace as a document (`graspbox-cli plan --trace FILE.json`).
#include "model/RobotModel.h"
#include "search/SearchTrace.h"

#include <string>

namespace graspbox
{

/// {"events": [{stage, style, ok, reason, sample, candidate, finger, delta, q, contacts, value,
/// time_ms}, ...]} (q as joint name to value, time_ms only withTiming).
std::string traceToJson(const RobotModel& robot, const SearchTrace& trace, bool withTiming);

} // namespace graspbox
