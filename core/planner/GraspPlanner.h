#pragma once
// The one facade the CLI and the GUI plan through: a Workspace in, a grasp search result (and its
// trace) out (io/PlanJson.h writes its JSON document, docs/cli.md).
#include "io/PlanJson.h"
#include "planner/Workspace.h"
#include "search/GraspSearch.h"

#include <functional>
#include <optional>
#include <string>

namespace graspbox
{

struct PlanRequest
{
  SearchRequest search; ///< its trace pointer is ignored: set `trace` instead
  bool trace = false;   ///< record every step into PlanResult::trace
  /// Polled during the search; returning true cancels it (status Timeout, reason "cancelled").
  std::function<bool()> cancelled;
};

/// Plans a grasp of the workspace's object. Throws InvalidArgument when the workspace has no hand
/// description or no object.
PlanResult planGrasp(const Workspace& ws, const PlanRequest& request);

/// The workspace as a plan document's context (io/PlanJson.h): its robot, hand, initial posture
/// and object pose; the pointers are the workspace's.
PlanContext planContextOf(const Workspace& ws);
/// The `plan --json` document of a plan in `ws`: io/PlanJson.h planResultToJson with
/// planContextOf(ws).
std::string planResultToJson(const Workspace& ws, const PlanResult& result, bool withTiming);
/// Human-readable summary of the plan.
std::string planResultToText(const Workspace& ws, const PlanResult& result);
/// The trace's document: io/TraceJson.h traceToJson(*ws.robot, result.trace, withTiming).

} // namespace graspbox
