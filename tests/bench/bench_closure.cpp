// Closure tests for 4 contacts, k = 8 (the paper's final-test size): force closure + epsilon by
// the qhull union hull (the reference) and by the expanding-polytope search (the default), the
// fast LP hold test, the ellipsoid test (eq. 3), the whole default evaluation next to the whole
// evaluation on the union hull, and the paper's combination hull (6,561 points).
// Run: graspbox_bench_closure  (numbers recorded in docs/closure.md and docs/PERFORMANCE.md)
#include "closure/ClosureTest.h"
#include "closure/EllipsoidTest.h"
#include "closure/ExpandingPolytope.h"
#include "closure/HoldTest.h"
#include "closure/WrenchHull.h"

#include <benchmark/benchmark.h>

using namespace graspbox;

namespace
{
// Four fingertips on a 10 cm cube: two on the +-x faces high, two on the +-y faces low.
std::vector<Contact> cubeGrasp()
{
  return { Contact{ { 0.05, 0.0, 0.02 }, { -1, 0, 0 }, -1 },
    Contact{ { -0.05, 0.0, 0.02 }, { 1, 0, 0 }, -1 },
    Contact{ { 0.0, 0.05, -0.02 }, { 0, -1, 0 }, -1 },
    Contact{ { 0.0, -0.05, -0.02 }, { 0, 1, 0 }, -1 } };
}

struct Setup
{
  std::vector<Contact> contacts = cubeGrasp();
  ClosureParameters params;
  double rho = effectiveRho(contacts, params);
  WrenchMatrix W = primitiveWrenches(contacts, params, rho);
  Wrench wHold = holdingWrench(params);
};
} // namespace

static void BM_PrimitiveWrenches(benchmark::State& state)
{
  Setup s;
  for (auto _ : state)
    benchmark::DoNotOptimize(primitiveWrenches(s.contacts, s.params, s.rho));
}
BENCHMARK(BM_PrimitiveWrenches)->Unit(benchmark::kMicrosecond);

static void BM_UnionHullEpsilon(benchmark::State& state)
{
  Setup s;
  int facets = 0;
  for (auto _ : state)
  {
    const UnionHullResult r = unionHullTest(s.W);
    facets = r.facets;
    benchmark::DoNotOptimize(r.epsilon);
  }
  state.counters["facets"] = facets;
}
BENCHMARK(BM_UnionHullEpsilon)->Unit(benchmark::kMillisecond);

static void BM_ExpandingPolytopeEpsilon(benchmark::State& state)
{
  Setup s;
  int facets = 0, points = 0, created = 0;
  for (auto _ : state)
  {
    const ExpandingPolytopeResult r = expandingPolytopeTest(s.W);
    facets = r.facets;
    points = r.points;
    created = r.createdFacets;
    benchmark::DoNotOptimize(r.epsilon);
  }
  state.counters["facets"] = facets;
  state.counters["points"] = points;
  state.counters["created"] = created;
}
BENCHMARK(BM_ExpandingPolytopeEpsilon)->Unit(benchmark::kMicrosecond);

static void BM_FastHoldTest(benchmark::State& state)
{
  Setup s;
  int pivots = 0;
  for (auto _ : state)
  {
    const HoldResult r = holdTestFast(s.W, s.params.k, s.params.f_max, s.wHold);
    pivots = r.iterations;
    benchmark::DoNotOptimize(r.margin);
  }
  state.counters["pivots"] = pivots;
}
BENCHMARK(BM_FastHoldTest)->Unit(benchmark::kMicrosecond);

static void BM_EllipsoidTest(benchmark::State& state)
{
  Setup s;
  for (auto _ : state)
    benchmark::DoNotOptimize(ellipsoidTest(s.contacts, s.params, s.wHold, s.rho).value);
}
BENCHMARK(BM_EllipsoidTest)->Unit(benchmark::kMicrosecond);

static void BM_EvaluateClosureFast(benchmark::State& state)
{
  Setup s;
  for (auto _ : state)
    benchmark::DoNotOptimize(evaluateClosure(s.contacts, s.params).closed);
}
BENCHMARK(BM_EvaluateClosureFast)->Unit(benchmark::kMicrosecond);

static void BM_EvaluateClosureHull(benchmark::State& state)
{
  Setup s;
  s.params.forceClosureTest = ClosureParameters::ForceClosureTest::UnionHull;
  for (auto _ : state)
    benchmark::DoNotOptimize(evaluateClosure(s.contacts, s.params).closed);
}
BENCHMARK(BM_EvaluateClosureHull)->Unit(benchmark::kMillisecond);

static void BM_CombinationHull(benchmark::State& state)
{
  Setup s;
  int facets = 0;
  std::size_t points = 0;
  for (auto _ : state)
  {
    const CombinationHullResult r =
      combinationHullTest(s.W, s.params.k, s.params.f_max, s.wHold, 10000);
    facets = r.facets;
    points = r.points;
    benchmark::DoNotOptimize(r.margin);
  }
  state.counters["points"] = static_cast<double>(points);
  state.counters["facets"] = facets;
}
BENCHMARK(BM_CombinationHull)->Unit(benchmark::kMillisecond)->Iterations(2);

BENCHMARK_MAIN();
