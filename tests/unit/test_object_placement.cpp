// Placing an object without a pose on the scene's support: the built-in table's top (its URDF
// says: z = 0.75, x 0.30..0.95, y -0.60..0.30), the reachable half, rests and their errors.
#include "BoundedRequests.h"
#include "TestSupport.h"
#include "io/ObjectLoader.h"
#include "planner/ObjectPlacement.h"
#include "planner/Workspace.h"
#include "util/Error.h"

#include <gtest/gtest.h>

using namespace graspbox;

using graspbox::test::defaultWorkspace;

TEST(ObjectPlacement, TheTableTopIsTheSupport)
{
  const Workspace ws = defaultWorkspace();
  const auto s = findSupportSurface(ws.environment);
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(s->z, 0.75, 1e-9);
  EXPECT_NEAR(s->extent.min().x(), 0.30, 1e-9);
  EXPECT_NEAR(s->extent.max().x(), 0.95, 1e-9);
  EXPECT_NEAR(s->extent.min().y(), -0.60, 1e-9);
  EXPECT_NEAR(s->extent.max().y(), 0.30, 1e-9);
  EXPECT_EQ(s->link, "table/table");
  EXPECT_TRUE(findSupportSurface(ws.environment, "table").has_value());
  EXPECT_FALSE(findSupportSurface(ws.environment, "no_such_link").has_value());
  // The robot stands at the origin: the table's near half in x (0.30..0.625), at its middle in y.
  const Eigen::Vector2d spot = reachableSpot(*s, Eigen::Vector3d::Zero());
  EXPECT_NEAR(spot.x(), 0.4625, 1e-9);
  EXPECT_NEAR(spot.y(), -0.15, 1e-9);
  // A base beyond the table's right end (large y): the half towards +y.
  const Eigen::Vector2d side = reachableSpot(*s, Eigen::Vector3d(0.6, 2.0, 0));
  EXPECT_NEAR(side.x(), 0.625, 1e-9);
  EXPECT_NEAR(side.y(), 0.075, 1e-9);
}

TEST(ObjectPlacement, TheVaseStandsUprightOnTheSpot)
{
  const Workspace ws = defaultWorkspace();
  ASSERT_TRUE(ws.object.has_value());
  ObjectModel vase = *ws.object;
  vase.pose = Eigen::Isometry3d::Identity(); // as if the file had no pose
  ObjectPlacementRequest req;
  req.spot = Eigen::Vector2d(0.45, -0.28);
  const ObjectPlacement p = placeOnSupport(vase, ws.environment, Eigen::Vector3d::Zero(), req);
  // The vase's frame is its bottom centre on its axis of revolution: upright at (0.45, -0.28, 0.75),
  // the pose the default scene gives it by hand.
  EXPECT_TRUE(p.rests[p.restIndex].upright);
  EXPECT_TRUE(p.pose.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  EXPECT_NEAR((p.pose.translation() - Eigen::Vector3d(0.45, -0.28, 0.75)).norm(), 0.0, 1e-6);
  EXPECT_TRUE(p.pose.isApprox(ws.object->pose, 1e-6));
}

TEST(ObjectPlacement, EveryRestTouchesTheTableWithoutPenetratingIt)
{
  const Workspace ws = defaultWorkspace();
  ObjectModel box;
  box.name = "box";
  box.mesh = makeBox({ 0.05, 0.08, 0.2 });
  box.mass = 0.3;
  const std::vector<RestPose> rests = stableRestPoses(box.mesh, Eigen::Vector3d::Zero());
  ASSERT_EQ(rests.size(), 6u);
  for (int i = 0; i < 6; ++i)
  {
    ObjectPlacementRequest req;
    req.rest = i;
    const ObjectPlacement p = placeOnSupport(box, ws.environment, Eigen::Vector3d::Zero(), req);
    double lowest = 1e9;
    for (const auto& v : box.mesh.vertices)
      lowest = std::min(lowest, (p.pose * v).z());
    EXPECT_NEAR(lowest, 0.75, 1e-12) << i;
    EXPECT_NEAR((p.pose * p.centerOfMass).z() - 0.75, rests[i].comHeight, 1e-12) << i;
    EXPECT_NEAR((p.pose * p.centerOfMass).x(), 0.4625, 1e-12) << i;
  }
}

TEST(ObjectPlacement, ARealScanRestsOnTheTable)
{
  GRASPBOX_REQUIRE_SHARED(shared);
  const Workspace ws = defaultWorkspace();
  ObjectModel obj = loadObject(shared + "/models/objects/ycb/ycb/mustard_bottle.urdf");
  const ObjectPlacement p = placeOnSupport(obj, ws.environment, Eigen::Vector3d::Zero());
  double lowest = 1e9;
  for (const auto& v : obj.mesh.vertices)
    lowest = std::min(lowest, (p.pose * v).z());
  EXPECT_NEAR(lowest, 0.75, 1e-9);
  EXPECT_GE(p.rests.size(), 1u);
  // The centre of mass is above the table, inside the stable face: above the support by its height.
  EXPECT_GT((p.pose * p.centerOfMass).z(), 0.75);
}

TEST(ObjectPlacement, ImpossiblePlacementsAreClearErrors)
{
  const Workspace ws = defaultWorkspace();
  ObjectModel big;
  big.name = "big";
  big.mesh = makeBox({ 2.0, 2.0, 0.1 });
  try
  {
    placeOnSupport(big, ws.environment, Eigen::Vector3d::Zero());
    ADD_FAILURE() << "no error";
  }
  catch (const InvalidArgument& e)
  {
    EXPECT_NE(std::string(e.what()).find("does not fit"), std::string::npos) << e.what();
  }
  ObjectModel box;
  box.name = "box";
  box.mesh = makeBox({ 0.05, 0.05, 0.05 });
  ObjectPlacementRequest req;
  req.rest = 6;
  EXPECT_THROW(placeOnSupport(box, ws.environment, Eigen::Vector3d::Zero(), req), InvalidArgument);
  req.rest = -1;
  req.spot = Eigen::Vector2d(5.0, 0.0);
  EXPECT_THROW(placeOnSupport(box, ws.environment, Eigen::Vector3d::Zero(), req), InvalidArgument);
  EXPECT_THROW(placeOnSupport(box, {}, Eigen::Vector3d::Zero()), InvalidArgument);
}
