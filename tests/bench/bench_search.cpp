// Benchmark of the grasp search (Algorithm 1; docs/PERFORMANCE.md, "Grasp search"): the paper's
// three objects (vase, cellular phone, shaver) on the built-in scene, N seeds each, one confirmed
// grasp per plan (count 1), in three pipelines: the default (only exact tests reject, cheapest
// first), the paper's (the ellipsoid pre-filter of eq. 3 rejects first; SearchRequest::prefilter)
// and the baseline (SearchRequest::finalTestEveryCandidate: the whole final test on every
// candidate that reaches it).
// The workspace's cache (planner/Workspace.h) keeps the robot's and the object's collision geometry
// and the OCPs between plans; the "cold" row plans without it (the first plan after loading), on at
// most 10 seeds. Prints, per object and mode: success rate, median and p95 of the whole plan and
// the median of each stage, over the seeds that found a grasp; then the ratio of the two modes. Not
// a test: it asserts nothing.
//
//   graspbox_bench_search [--seeds N] [--object FILE]...
#include "Quantile.h"
#include "planner/GraspPlanner.h"
#include "planner/Workspace.h"
#include "util/Paths.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace graspbox;
using bench::quantile;

namespace
{

struct Figures
{
  int found = 0;
  int runs = 0;
  std::vector<double> total, wall, ocp, palmPose, ik, finger, collision, ellipsoid, final, samples,
    finalCalls;
};

enum class Mode
{
  Default,
  Paper,
  Every
};

Figures run(const Workspace& ws, int seeds, Mode mode, bool trace = false)
{
  Figures f;
  for (int seed = 1; seed <= seeds; ++seed)
  {
    PlanRequest req;
    req.search.seed = static_cast<std::uint64_t>(seed);
    req.search.finalTestEveryCandidate = mode == Mode::Every;
    if (mode == Mode::Paper)
      req.search.prefilter = SearchRequest::Prefilter::Ellipsoid;
    req.trace = trace;
    const auto t0 = std::chrono::steady_clock::now();
    const PlanResult r = planGrasp(ws, req);
    const double wall =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ++f.runs;
    if (!r.search.found())
      continue;
    ++f.found;
    const StageTimes& t = r.search.timing;
    f.total.push_back(t.totalMs);
    f.wall.push_back(wall);
    f.ocp.push_back(t.ocpMs);
    f.palmPose.push_back(t.palmPoseMs);
    f.ik.push_back(t.ikMs);
    f.finger.push_back(t.fingerMs);
    f.collision.push_back(t.collisionMs);
    f.ellipsoid.push_back(t.ellipsoidMs);
    f.final.push_back(t.finalMs);
    f.samples.push_back(r.search.samples);
    // Candidates that reached the final test: those it rejected plus the one it confirmed.
    f.finalCalls.push_back(r.search.rejections.qhull + 1);
  }
  return f;
}

void print(const char* object, const char* mode, const Figures& f)
{
  auto med = [](const std::vector<double>& v) { return quantile(v, 0.5); };
  std::printf("%-15s %-9s %3d/%-3d %8.1f %8.1f %8.1f | %6.1f %6.1f %6.1f %6.1f %6.1f %6.2f %6.1f | "
              "%5.0f %5.0f\n",
    object, mode, f.found, f.runs, med(f.total), quantile(f.total, 0.95), med(f.wall), med(f.ocp),
    med(f.palmPose), med(f.ik), med(f.finger), med(f.collision), med(f.ellipsoid), med(f.final),
    med(f.samples), med(f.finalCalls));
}

} // namespace

int main(int argc, char** argv)
{
  int seeds = 100;
  std::vector<std::string> objects;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--seeds" && i + 1 < argc)
      seeds = std::atoi(argv[++i]);
    else if (a == "--object" && i + 1 < argc)
      objects.push_back(argv[++i]);
    else
    {
      std::fprintf(stderr, "usage: %s [--seeds N] [--object FILE]...\n", argv[0]);
      return 2;
    }
  }
  if (objects.empty())
    for (const char* name : { "vase", "cellular_phone", "shaver" })
      objects.push_back(resourcePath(std::string("objects/") + name + ".object.yaml"));

  std::printf(
    "built-in scene, %d seeds per object and mode, one confirmed grasp per plan, one thread\n"
    "times in ms: median (p95) of the plan over the seeds that found one, wall = the whole\n"
    "planGrasp call; stage medians; samples = palm samples, final = final-test calls;\n"
    "cold = no workspace cache (at most 10 seeds), default = only exact tests reject,\n"
    "ellipsoid = the paper's pipeline (eq. 3 pre-filter), every = the whole final test on\n"
    "every candidate, traced = the default recording every step (PlanRequest::trace)\n\n",
    seeds);
  std::printf("%-15s %-9s %7s %8s %8s %8s | %6s %6s %6s %6s %6s %6s %6s | %5s %5s\n", "object",
    "mode", "found", "median", "p95", "wall", "OCP", "palm", "IK", "finger", "coll", "ellip",
    "final", "smpl", "final");
  for (const std::string& file : objects)
  {
    WorkspaceRequest wr;
    wr.objectFile = file;
    const Workspace ws = loadWorkspace(wr);
    // Cold: no workspace models, every plan builds the robot's and the object's collision
    // geometry, the self-collision filter and the OCPs, as loading the workspace does.
    Workspace cold = ws;
    cold.models = nullptr;
    const Figures first = run(cold, std::min(seeds, 10), Mode::Default);
    const Figures byDefault = run(ws, seeds, Mode::Default);
    const Figures paper = run(ws, seeds, Mode::Paper);
    const Figures every = run(ws, seeds, Mode::Every);
    const Figures traced = run(ws, seeds, Mode::Default, true);
    print(ws.object->name.c_str(), "cold", first);
    print(ws.object->name.c_str(), "default", byDefault);
    print(ws.object->name.c_str(), "ellipsoid", paper);
    print(ws.object->name.c_str(), "every", every);
    print(ws.object->name.c_str(), "traced", traced);
    const double d = quantile(byDefault.total, 0.5), p = quantile(paper.total, 0.5),
                 e = quantile(every.total, 0.5);
    std::printf("%-15s ratio of medians to the final test on every candidate: default %.2f, "
                "ellipsoid pre-filter %.2f\n\n",
      ws.object->name.c_str(), e > 0 ? d / e : 0.0, e > 0 ? p / e : 0.0);
  }
  return 0;
}
