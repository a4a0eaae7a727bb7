// Benchmark of the object's preparation for the search (docs/PERFORMANCE.md, "OCPs of scanned
// meshes"): per object file, the OCPs (objectOcps: the hand split planes or the automatic split,
// with its fall-back to one box) and the convex pieces the search's distance queries use
// (objectConvexPieces: one convex hull per OCP region), each the median of N repetitions after one
// warm-up (wall clock; the CPU column sums both parts' process CPU time, the figure to compare on a
// busy machine). Prints one row per object and the largest of each column. Not a test: it asserts
// nothing.
//
//   graspbox_bench_ocp [--reps N] [OBJECT_FILE]...   (no file: the paper's three objects)
#include "Quantile.h"
#include "io/ObjectLoader.h"
#include "search/GraspSearch.h"
#include "util/Error.h"
#include "util/Paths.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

using namespace graspbox;
using bench::quantile;

namespace
{

double cpuMs()
{
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

/// Median wall and CPU milliseconds of f over `reps` runs after one warm-up run.
template <class F>
std::pair<double, double> medianMs(int reps, F&& f)
{
  f(); // warm-up: page faults, allocator
  std::vector<double> wall, cpu;
  for (int i = 0; i < reps; ++i)
  {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpuMs();
    f();
    cpu.push_back(cpuMs() - c0);
    wall.push_back(
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  return { quantile(wall, 0.5), quantile(cpu, 0.5) };
}

} // namespace

int main(int argc, char** argv)
{
  int reps = 5;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--reps" && i + 1 < argc)
      reps = std::max(1, std::atoi(argv[++i]));
    else if (a == "--help" || a == "-h")
    {
      std::printf("usage: graspbox_bench_ocp [--reps N] [OBJECT_FILE]...\n");
      return 0;
    }
    else
      files.push_back(a);
  }
  if (files.empty())
    for (const char* name : { "vase", "cellular_phone", "shaver" })
      files.push_back(resourcePath(std::string("objects/") + name + ".object.yaml"));

  std::printf("%-20s %9s %4s %8s %9s %8s %8s\n", "object", "triangles", "OCPs", "OCPs ms",
    "pieces ms", "sum ms", "CPU ms");
  double worstOcp = 0.0, worstPieces = 0.0, worstSum = 0.0, worstCpu = 0.0;
  for (const std::string& file : files)
  {
    ObjectModel object;
    try
    {
      object = loadObject(file);
    }
    catch (const Error& e)
    {
      std::fprintf(stderr, "%s\n", e.what());
      return 1;
    }
    std::vector<ObjectConvexPolygon> ocps;
    const auto [ocpMs, ocpCpu] = medianMs(reps, [&] { ocps = objectOcps(object); });
    const auto [piecesMs, piecesCpu] =
      medianMs(reps, [&] { (void)objectConvexPieces(object, ocps); });
    const std::string name =
      object.name.empty() ? std::filesystem::path(file).stem().string() : object.name;
    std::printf("%-20s %9zu %4zu %8.1f %9.1f %8.1f %8.1f\n", name.c_str(),
      object.mesh.triangles.size(), ocps.size(), ocpMs, piecesMs, ocpMs + piecesMs,
      ocpCpu + piecesCpu);
    worstOcp = std::max(worstOcp, ocpMs);
    worstPieces = std::max(worstPieces, piecesMs);
    worstSum = std::max(worstSum, ocpMs + piecesMs);
    worstCpu = std::max(worstCpu, ocpCpu + piecesCpu);
  }
  std::printf("%-20s %9s %4s %8.1f %9.1f %8.1f %8.1f\n", "largest", "", "", worstOcp, worstPieces,
    worstSum, worstCpu);
  return 0;
}
