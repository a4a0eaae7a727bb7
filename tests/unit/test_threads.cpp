// Planning on several threads at once: each thread with its own request and seed, all sharing one
// const Workspace (its models and its cache), gives exactly what one thread gives, plan by plan.
// The expectation is computed independently of any threading: the same plans run one after the
// other on a workspace of their own. CI also runs this file under ThreadSanitizer
// (tools/dev.sh test, the TSan tree), which reports any data race the threads reach.
#include "BoundedRequests.h"
#include "MeshBuilders.h"
#include "io/PathJson.h"
#include "path/ApproachPlanner.h"
#include "planner/GraspPlanner.h"
#include "planner/MotionPlanner.h"
#include "planner/Workspace.h"

#include <gtest/gtest.h>
#include <string>
#include <thread>
#include <vector>

using namespace graspbox;

namespace
{

PlanRequest boundedRequest(std::uint64_t seed)
{
  PlanRequest r = test::testPlanRequest();
  r.search.seed = seed;
  r.search.maxSamples = 40;
  return r;
}

std::string planJson(const Workspace& ws, std::uint64_t seed)
{
  return planResultToJson(ws, test::planGraspBounded(ws, boundedRequest(seed)), false);
}

// The plans of `seeds` on one thread each, all started together on `ws`.
std::vector<std::string> planOnThreads(const Workspace& ws, const std::vector<std::uint64_t>& seeds)
{
  std::vector<std::string> out(seeds.size());
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < seeds.size(); ++i)
    threads.emplace_back([&, i] { out[i] = planJson(ws, seeds[i]); });
  for (std::thread& t : threads)
    t.join();
  return out;
}

} // namespace

TEST(Threads, FourSeedsOnFourThreadsEqualOneThread)
{
  const std::vector<std::uint64_t> seeds{ 1, 2, 3, 4 };
  std::vector<std::string> expected;
  {
    const Workspace alone = test::defaultWorkspace();
    for (std::uint64_t s : seeds)
      expected.push_back(planJson(alone, s));
  }
  // A fresh workspace: its cache (robot world, self-collision filter, the object's OCPs and
  // collision geometry) is filled by whichever thread comes first, while the others wait.
  const Workspace shared = test::defaultWorkspace();
  const std::vector<std::string> got = planOnThreads(shared, seeds);
  int found = 0;
  for (std::size_t i = 0; i < seeds.size(); ++i)
  {
    EXPECT_EQ(got[i], expected[i]) << "seed " << seeds[i];
    found += expected[i].find("\"found\": true") != std::string::npos ||
      expected[i].find("\"found\":true") != std::string::npos;
  }
  // The comparison means something only when the plans differ from each other.
  EXPECT_NE(expected[0], expected[1]);
  EXPECT_GT(found, 0);
  // A second round on the now warm cache: still the same plans.
  EXPECT_EQ(planOnThreads(shared, seeds), expected);
}

TEST(Threads, SameSeedOnFourThreadsGivesFourEqualPlans)
{
  const Workspace ws = test::builtInSceneWith("cellular_phone.object.yaml");
  const std::string one = planJson(ws, 5);
  const std::vector<std::string> got = planOnThreads(ws, { 5, 5, 5, 5 });
  for (const std::string& g : got)
    EXPECT_EQ(g, one);
}

TEST(Threads, PathsOnTwoThreadsEqualOneThread)
{
  // OMPL draws its samplers' seeds from one process-wide generator; path planning holds it for
  // its whole run (path/ApproachPlanner.h), so concurrent paths are still each their seed's.
  const Workspace ws = test::defaultWorkspace();
  const PlanResult plan = test::planGraspBounded(ws, boundedRequest(1));
  ASSERT_TRUE(plan.search.found());
  const Grasp& grasp = plan.search.grasps.front();
  auto pathJson = [&](std::uint64_t seed)
  {
    PathRequest r = test::testPathRequest();
    r.seed = seed;
    r.maxRoadmapVertices = 150;
    return pathResultToJson(*ws.robot, planGraspPath(ws, grasp, ws.initialPosture, r), false);
  };
  const std::string a = pathJson(11), b = pathJson(12);
  std::string ta, tb;
  std::thread t1([&] { ta = pathJson(11); });
  std::thread t2([&] { tb = pathJson(12); });
  t1.join();
  t2.join();
  EXPECT_EQ(ta, a);
  EXPECT_EQ(tb, b);
}

TEST(Threads, ASurfaceCoverBuildingInTheBackgroundServesConcurrentQueries)
{
  // A 16k-triangle sphere (a scan's size: it gets a surface cover, built on the prebuild's thread
  // while four threads, each with its own copy of the model, query it), against the same queries
  // on a model of its own, one thread.
  const Mesh scan = makeSphere(0.05, 64, 128);
  ASSERT_GT(static_cast<int>(scan.triangles.size()), CollisionModel::kSurfaceCoverMinTriangles);
  std::vector<LinkPoses> poses;
  for (int k = 0; k < 16; ++k)
    poses.push_back({ Eigen::Isometry3d(Eigen::Translation3d(0.06 + 0.002 * k, 0.01 * k, 0.0)) });
  auto queries = [&poses](const CollisionModel& m)
  {
    std::vector<double> out;
    DistanceRequest exact;
    exact.useConvexPieces = false;
    exact.exactUpTo = 0.02;
    for (const LinkPoses& p : poses)
    {
      out.push_back(m.linkObjectSurfaceBound(p, 0));
      out.push_back(m.linkObjectDistance(p, 0, exact).distance);
    }
    return out;
  };
  const std::vector<double> expected = queries(*test::ballAndObject(scan, 0.005));
  const auto shared = test::ballAndObject(scan, 0.005);
  shared->prebuildDistanceGeometry({ 0 });
  std::vector<std::vector<double>> got(4);
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i)
    threads.emplace_back([&, i] { got[i] = queries(CollisionModel(*shared)); });
  for (std::thread& t : threads)
    t.join();
  for (const std::vector<double>& g : got)
    EXPECT_EQ(g, expected);
}
