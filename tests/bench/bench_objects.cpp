// Benchmark of real hands on real objects ("your hand, your object", docs/PERFORMANCE.md, "YCB
// objects and real hands"): the ten YCB objects of ../shared/models, each placed at rest on the
// scene's support by core (planner/ObjectPlacement.h), on each scene (default: the built-in robot,
// iiwa7 + Allegro, iiwa7 + BarrettHand, the floating Allegro), N seeds each, one confirmed grasp
// per plan. Per (scene, object): grasps found / seeds, the styles of the grasps, median and p95 ms
// of a plan that found one (timing_ms.total; the workspace warmed by one untimed plan), whether
// every grasp passed both tests, the largest distance from a contact to the object's mesh (brute
// force over its triangles, written here, not the planner's distance), and for the seeds without a
// grasp the first one's reason. Not a test: it asserts nothing.
//
//   graspbox_bench_objects [--seeds N] [--samples N] [--scene FILE]... [--object NAME]...
//                          [--models DIR]
// DIR holds NAME.urdf (default: $GRASPBOX_SHARED_DIR/models/objects/ycb/ycb).
#include "MeshDistance.h"
#include "Quantile.h"
#include "planner/GraspPlanner.h"
#include "search/MissReport.h"
#include "planner/Workspace.h"
#include "util/Error.h"
#include "util/Paths.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <string>
#include <vector>

using namespace graspbox;
using bench::quantile;

namespace
{

struct PairFigures
{
  int found = 0, runs = 0;
  bool bothTests = true;
  double worstContact = 0.0; // m
  std::vector<double> ms;
  std::map<int, int> styles;
  std::string miss;
};

PairFigures run(const Workspace& ws, int seeds, int samples)
{
  PairFigures f;
  PlanRequest warm;
  warm.search.maxSamples = 1;
  planGrasp(ws, warm);
  for (int seed = 1; seed <= seeds; ++seed)
  {
    PlanRequest req;
    req.search.seed = static_cast<std::uint64_t>(seed);
    req.search.maxSamples = samples;
    req.search.timeBudgetMs = 600000;
    const PlanResult r = planGrasp(ws, req);
    ++f.runs;
    if (!r.search.found())
    {
      if (f.miss.empty())
        f.miss = "seed " + std::to_string(seed) + ": " + whyNoGrasp(r.search);
      continue;
    }
    ++f.found;
    const Grasp& g = r.search.grasps.front();
    ++f.styles[g.styleId];
    f.ms.push_back(r.search.timing.totalMs);
    f.bothTests = f.bothTests && g.closure.forceClosure && g.closure.holds;
    for (const Contact& c : g.contacts)
      f.worstContact = std::max(f.worstContact, bench::distanceToMesh(*ws.object, c.position));
  }
  return f;
}

void print(const std::string& scene, const std::string& object, const PairFigures& f)
{
  std::string styles;
  for (const auto& [id, n] : f.styles)
    styles += (styles.empty() ? "" : " ") + std::to_string(id) + "x" + std::to_string(n);
  std::printf("%-16s %-16s %3d/%-3d %-14s %8.0f %8.0f %-5s %6.2f  %s\n", scene.c_str(),
    object.c_str(), f.found, f.runs, styles.empty() ? "-" : styles.c_str(), quantile(f.ms, 0.5),
    quantile(f.ms, 0.95), f.found ? (f.bothTests ? "yes" : "NO") : "-", f.worstContact * 1e3,
    f.miss.substr(0, 160).c_str());
}

std::string stem(const std::string& path)
{
  std::string s = path.substr(path.find_last_of('/') + 1);
  return s.substr(0, s.find('.'));
}

} // namespace

int main(int argc, char** argv)
{
  int seeds = 20, samples = 400;
  std::vector<std::string> scenes, objects;
  const char* shared = std::getenv("GRASPBOX_SHARED_DIR");
  std::string models = shared ? std::string(shared) + "/models/objects/ycb/ycb" : "";
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--seeds" && i + 1 < argc)
      seeds = std::atoi(argv[++i]);
    else if (a == "--samples" && i + 1 < argc)
      samples = std::atoi(argv[++i]);
    else if (a == "--scene" && i + 1 < argc)
      scenes.push_back(argv[++i]);
    else if (a == "--object" && i + 1 < argc)
      objects.push_back(argv[++i]);
    else if (a == "--models" && i + 1 < argc)
      models = argv[++i];
    else
    {
      std::fprintf(stderr,
        "usage: %s [--seeds N] [--samples N] [--scene FILE]... [--object NAME]... "
        "[--models DIR]\n",
        argv[0]);
      return 2;
    }
  }
  if (models.empty())
  {
    std::fprintf(stderr, "graspbox_bench_objects: give --models DIR or GRASPBOX_SHARED_DIR\n");
    return 2;
  }
  if (scenes.empty())
    for (const char* s : { "default", "iiwa7_allegro", "iiwa7_barrett", "allegro_floating" })
      scenes.push_back(resourcePath(std::string("scenes/") + s + ".scene.yaml"));
  if (objects.empty())
    objects = { "mustard_bottle", "cracker_box", "sugar_box", "gelatin_box", "tomato_soup_can",
      "banana", "mug", "power_drill", "scissors", "bowl" };

  std::printf("%d seeds per pair, %d palm samples per plan, one confirmed grasp per plan, one "
              "thread;\nms: median and p95 of timing_ms.total over the plans that found one (warm "
              "workspace);\ntests: every grasp passed force closure and holds; contact: the "
              "largest contact-to-mesh distance, mm\n\n",
    seeds, samples);
  std::printf("%-16s %-16s %7s %-14s %8s %8s %-5s %6s  %s\n", "scene", "object", "found", "styles",
    "median", "p95", "tests", "contact", "first miss");
  for (const std::string& scene : scenes)
    for (const std::string& name : objects)
    {
      WorkspaceRequest wr;
      wr.sceneFile = scene;
      wr.objectFile = models + "/" + name + ".urdf";
      try
      {
        print(stem(scene), name, run(loadWorkspace(wr), seeds, samples));
      }
      catch (const Error& e)
      {
        std::printf("%-16s %-16s error: %s\n", stem(scene).c_str(), name.c_str(), e.what());
      }
      std::fflush(stdout);
    }
  return 0;
}
