// Placing an object without a pose on the scene's support: the built-in table's top (its URDF
// says: z = 0.75, x 0.30..0.95, y -0.60..0.30), the reachable half, rests and their errors.
#include "BoundedRequests.h"
#include "TestSupport.h"
#include "io/ObjectLoader.h"
#include "io/SceneFile.h"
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

TEST(ObjectPlacement, APedestalAsHighAsTheTableIsNotTheSupport)
{
  // The iiwa7 scene: the pedestal (resources/scenes/pedestal.urdf: a 0.2 x 0.2 m box centred at
  // (0.1, -0.15), top z = 0.75) beside the table (top z = 0.75, x 0.30..0.95). Faces of different
  // links are not merged: the support is the table's top alone, and the object's spot lies on it.
  WorkspaceRequest wr;
  wr.sceneFile = test::resources() + "/scenes/iiwa7_allegro.scene.yaml";
  wr.noObject = true;
  const Workspace ws = loadWorkspace(wr);
  for (const std::optional<Eigen::Vector3d>& base :
    { std::optional<Eigen::Vector3d>(), std::optional<Eigen::Vector3d>(armBasePosition(ws)) })
  {
    const auto s = findSupportSurface(ws.environment, "", base);
    ASSERT_TRUE(s.has_value());
    EXPECT_EQ(s->link, "table/table");
    EXPECT_NEAR(s->extent.min().x(), 0.30, 1e-9);
    EXPECT_NEAR(s->extent.max().x(), 0.95, 1e-9);
  }
  // The arm stands at (0.1, -0.15, 0.752): the table's near half, x 0.30..0.625.
  const Eigen::Vector2d spot = reachableSpot(
    *findSupportSurface(ws.environment, "", armBasePosition(ws)), armBasePosition(ws));
  EXPECT_NEAR(spot.x(), 0.4625, 1e-9);
  EXPECT_NEAR(spot.y(), -0.15, 1e-9);
  // A robot standing on the table: the pedestal is what is left.
  const auto ped = findSupportSurface(ws.environment, "", Eigen::Vector3d(0.6, -0.15, 0.76));
  ASSERT_TRUE(ped.has_value());
  EXPECT_EQ(ped->link, "pedestal/pedestal");
  EXPECT_NEAR(ped->extent.min().x(), 0.0, 1e-9);
  EXPECT_NEAR(ped->extent.max().y(), -0.05, 1e-9);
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
  // The vase's frame is its bottom centre on its axis of revolution: upright at (0.45, -0.28,
  // 0.75), the pose the default scene gives it by hand.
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

TEST(ObjectPlacement, AScanOnTheIiwaSceneStandsOnTheTableNotOverTheGap)
{
  // Before faces were kept per link, the pedestal's and the table's tops made one 0..0.95 m
  // "surface" and the bottle was put at x = 0.24, over the gap between them.
  GRASPBOX_REQUIRE_SHARED(shared);
  WorkspaceRequest wr;
  wr.sceneFile = test::resources() + "/scenes/iiwa7_allegro.scene.yaml";
  wr.objectFile = shared + "/models/objects/ycb/ycb/mustard_bottle.urdf";
  const Workspace ws = loadWorkspace(wr);
  Eigen::AlignedBox3d box;
  for (const auto& v : ws.object->mesh.vertices)
    box.extend(ws.object->pose * v);
  EXPECT_NEAR(box.min().z(), 0.75, 1e-9);
  EXPECT_GE(box.min().x(), 0.30);
  EXPECT_NEAR((ws.object->pose * ws.placement->centerOfMass).x(), 0.4625, 1e-9);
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

namespace
{
Eigen::Isometry3d rotationPose(const Eigen::Matrix3d& R, const Eigen::Vector3d& t)
{
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = t;
  return T;
}
Eigen::Matrix3d rz(double a)
{
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}
} // namespace

TEST(ObjectPlacement, SettlingKeepsTheDraggedYawAndCentreAndLaysTheBoxFlat)
{
  const Workspace ws = defaultWorkspace();
  ObjectModel box;
  box.name = "box";
  box.mesh = makeBox({ 0.05, 0.08, 0.2 }); // centred: the centre of mass is the origin
  box.mass = 0.3;
  const ObjectPlacement p = supportAndRests(box, ws.environment);
  ASSERT_EQ(p.rests.size(), 6u);
  EXPECT_EQ(p.restIndex, -1);
  EXPECT_NEAR(p.support.z, 0.75, 1e-12);

  // Dragged upright but tilted by 0.2 rad about x, turned by 0.7 about z, its centre at
  // (0.5, -0.2, 0.9): the upright rest, the tilt gone, the yaw and the centre's x-y kept, the
  // centre 0.1 m (half the 0.2 m edge) above the table.
  const Eigen::Matrix3d tilt = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Isometry3d dragged = rotationPose(rz(0.7) * tilt, { 0.5, -0.2, 0.9 });
  const int upright = nearestRest(p.rests, dragged.linear());
  ASSERT_GE(upright, 0);
  EXPECT_TRUE(p.rests[upright].faceNormal.isApprox(-Eigen::Vector3d::UnitZ(), 1e-12));
  const Eigen::Isometry3d settled = settleOnSupport(p, dragged);
  EXPECT_TRUE(settled.linear().isApprox(rz(0.7), 1e-12)) << settled.linear();
  EXPECT_NEAR((settled.translation() - Eigen::Vector3d(0.5, -0.2, 0.85)).norm(), 0.0, 1e-12);

  // On its +x face (0.05 m thick) and turned by 0.4: Rz(0.4) Ry(pi/2) turns +x to -z; the centre
  // 0.025 m above the table. Asked for by index, and found as the nearest rest.
  const Eigen::Matrix3d onX =
    rz(0.4) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Isometry3d side = rotationPose(onX, { 0.6, 0.0, 1.3 });
  const int xRest = nearestRest(p.rests, onX);
  ASSERT_GE(xRest, 0);
  EXPECT_TRUE(p.rests[xRest].faceNormal.isApprox(Eigen::Vector3d::UnitX(), 1e-12));
  for (const Eigen::Isometry3d& s : { settleOnSupport(p, side), settleOnSupport(p, side, xRest) })
  {
    EXPECT_TRUE(s.linear().isApprox(onX, 1e-12)) << s.linear();
    EXPECT_NEAR((s.translation() - Eigen::Vector3d(0.6, 0.0, 0.775)).norm(), 0.0, 1e-12);
  }
  // Asked for the upright rest instead: stood up, the yaw that best matches (0.4 about z, then a
  // quarter turn about y: no z part to keep but the 0.4), every vertex on or above the table.
  const Eigen::Isometry3d up = settleOnSupport(p, side, upright);
  double lowest = 1e9;
  for (const auto& v : box.mesh.vertices)
    lowest = std::min(lowest, (up * v).z());
  EXPECT_NEAR(lowest, 0.75, 1e-12);
  EXPECT_NEAR(up.linear()(2, 2), 1.0, 1e-12);
  // Settling a settled pose changes nothing.
  EXPECT_TRUE(settleOnSupport(p, settled).isApprox(settled, 1e-12));
  EXPECT_THROW(settleOnSupport(p, side, 6), InvalidArgument);
  EXPECT_THROW(settleOnSupport(ObjectPlacement{}, side), InvalidArgument);
}

TEST(ObjectPlacement, APosedObjectStillHasItsSupportAndRests)
{
  // The default scene gives the vase its pose by hand, so core did not place it; objectSupport
  // finds the table under it, the upright rest it stands in, and settling leaves it where it is.
  const Workspace ws = defaultWorkspace();
  ASSERT_FALSE(ws.placement.has_value());
  const ObjectPlacement p = objectSupport(ws);
  EXPECT_EQ(p.support.link, "table/table");
  ASSERT_GE(p.restIndex, 0);
  EXPECT_TRUE(p.rests[p.restIndex].upright);
  EXPECT_NEAR((p.spot - Eigen::Vector2d(0.45, -0.28)).norm(), 0.0, 1e-6);
  EXPECT_TRUE(settleOnSupport(p, ws.object->pose).isApprox(ws.object->pose, 1e-6));
  Workspace none = ws;
  none.object.reset();
  EXPECT_THROW(objectSupport(none), InvalidArgument);
}

TEST(ObjectPlacement, AScenesObjectPoseMassAndUnitsAreTheWorkspaces)
{
  // The default scene saved elsewhere with the vase moved, heavier, in its own units: loading the
  // saved scene gives the vase that pose and mass; a request's own values still win.
  test::TempDir dir;
  SceneDescription scene = loadSceneFile(defaultSceneFile());
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = rz(0.25);
  pose.translation() = Eigen::Vector3d(0.5, -0.1, 0.75);
  scene.objectPose = pose;
  scene.objectMass = 0.9;
  scene.objectUnitScale = 1.0;
  saveSceneFile(scene, dir.path("moved.scene.yaml"));
  WorkspaceRequest request;
  request.sceneFile = dir.path("moved.scene.yaml");
  const Workspace ws = loadWorkspace(request);
  ASSERT_TRUE(ws.object.has_value());
  EXPECT_TRUE(ws.object->pose.isApprox(pose, 1e-15));
  EXPECT_TRUE(ws.object->poseGiven);
  EXPECT_EQ(ws.object->mass, 0.9);
  request.mass = 0.2;
  request.objectRest = objectSupport(ws).restIndex; // upright on the table, the pose set aside
  const Workspace rested = loadWorkspace(request);
  EXPECT_EQ(rested.object->mass, 0.2);
  ASSERT_TRUE(rested.placement.has_value());
  EXPECT_FALSE(rested.object->pose.isApprox(pose, 1e-6));
}
