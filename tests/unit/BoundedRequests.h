#pragma once
// Requests for the tests whose verdicts must not depend on the machine's speed. The grasp search
// is bounded by its palm sample budget (SearchRequest::maxSamples) and the approach path by the
// roadmap's size (PathRequest::maxRoadmapVertices) and the simplifier's fixed number of rounds;
// both are deterministic for a seed. The product's wall-clock limits stay, set here far beyond any
// bounded run (kSafetyNetSeconds): they only end a hang, and a test that reaches one fails with a
// message saying so instead of passing or failing by the clock. Also the built-in workspace the
// planner tests start from.
#include "TestSupport.h"
#include "path/ApproachPlanner.h"
#include "planner/GraspPlanner.h"
#include "planner/Workspace.h"
#include "search/GraspSearch.h"

#include <cstdlib>
#include <gtest/gtest.h>
#include <string>

namespace graspbox::test
{

/// The built-in default scene (arm/hand, table, vase), resources from the source tree.
inline Workspace defaultWorkspace()
{
  setenv("GRASPBOX_DATA_DIR", resources().c_str(), 1);
  return loadWorkspace({});
}

/// The built-in scene with resources/objects/`object` (e.g. "cellular_phone.object.yaml").
inline Workspace builtInSceneWith(const std::string& object)
{
  setenv("GRASPBOX_DATA_DIR", resources().c_str(), 1);
  WorkspaceRequest wr;
  wr.objectFile = resources() + "/objects/" + object;
  return loadWorkspace(wr);
}

/// Wall-clock safety net of every bounded test request, s.
constexpr double kSafetyNetSeconds = 900.0;

inline std::string safetyNetMessage(const char* what)
{
  return std::string(what) + " reached the test's wall-clock safety net of " +
    std::to_string(static_cast<int>(kSafetyNetSeconds)) +
    " s: the test's bound is a count (samples, roadmap vertices), so the machine is far too slow "
    "or the planner hangs";
}

/// The default plan request, bounded by samples only.
inline PlanRequest testPlanRequest()
{
  PlanRequest r;
  r.search.timeBudgetMs = kSafetyNetSeconds * 1000.0;
  return r;
}

/// The default path request, bounded by roadmap vertices and the simplifier's rounds only.
inline PathRequest testPathRequest()
{
  PathRequest r;
  r.timeLimit = kSafetyNetSeconds;
  r.simplifyTimeLimit = kSafetyNetSeconds;
  return r;
}

/// planGrasp that fails the test when the safety net ended the search. A request whose time budget
/// is not the safety net (a test of the time budget itself) is passed through unchecked.
inline PlanResult planGraspBounded(const Workspace& ws, const PlanRequest& request)
{
  PlanResult r = planGrasp(ws, request);
  if (request.search.timeBudgetMs >= kSafetyNetSeconds * 1000.0 && !request.search.cancelled)
    EXPECT_NE(r.search.status, SearchStatus::Timeout) << safetyNetMessage("the grasp search");
  return r;
}

/// planGraspBounded of the default request (testPlanRequest) with at most `samples` palm samples.
inline PlanResult planWithSamples(const Workspace& ws, int samples)
{
  PlanRequest request = testPlanRequest();
  request.search.maxSamples = samples;
  return planGraspBounded(ws, request);
}

/// planApproach that fails the test when the safety net ended the segment-1 planner.
inline PathResult planApproachBounded(const PathProblem& problem, const PathRequest& request)
{
  PathResult r = planApproach(problem, request);
  if (request.timeLimit >= kSafetyNetSeconds && !request.cancelled)
    EXPECT_NE(r.status, PathStatus::Timeout)
      << safetyNetMessage("the path planner") << " (" << r.reason << ")";
  return r;
}

} // namespace graspbox::test
