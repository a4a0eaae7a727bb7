#pragma once
// The one facade the CLI and the GUI plan through: a Workspace in, a grasp search result (and its
// trace) out, and the JSON forms documented in docs/cli.md.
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

struct PlanResult
{
  SearchResult search;
  SearchTrace trace;
  /// The closure parameters the search used (mu, k, f_max, alpha, δ_f, the final test) and whether
  /// the ellipsoid test gated, as reported in the plan JSON's "closure_parameters".
  ClosureParameters closure;
  bool ellipsoidPrefilter = false;
  /// The request's contact model override ("point", "soft_finger"; "" = each style's own, from
  /// the hand file) and gamma override.
  std::string contactModel;
  std::optional<double> torsionalFriction;
  /// Best when one style was searched by request (the paper's order, or a forced style).
  SearchRequest::StyleOrder styleOrder = SearchRequest::StyleOrder::InTurn;
};

/// Plans a grasp of the workspace's object. Throws InvalidArgument when the workspace has no hand
/// description or no object.
PlanResult planGrasp(const Workspace& ws, const PlanRequest& request);

/// The `plan --json` document. Without timing the output is byte-identical for equal seeds.
std::string planResultToJson(const Workspace& ws, const PlanResult& result, bool withTiming);
/// Human-readable summary of the plan.
std::string planResultToText(const Workspace& ws, const PlanResult& result);
/// The trace's document: io/TraceJson.h traceToJson(*ws.robot, result.trace, withTiming).

} // namespace graspbox
