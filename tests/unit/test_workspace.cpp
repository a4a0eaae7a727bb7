// The planning workspace: the built-in scene loads whole, and the collision models and worlds made
// from it (cached robot and environment geometry, shared) answer like freshly built ones and
// follow a replaced object or robot.
#include "BoundedRequests.h"
#include "TestSupport.h"
#include "collision/CollisionWorld.h"
#include "collision/SelfCollisionFilter.h"
#include "io/ObjectLoader.h"
#include "model/Kinematics.h"
#include "planner/GraspPlanner.h"
#include "planner/Workspace.h"
#include "util/Error.h"
#include "util/Random.h"

#include <cstdlib>
#include <gtest/gtest.h>

using namespace graspbox;

using graspbox::test::defaultWorkspace;

TEST(Workspace, DefaultSceneHasRobotHandTableAndVase)
{
  const Workspace ws = defaultWorkspace();
  ASSERT_TRUE(ws.robot && ws.hand && ws.object);
  EXPECT_EQ(ws.robot->dof(), 24);
  ASSERT_EQ(ws.environment.size(), 1u);
  EXPECT_EQ(ws.object->name, "vase");
  EXPECT_TRUE(ws.models != nullptr);
}

TEST(Workspace, WorldsOfTheWorkspacesModelsAreIndependentAndMatchAFreshBuild)
{
  Workspace ws = defaultWorkspace();
  auto a = makeCollisionWorld(ws);
  auto b = makeCollisionWorld(ws); // over the same shared model
  Workspace uncached = ws;
  uncached.models = nullptr;
  auto fresh = makeCollisionWorld(uncached);

  // The self-collision filter of the robot, sampled with the documented seed.
  Random rng(kSelfCollisionSeed);
  const auto pairs = computeAlwaysIgnoredPairs(*ws.robot, rng);
  ASSERT_FALSE(pairs.empty());
  for (const auto& [i, j] : pairs)
  {
    EXPECT_TRUE(b->collisionModel().isAllowed(i, j));
    EXPECT_TRUE(fresh->collisionModel().isAllowed(i, j));
  }
  const int n = static_cast<int>(ws.robot->links().size());
  int allowed = 0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
    {
      EXPECT_EQ(b->collisionModel().isAllowed(i, j), fresh->collisionModel().isAllowed(i, j));
      allowed += b->collisionModel().isAllowed(i, j) ? 1 : 0;
    }
  EXPECT_EQ(allowed, static_cast<int>(pairs.size()));

  // Same distances from the palm to the vase, at the start posture and elsewhere.
  const int palm = ws.hand->palmLinkIndex;
  DistanceRequest exact;
  exact.useConvexPieces = false;
  EXPECT_DOUBLE_EQ(
    b->linkObjectDistance(palm, exact).distance, fresh->linkObjectDistance(palm, exact).distance);
  Eigen::VectorXd q = ws.initialPosture;
  q[ws.robot->joint(ws.robot->jointIndex("r_shoulder_pitch")).variable] = -0.8;
  b->setJointValues(q);
  fresh->setJointValues(q);
  EXPECT_DOUBLE_EQ(
    b->linkObjectDistance(palm, exact).distance, fresh->linkObjectDistance(palm, exact).distance);
  // ... while the other world kept the start posture.
  EXPECT_TRUE(test::isApprox(a->linkPoses()[palm].translation(),
    linkPose(*ws.robot, ws.initialPosture, palm).translation(), 1e-12));
  EXPECT_NE(
    a->linkObjectDistance(palm, exact).distance, b->linkObjectDistance(palm, exact).distance);
}

TEST(Workspace, WorldsFollowAReplacedObjectAndRobot)
{
  Workspace ws = defaultWorkspace();
  auto vaseWorld = makeCollisionWorld(ws);
  const int palm = ws.hand->palmLinkIndex;
  DistanceRequest exact;
  exact.useConvexPieces = false;
  const double toVase = vaseWorld->linkObjectDistance(palm, exact).distance;

  // The object is not cached: a world made after replacing it holds the new one.
  ws.object = loadObject(test::resources() + "/objects/box.object.yaml");
  auto boxWorld = makeCollisionWorld(ws);
  Workspace uncached = ws;
  uncached.models = nullptr;
  const double toBox = makeCollisionWorld(uncached)->linkObjectDistance(palm, exact).distance;
  EXPECT_DOUBLE_EQ(boxWorld->linkObjectDistance(palm, exact).distance, toBox);
  EXPECT_NE(toBox, toVase);

  // A new robot model (same file, a new instance) rebuilds the cached part for it.
  ws.robot = std::make_shared<const RobotModel>(*ws.robot);
  auto w = makeCollisionWorld(ws);
  EXPECT_EQ(&w->model(), ws.robot.get());
}

TEST(Workspace, PlansWithTheWorkspacesModelsEqualPlansThatBuildTheirOwn)
{
  Workspace ws = defaultWorkspace();
  Workspace uncached = ws;
  uncached.models = nullptr;
  for (std::uint64_t seed : { 1u, 2u })
  {
    PlanRequest req = test::testPlanRequest();
    req.search.seed = seed;
    const std::string fresh =
      planResultToJson(uncached, test::planGraspBounded(uncached, req), false);
    const std::string first = planResultToJson(ws, test::planGraspBounded(ws, req), false);
    const std::string again = planResultToJson(ws, test::planGraspBounded(ws, req), false);
    EXPECT_EQ(first, fresh);
    EXPECT_EQ(again, fresh);
  }
}

TEST(Workspace, SearchModelFollowsTheObjectsPose)
{
  Workspace ws = defaultWorkspace();
  const int palm = ws.hand->palmLinkIndex;
  DistanceRequest exact;
  exact.useConvexPieces = false;
  const SearchModel a = makeSearchModel(ws, true);
  // Built when the workspace was loaded, and shared: not built again for a call.
  EXPECT_EQ(makeSearchModel(ws, true).collision.get(), a.collision.get());
  EXPECT_EQ(a.ocpMs, 0.0);
  EXPECT_EQ(a.ocps.size(), 3u); // the vase's three regions
  EXPECT_EQ(a.collision->objectPieceCount(), 3);
  CollisionWorld aw(a.collision);
  aw.setJointValues(ws.initialPosture);
  const double before = aw.linkObjectDistance(palm, exact).distance;
  // Moving the object 10 cm away along the palm-object line: a model made after that has it there.
  const Eigen::Vector3d palmAt = aw.linkPoses()[palm].translation();
  const Eigen::Vector3d dir = (ws.object->pose.translation() - palmAt).normalized();
  ws.object->pose.translation() += 0.1 * Eigen::Vector3d(dir.x(), dir.y(), 0.0).normalized();
  const SearchModel b = makeSearchModel(ws, true);
  CollisionWorld bw(b.collision);
  bw.setJointValues(ws.initialPosture);
  EXPECT_GT(bw.linkObjectDistance(palm, exact).distance, before + 0.05);
  EXPECT_DOUBLE_EQ(aw.linkObjectDistance(palm, exact).distance, before);
  // The moved object shares the built OCPs and geometry at its new pose: the same distances as a
  // model built from nothing for the moved object.
  Workspace uncached = ws;
  uncached.models = nullptr;
  const SearchModel fresh = makeSearchModel(uncached, true);
  EXPECT_GT(fresh.ocpMs, 0.0);
  ASSERT_EQ(fresh.ocps.size(), b.ocps.size());
  CollisionWorld fw(fresh.collision);
  fw.setJointValues(ws.initialPosture);
  EXPECT_EQ(
    fw.linkObjectDistance(palm, exact).distance, bw.linkObjectDistance(palm, exact).distance);
  EXPECT_EQ(fw.linkObjectDistance(palm).distance, bw.linkObjectDistance(palm).distance);
  // Without convex pieces on request.
  EXPECT_EQ(makeSearchModel(ws, false).collision->objectPieceCount(), 0);
}

TEST(Workspace, WithObjectPlansAsLoadingTheObjectAnew)
{
  // A base without an object and each object added to it give the plans of a workspace loaded
  // with that object from the start: a sidecar with its pose and a plain mesh put at rest on the
  // table. The robot's collision world is shared, not rebuilt.
  setenv("GRASPBOX_DATA_DIR", test::resources().c_str(), 1);
  WorkspaceRequest baseRequest;
  baseRequest.noObject = true;
  const Workspace base = loadWorkspace(baseRequest);
  ASSERT_FALSE(base.object);
  ASSERT_FALSE(base.environment.empty());
  for (const std::string name : { "cellular_phone.object.yaml", "box.stl" })
  {
    WorkspaceRequest r;
    r.objectFile = test::resources() + "/objects/" + name;
    if (name == "box.stl")
      r.mass = 0.2;
    const Workspace fresh = loadWorkspace(r);
    const Workspace added = withObject(base, r);
    ASSERT_TRUE(added.object);
    EXPECT_EQ(added.robot, base.robot); // shared, not reloaded
    EXPECT_TRUE(added.object->pose.isApprox(fresh.object->pose, 0.0)) << name;
    EXPECT_EQ(added.placement.has_value(), fresh.placement.has_value()) << name;
    PlanRequest pr = test::testPlanRequest();
    pr.search.maxSamples = 30;
    EXPECT_EQ(planResultToJson(added, test::planGraspBounded(added, pr), false),
      planResultToJson(fresh, test::planGraspBounded(fresh, pr), false))
      << name;
  }
  WorkspaceRequest missing;
  missing.objectFile = "/no/such/object.stl";
  EXPECT_THROW(withObject(base, missing), LoadError);
  EXPECT_THROW(withObject(base, WorkspaceRequest{}), InvalidArgument);
}

TEST(Workspace, AMovedObjectPlansAsAFreshBuildOfItDoes)
{
  // The models built at loading, shared by a workspace whose object was moved afterwards (the
  // window's drags), against a workspace that builds everything for the moved object itself.
  Workspace ws = defaultWorkspace();
  ws.object->pose.translation() += Eigen::Vector3d(0.02, -0.03, 0.0);
  Workspace fresh = ws;
  fresh.models = nullptr;
  for (std::uint64_t seed : { 1u, 3u })
  {
    PlanRequest req = test::testPlanRequest();
    req.search.seed = seed;
    EXPECT_EQ(planResultToJson(ws, test::planGraspBounded(ws, req), false),
      planResultToJson(fresh, test::planGraspBounded(fresh, req), false))
      << "seed " << seed;
  }
}
