// Benchmark of the approach path (docs/path.md, "Measured figures"): the table-edge scene (the
// paper's Fig. 12), the grasp the planner finds there for seed 1 (vase, style 229), N seeds per
// planner. Prints, per
// planner: success rate, median and p95 of the segment-1 planning time and of the whole call, and
// the median roadmap size. Not a test: it asserts nothing.
//
//   graspbox_bench_path [--seeds N] [--planner PRM|LazyPRM|RRTConnect]... [--scene FILE]
#include "Quantile.h"
#include "collision/CollisionWorld.h"
#include "model/InverseKinematics.h"
#include "model/Kinematics.h"
#include "path/ApproachPlanner.h"
#include "planner/GraspPlanner.h"
#include "planner/MotionPlanner.h"
#include "planner/Workspace.h"
#include "util/Paths.h"
#include "util/Random.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

using namespace graspbox;
using bench::quantile;

int main(int argc, char** argv)
{
  int seeds = 50;
  std::vector<PathRequest::Planner> planners;
  std::string scene;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--seeds" && i + 1 < argc)
      seeds = std::atoi(argv[++i]);
    else if (a == "--planner" && i + 1 < argc)
      planners.push_back(parsePlanner(argv[++i]));
    else if (a == "--scene" && i + 1 < argc)
      scene = argv[++i];
    else
    {
      std::fprintf(stderr, "usage: %s [--seeds N] [--planner NAME]... [--scene FILE]\n", argv[0]);
      return 2;
    }
  }
  if (planners.empty())
    planners = { PathRequest::Planner::PRM, PathRequest::Planner::RRTConnect };
  if (scene.empty())
    scene = resourcePath("scenes/table_edge.scene.yaml");

  WorkspaceRequest wr;
  wr.sceneFile = scene;
  const Workspace ws = loadWorkspace(wr);
  PlanRequest plan;
  plan.search.seed = 1;
  const PlanResult planned = planGrasp(ws, plan);
  if (!planned.search.found())
  {
    std::fprintf(stderr, "no grasp for the benchmark (%s)\n", statusName(planned.search.status));
    return 1;
  }
  const PathProblem problem = pathProblemFor(ws, planned.search.grasps.front(), ws.initialPosture);
  std::printf(
    "scene %s, %d seeds, time limit 2 s, resolution 0.02 rad, one thread\n", scene.c_str(), seeds);
  std::printf("%-11s %8s %10s %10s %10s %10s %9s %9s\n", "planner", "success", "plan med",
    "plan p95", "total med", "total p95", "vertices", "straight");
  for (auto planner : planners)
  {
    std::vector<double> plan, total, vertices;
    int found = 0, straight = 0;
    std::map<std::string, int> failures;
    for (int seed = 1; seed <= seeds; ++seed)
    {
      PathRequest req;
      req.planner = planner;
      req.seed = static_cast<std::uint64_t>(seed);
      const PathResult r = planApproach(problem, req);
      if (r.found())
      {
        ++found;
        plan.push_back(r.stats.planningMs);
        total.push_back(r.stats.totalMs);
        vertices.push_back(r.stats.roadmapVertices);
        straight += r.stats.straightLine ? 1 : 0;
      }
      else
        ++failures[pathStatusName(r.status)];
    }
    std::printf("%-11s %7.0f%% %8.0fms %8.0fms %8.0fms %8.0fms %9.0f %9d\n", plannerName(planner),
      100.0 * found / seeds, quantile(plan, 0.5), quantile(plan, 0.95), quantile(total, 0.5),
      quantile(total, 0.95), quantile(vertices, 0.5), straight);
    for (const auto& [status, n] : failures)
      std::printf("            %d x %s\n", n, status.c_str());
  }
  return 0;
}
