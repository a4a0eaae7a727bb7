// CollisionWorld and self-collision filtering against analytic distances and hand-built cases.
#include "../bench/MeshDistance.h"
#include "TestSupport.h"
#include "collision/CollisionWorld.h"
#include "collision/SelfCollisionFilter.h"
#include "model/Kinematics.h"
#include "model/RobotModel.h"
#include "util/Error.h"
#include "util/Random.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <memory>
#include <thread>

using namespace graspbox;
using test::isApprox;

namespace
{

Geometry box(const Eigen::Vector3d& size, const Eigen::Vector3d& at = Eigen::Vector3d::Zero())
{
  Geometry g;
  g.kind = Geometry::Kind::Box;
  g.size = size;
  g.origin.translation() = at;
  return g;
}

Geometry sphere(double r, const Eigen::Vector3d& at = Eigen::Vector3d::Zero())
{
  Geometry g;
  g.kind = Geometry::Kind::Sphere;
  g.radius = r;
  g.origin.translation() = at;
  return g;
}

Geometry meshGeometry(const Mesh& m)
{
  Geometry g;
  g.kind = Geometry::Kind::Mesh;
  g.mesh = std::make_shared<Mesh>(m);
  return g;
}

/// A robot of one free-floating link "probe" (placed with setRobotState) with the given
/// geometry, and a geometry-less root "world" it hangs from.
std::shared_ptr<RobotModel> probe(const Geometry& g)
{
  Link world, p;
  world.name = "world";
  p.name = "probe";
  p.collisions.push_back(g);
  Joint j;
  j.name = "fix";
  j.type = JointType::Fixed;
  j.parentLink = 0;
  j.childLink = 1;
  return std::make_shared<RobotModel>(
    "probe", std::vector<Link>{ world, p }, std::vector<Joint>{ j });
}

std::shared_ptr<const CollisionModel> share(CollisionModel m)
{
  return std::make_shared<const CollisionModel>(std::move(m));
}

void placeProbe(CollisionWorld& w, const Eigen::Isometry3d& T)
{
  w.setRobotState({ Eigen::Isometry3d::Identity(), T });
}

Eigen::Isometry3d at(const Eigen::Vector3d& p, double yaw = 0.0)
{
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(p);
  T.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return T;
}

Eigen::Isometry3d tilted(const Eigen::Vector3d& p)
{
  Eigen::Isometry3d T = at(p);
  T.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()));
  return T;
}

} // namespace

TEST(CollisionWorld, SphereLinkToBoxObstacleIsCentreDistanceMinusRadius)
{
  CollisionModel m(probe(sphere(0.05)));
  const Eigen::Isometry3d boxPose = tilted(Eigen::Vector3d(1, 2, 0.5));
  const int obs = m.addObstacle("table", box(Eigen::Vector3d(0.4, 0.4, 0.4)), boxPose);
  CollisionWorld w(share(m));
  EXPECT_EQ(w.collisionModel().obstacleName(obs), "table");
  // Sphere centre 0.3 in front of the box's +x face (which is at 0.2) -> d = 0.1 - 0.05.
  placeProbe(w, boxPose * at(Eigen::Vector3d(0.3, 0.1, 0.05)));
  const DistanceResult r = w.linkObstacleDistance(1, obs);
  ASSERT_TRUE(r.valid());
  EXPECT_NEAR(r.distance, 0.05, 1e-6);
  EXPECT_TRUE(isApprox(r.pointOnLink, boxPose * Eigen::Vector3d(0.25, 0.1, 0.05), 1e-5));
  EXPECT_TRUE(isApprox(r.pointOnObject, boxPose * Eigen::Vector3d(0.2, 0.1, 0.05), 1e-5));
  EXPECT_TRUE(isApprox(r.objectNormal, boxPose.linear() * Eigen::Vector3d::UnitX(), 1e-5));
  EXPECT_FALSE(w.checkRobot().inCollision);

  // Penetrating by 0.03: negative distance, flagged, normal still outward.
  placeProbe(w, boxPose * at(Eigen::Vector3d(0.22, 0.0, 0.0)));
  const DistanceResult p = w.linkObstacleDistance(1, obs);
  EXPECT_NEAR(p.distance, -0.03, 1e-5);
  EXPECT_TRUE(isApprox(p.objectNormal, boxPose.linear() * Eigen::Vector3d::UnitX(), 1e-4));
  const CollisionReport rep = w.checkRobot();
  ASSERT_TRUE(rep.inCollision);
  ASSERT_EQ(rep.pairs.size(), 1u);
  EXPECT_EQ(rep.pairs[0], std::make_pair(std::string("probe"), std::string("table")));
  CollisionCheckRequest noEnv;
  noEnv.environment = false;
  EXPECT_FALSE(w.checkRobot(noEnv).inCollision);
}

TEST(CollisionWorld, WorldsOverOneModelKeepTheirOwnRobotState)
{
  CollisionModel m(probe(sphere(0.05)));
  const int obs = m.addObstacle("table", box(Eigen::Vector3d(0.4, 0.4, 0.4)), at({ 0, 0, 0 }));
  const auto model = share(m);
  CollisionWorld w(model), c(model);
  placeProbe(w, at(Eigen::Vector3d(0.5, 0, 0))); // 0.3 from the +x face, minus the radius
  placeProbe(c, at(Eigen::Vector3d(0.5, 0, 0)));
  EXPECT_EQ(&c.collisionModel(), &w.collisionModel());
  EXPECT_EQ(c.collisionModel().obstacleName(obs), "table");
  EXPECT_NEAR(c.linkObstacleDistance(1, obs).distance, 0.25, 1e-6);
  // Moving one world's probe leaves the other's state alone.
  placeProbe(c, at(Eigen::Vector3d(0.22, 0, 0)));
  EXPECT_TRUE(c.checkRobot().inCollision);
  EXPECT_FALSE(w.checkRobot().inCollision);
  EXPECT_NEAR(w.linkObstacleDistance(1, obs).distance, 0.25, 1e-6);
  // The model's queries take the poses: the same answers as the worlds holding them.
  EXPECT_EQ(model->linkObstacleDistance(c.linkPoses(), 1, obs).distance,
    c.linkObstacleDistance(1, obs).distance);
  EXPECT_THROW(model->checkRobot({ Eigen::Isometry3d::Identity() }), InvalidArgument);
}

TEST(CollisionModel, ACopyBuiltOnFurtherLeavesTheOriginalAsItWas)
{
  CollisionModel m(probe(sphere(0.05)));
  const int obs = m.addObstacle("table", box(Eigen::Vector3d(0.4, 0.4, 0.4)), at({ 0, 0, 0 }));
  const auto original = share(m);
  CollisionModel next(*original);
  next.setObstaclePose(obs, at(Eigen::Vector3d(0, 1, 0)));
  next.setObject(makeBox(Eigen::Vector3d(0.1, 0.1, 0.1)), {}, at(Eigen::Vector3d(0.5, 0, 0.5)));
  next.allowPair(0, 1);
  CollisionWorld w(original), c(share(next));
  placeProbe(w, at(Eigen::Vector3d(0.5, 0, 0)));
  placeProbe(c, at(Eigen::Vector3d(0.5, 0, 0)));
  EXPECT_NEAR(w.linkObstacleDistance(1, obs).distance, 0.25, 1e-6);
  // The moved table: its nearest point (0.2, 0.8, 0) is sqrt(0.3^2 + 0.8^2) from the probe.
  EXPECT_NEAR(c.linkObstacleDistance(1, obs).distance, std::hypot(0.3, 0.8) - 0.05, 1e-6);
  EXPECT_TRUE(c.collisionModel().hasObject());
  EXPECT_FALSE(w.collisionModel().hasObject());
  EXPECT_TRUE(c.collisionModel().isAllowed(1, 0));
  EXPECT_FALSE(w.collisionModel().isAllowed(1, 0));
  // The object 0.5 above the probe: 0.45 between the box's bottom face and the sphere's centre.
  EXPECT_NEAR(c.linkObjectDistance(1).distance, 0.45 - 0.05, 1e-3);
  EXPECT_FALSE(w.linkObjectDistance(1).valid());
}

TEST(CollisionWorld, SphereLinkToMeshObstacleUsesTheTriangleNormal)
{
  CollisionModel m(probe(sphere(0.05)));
  const Eigen::Isometry3d boxPose = tilted(Eigen::Vector3d(-1, 0, 0.2));
  const int obs = m.addObstacle("crate", makeBox(Eigen::Vector3d(0.4, 0.4, 0.4)), boxPose);
  CollisionWorld w(share(m));
  placeProbe(w, boxPose * at(Eigen::Vector3d(0.03, -0.02, 0.3))); // above the +z face
  const DistanceResult r = w.linkObstacleDistance(1, obs);
  // The tessellated sphere is at most ~1% of its radius short of the true sphere.
  EXPECT_NEAR(r.distance, 0.05, 0.0006);
  EXPECT_GE(r.distance, 0.05 - 1e-9);
  EXPECT_TRUE(isApprox(r.objectNormal, boxPose.linear() * Eigen::Vector3d::UnitZ(), 1e-9));
  EXPECT_NEAR((boxPose.inverse() * r.pointOnObject).z(), 0.2, 1e-9);
  EXPECT_GE(r.objectTriangle, 0);
}

TEST(CollisionWorld, BoxToBoxDistancesFaceAndEdge)
{
  CollisionModel m(probe(box(Eigen::Vector3d(0.1, 0.1, 0.1))));
  const int obs =
    m.addObstacle("big", box(Eigen::Vector3d(0.4, 0.4, 0.4)), Eigen::Isometry3d::Identity());
  const int meshObs = m.addObstacle(
    "bigmesh", makeBox(Eigen::Vector3d(0.4, 0.4, 0.4)), Eigen::Isometry3d::Identity());
  CollisionWorld w(share(m));
  placeProbe(w, at(Eigen::Vector3d(0.5, 0.05, 0.0)));
  EXPECT_NEAR(w.linkObstacleDistance(1, obs).distance, 0.25, 1e-6);
  // Turned 45 degrees about z: its vertical edge at x = 0.5 - 0.05 sqrt(2) is nearest.
  placeProbe(w, at(Eigen::Vector3d(0.5, 0.0, 0.0), M_PI / 4));
  const DistanceResult r = w.linkObstacleDistance(1, obs);
  EXPECT_NEAR(r.distance, 0.3 - 0.05 * std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(r.pointOnObject.x(), 0.2, 1e-6);
  EXPECT_NEAR(r.pointOnLink.x(), 0.5 - 0.05 * std::sqrt(2.0), 1e-6);
  // The same against the obstacle given as a mesh (mesh-mesh path).
  EXPECT_NEAR(w.linkObstacleDistance(1, meshObs).distance, 0.3 - 0.05 * std::sqrt(2.0), 1e-9);
}

TEST(CollisionWorld, BoxMeshObjectNormalIsTheFaceNormal)
{
  CollisionModel m(probe(box(Eigen::Vector3d(0.02, 0.02, 0.02))));
  const Mesh cube = makeBox(Eigen::Vector3d(0.2, 0.2, 0.2));
  const Eigen::Isometry3d objPose = tilted(Eigen::Vector3d(0.4, -0.3, 0.8));
  m.setObject(cube, { cube }, objPose);
  CollisionWorld w(share(m));
  ASSERT_TRUE(w.collisionModel().hasObject());
  const Eigen::Vector3d faces[6] = { Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(),
    Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),
    -Eigen::Vector3d::UnitZ() };
  for (const Eigen::Vector3d& n : faces)
  {
    // Probe centre 0.06 out of the face centre, offset within the face: d = 0.06 - 0.01.
    const Eigen::Vector3d inFace =
      (Eigen::Vector3d(0.03, -0.02, 0.01).array() * (1.0 - n.cwiseAbs().array())).matrix();
    placeProbe(w, objPose * at(0.16 * n + inFace));
    DistanceRequest exact;
    exact.useConvexPieces = false;
    const DistanceResult m = w.linkObjectDistance(1, exact);
    const DistanceResult c = w.linkObjectDistance(1);
    EXPECT_NEAR(m.distance, 0.05, 1e-9);
    EXPECT_EQ(m.objectPiece, -1);
    EXPECT_EQ(c.objectPiece, 0);
    EXPECT_NEAR(c.distance, m.distance, 1e-6);
    EXPECT_TRUE(isApprox(m.objectNormal, objPose.linear() * n, 1e-9));
    EXPECT_TRUE(isApprox(c.objectNormal, objPose.linear() * n, 1e-5));
    EXPECT_NEAR((objPose.inverse() * m.pointOnObject).dot(n), 0.1, 1e-9);
    EXPECT_NEAR((objPose.inverse() * m.pointOnLink).dot(n), 0.15, 1e-9);
    EXPECT_FALSE(w.linkCollidesObject(1));
  }
}

TEST(CollisionWorld, ConvexPieceDistanceEqualsMeshDistanceForAConvexObject)
{
  // A box object (8 vertices) and a tessellated sphere (482 vertices, FCL's edge-walking support).
  for (const Mesh& obj : { makeBox(Eigen::Vector3d(0.3, 0.1, 0.2)), makeSphere(0.1) })
  {
    CollisionModel m(probe(box(Eigen::Vector3d(0.03, 0.05, 0.02))));
    m.setObject(obj, { obj }, tilted(Eigen::Vector3d(0.1, 0, 0)));
    CollisionWorld w(share(m));
    Random rng(8);
    int measured = 0;
    for (int k = 0; k < 60; ++k)
    {
      Eigen::Isometry3d T =
        at(Eigen::Vector3d(0.1, 0, 0) + rng.uniformInBox(Eigen::Vector3d(0.4, 0.4, 0.4)));
      T.rotate(Eigen::AngleAxisd(rng.uniform(0, M_PI),
        Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized()));
      placeProbe(w, T);
      DistanceRequest exact;
      exact.useConvexPieces = false;
      const DistanceResult m = w.linkObjectDistance(1, exact);
      if (m.distance <= 1e-3)
        continue; // separated poses only: the mesh query measures no penetration
      ++measured;
      const DistanceResult c = w.linkObjectDistance(1);
      EXPECT_NEAR(c.distance, m.distance, 1e-6) << "pose " << k;
      EXPECT_NEAR((c.pointOnLink - c.pointOnObject).norm(), c.distance, 1e-6);
    }
    EXPECT_GT(measured, 30);
  }
}

TEST(CollisionWorld, PenetrationAndContainmentOfTheObject)
{
  CollisionModel m(probe(sphere(0.02)));
  const Mesh cube = makeBox(Eigen::Vector3d(0.2, 0.2, 0.2));
  m.setObject(cube, { cube }, Eigen::Isometry3d::Identity());
  CollisionWorld w(share(m));
  DistanceRequest exact;
  exact.useConvexPieces = false;
  // Crossing the +x face by 0.01.
  placeProbe(w, at(Eigen::Vector3d(0.11, 0, 0)));
  EXPECT_TRUE(w.linkCollidesObject(1));
  EXPECT_EQ(w.linkObjectDistance(1, exact).distance, 0.0);
  EXPECT_NEAR(w.linkObjectDistance(1).distance, -0.01, 1e-5);
  // Wholly inside, 0.05 from the nearest face: the surfaces are 0.03 apart.
  placeProbe(w, at(Eigen::Vector3d(0.05, 0, 0)));
  EXPECT_TRUE(w.linkCollidesObject(1));
  EXPECT_NEAR(w.linkObjectDistance(1, exact).distance, -0.03, 0.0003);
  EXPECT_NEAR(w.linkObjectDistance(1).distance, -0.07, 1e-4);
  const CollisionReport rep = w.checkRobot();
  ASSERT_TRUE(rep.inCollision);
  EXPECT_EQ(rep.pairs[0], std::make_pair(std::string("probe"), std::string("object")));
  CollisionCheckRequest req;
  req.objectExcludedLinks = { 1 };
  EXPECT_FALSE(w.checkRobot(req).inCollision);
  // Outside.
  placeProbe(w, at(Eigen::Vector3d(0.0, 0.3, 0)));
  EXPECT_FALSE(w.linkCollidesObject(1));
  EXPECT_FALSE(w.checkRobot().inCollision);
  m.clearObject();
  CollisionWorld bare(share(m));
  placeProbe(bare, at(Eigen::Vector3d(0.05, 0, 0)));
  EXPECT_FALSE(bare.linkObjectDistance(1).valid());
  EXPECT_FALSE(bare.checkRobot().inCollision);
}

TEST(CollisionWorld, LazyAndBackgroundBuiltBvhsGiveTheBruteForceDistance)
{
  // A sphere link (its 960-triangle tessellation's BVH is built on first use) above a box object
  // (its BVH too), each pose within the top face's footprint: the exact distance is the lowest
  // tessellation vertex's height above the top face, computed here vertex by vertex.
  const double r = 0.03;
  const Mesh cube = makeBox(Eigen::Vector3d(0.2, 0.2, 0.1));
  const Mesh ball = makeSphere(r);
  std::vector<Eigen::Isometry3d> poses;
  std::vector<double> expected;
  Random rng(21);
  for (int k = 0; k < 12; ++k)
  {
    Eigen::Isometry3d T = at(Eigen::Vector3d(
      rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05), 0.05 + r + rng.uniform(0.005, 0.05)));
    T.rotate(Eigen::AngleAxisd(rng.uniform(0, M_PI),
      Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized()));
    double low = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& v : ball.vertices)
      low = std::min(low, (T * v).z());
    poses.push_back(T);
    expected.push_back(low - 0.05);
  }
  DistanceRequest exact;
  exact.useConvexPieces = false;
  auto distances =
    [&](const std::shared_ptr<const CollisionModel>& model, std::size_t from, std::size_t step)
  {
    CollisionWorld w(model);
    std::vector<double> d(poses.size(), -1.0);
    for (std::size_t k = from; k < poses.size(); k += step)
    {
      placeProbe(w, poses[k]);
      d[k] = w.linkObjectDistance(1, exact).distance;
    }
    return d;
  };
  // Built on first use by the query.
  auto withCube = [&]
  {
    CollisionModel m(probe(sphere(r)));
    m.setObject(cube, {}, Eigen::Isometry3d::Identity());
    return share(m);
  };
  const auto lazy = withCube();
  const std::vector<double> a = distances(lazy, 0, 1);
  // Built by the background thread (or by a query that overtakes it).
  const auto early = withCube();
  early->prebuildDistanceGeometry({ 1 });
  const std::vector<double> b = distances(early, 0, 1);
  // Two threads with worlds of their own over one fresh model, both asking for the same BVHs
  // first.
  const auto shared = withCube();
  std::vector<double> c0, c1;
  std::thread t0([&] { c0 = distances(shared, 0, 2); });
  std::thread t1([&] { c1 = distances(shared, 1, 2); });
  t0.join();
  t1.join();
  for (std::size_t k = 0; k < poses.size(); ++k)
  {
    EXPECT_NEAR(a[k], expected[k], 1e-9) << "pose " << k;
    EXPECT_EQ(b[k], a[k]) << "pose " << k;
    EXPECT_EQ(k % 2 == 0 ? c0[k] : c1[k], a[k]) << "pose " << k;
  }
  EXPECT_THROW(early->prebuildDistanceGeometry({ 5 }), InvalidArgument);
}

TEST(CollisionWorld, LinksWithoutGeometryAreSkipped)
{
  CollisionModel m(probe(sphere(0.05)));
  m.setObject(makeBox(Eigen::Vector3d(1, 1, 1)), {}, Eigen::Isometry3d::Identity());
  m.addObstacle("floor", box(Eigen::Vector3d(2, 2, 2)), Eigen::Isometry3d::Identity());
  CollisionWorld w(share(m));
  EXPECT_FALSE(w.collisionModel().linkHasGeometry(0));
  EXPECT_FALSE(w.linkObjectDistance(0).valid());
  EXPECT_FALSE(w.linkCollidesObject(0));
  // The probe is at the origin, inside both; the world link is not reported.
  const CollisionReport rep = w.checkRobot();
  for (const auto& pr : rep.pairs)
    EXPECT_NE(pr.first, "world");
  EXPECT_EQ(rep.pairs.size(), 2u);
  EXPECT_THROW(w.linkObjectDistance(5), InvalidArgument);
  EXPECT_THROW(w.setRobotState({}), InvalidArgument);
}

TEST(CollisionWorld, MeshLinkGeometry)
{
  // A mesh link (a box mesh) against a primitive box obstacle goes through the mesh path.
  CollisionModel m(probe(meshGeometry(makeBox(Eigen::Vector3d(0.1, 0.1, 0.1)))));
  const int obs =
    m.addObstacle("b", box(Eigen::Vector3d(0.2, 0.2, 0.2)), at(Eigen::Vector3d(0, 0, -0.3)));
  CollisionWorld w(share(m));
  placeProbe(w, Eigen::Isometry3d::Identity());
  const DistanceResult r = w.linkObstacleDistance(1, obs);
  EXPECT_NEAR(r.distance, 0.3 - 0.05 - 0.1, 1e-9);
  EXPECT_TRUE(isApprox(r.objectNormal, Eigen::Vector3d::UnitZ(), 1e-9));
  placeProbe(w, at(Eigen::Vector3d(0, 0, -0.2)));
  EXPECT_TRUE(w.checkRobot().inCollision);
}

namespace
{

// base (box) with three children about z at its origin: "arm" (a long box along x), "rotor" (a
// sphere of radius 0.3 around the axis, always overlapping the arm), "swing" (a small box at
// radius 0.4, hit by the arm only when their angles are close).
std::shared_ptr<RobotModel> turntable()
{
  std::vector<Link> links(4);
  links[0].name = "base";
  links[0].collisions.push_back(box(Eigen::Vector3d(0.1, 0.1, 0.1)));
  links[1].name = "arm";
  links[1].collisions.push_back(box(Eigen::Vector3d(0.6, 0.05, 0.05), Eigen::Vector3d(0.3, 0, 0)));
  links[2].name = "rotor";
  links[2].collisions.push_back(sphere(0.3));
  links[3].name = "swing";
  links[3].collisions.push_back(box(Eigen::Vector3d(0.05, 0.1, 0.05), Eigen::Vector3d(0.4, 0, 0)));
  std::vector<Joint> joints;
  for (int c = 1; c <= 3; ++c)
  {
    Joint j;
    j.name = "j" + std::to_string(c);
    j.type = JointType::Revolute;
    j.parentLink = 0;
    j.childLink = c;
    j.lower = -M_PI;
    j.upper = M_PI;
    joints.push_back(j);
  }
  return std::make_shared<RobotModel>("turntable", links, joints);
}

} // namespace

TEST(SelfCollisionFilter, IgnoresAdjacentAndAlwaysTouchingPairsOnly)
{
  const auto m = turntable();
  Random rng(21);
  const auto ignored = computeAlwaysIgnoredPairs(*m, rng, 200);
  const std::vector<std::pair<int, int>> expected{ { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 } };
  EXPECT_EQ(ignored, expected);

  // arm-swing really collides sometimes: aligned yes, opposite no.
  CollisionModel cm(m);
  cm.setAllowedPairs(ignored);
  CollisionWorld w(share(cm));
  EXPECT_TRUE(w.collisionModel().isAllowed(2, 1));
  Eigen::VectorXd q(3);
  q << 0.3, -1.0, 0.3;
  w.setJointValues(q);
  EXPECT_TRUE(w.linksCollide(1, 3));
  const CollisionReport rep = w.checkRobot();
  ASSERT_TRUE(rep.inCollision);
  ASSERT_EQ(rep.pairs.size(), 1u);
  EXPECT_EQ(rep.pairs[0], std::make_pair(std::string("arm"), std::string("swing")));
  q << 0.3, -1.0, 0.3 + M_PI;
  w.setJointValues(q);
  EXPECT_FALSE(w.linksCollide(1, 3));
  EXPECT_FALSE(w.checkRobot().inCollision);
  EXPECT_TRUE(w.linksCollide(1, 2)); // the filtered pair does overlap
}

TEST(SelfCollisionFilter, AdjacencySkipsFixedJointsAndGeometrylessLinks)
{
  // base(geom) -rev-> knuckle(no geom) -rev-> finger(geom) -fixed-> pad(geom) -rev-> nail(geom)
  std::vector<Link> links(5);
  const char* names[5] = { "base", "knuckle", "finger", "pad", "nail" };
  for (int i = 0; i < 5; ++i)
  {
    links[i].name = names[i];
    if (i != 1)
      links[i].collisions.push_back(sphere(0.01));
  }
  std::vector<Joint> joints;
  const JointType types[4] = { JointType::Revolute, JointType::Revolute, JointType::Fixed,
    JointType::Revolute };
  for (int i = 0; i < 4; ++i)
  {
    Joint j;
    j.name = "j" + std::to_string(i);
    j.type = types[i];
    j.parentLink = i;
    j.childLink = i + 1;
    j.origin.translation() = Eigen::Vector3d(0.1, 0, 0);
    j.lower = -1;
    j.upper = 1;
    joints.push_back(j);
  }
  const RobotModel m("finger", links, joints);
  const std::vector<std::pair<int, int>> expected{ { 0, 2 }, { 0, 3 }, { 2, 3 }, { 2, 4 },
    { 3, 4 } };
  EXPECT_EQ(adjacentLinkPairs(m), expected);
  Random rng(2);
  // Small spheres 0.1 apart never touch: nothing is added by sampling; base-nail stays checked.
  EXPECT_EQ(computeAlwaysIgnoredPairs(m, rng, 50), expected);
  EXPECT_THROW(computeAlwaysIgnoredPairs(m, rng, 0), InvalidArgument);
}

TEST(CollisionWorld, AConvexMeshLinkMeasuresAndCollidesLikeItsVertices)
{
  // A sphere given as a mesh (convex, so queried as a convex shape) above a box object whose one
  // piece is the box: the distance to the piece (GJK) and to the mesh is the lowest vertex's
  // height above the top face, computed here vertex by vertex.
  const Mesh ball = makeSphere(0.03);
  ASSERT_TRUE(isConvex(ball));
  const Mesh cube = makeBox(Eigen::Vector3d(0.2, 0.2, 0.1));
  CollisionModel m(probe(meshGeometry(ball)));
  m.setObject(cube, { cube }, Eigen::Isometry3d::Identity(), true);
  m.addObstacle("floor", box(Eigen::Vector3d(1, 1, 0.1)), at(Eigen::Vector3d(0, 0, -0.2)));
  CollisionWorld w(share(m));
  DistanceRequest exact;
  exact.useConvexPieces = false;
  Random rng(7);
  for (int k = 0; k < 12; ++k)
  {
    Eigen::Isometry3d T = at(Eigen::Vector3d(
      rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05), 0.08 + rng.uniform(0.001, 0.05)));
    T.rotate(Eigen::AngleAxisd(rng.uniform(0, M_PI),
      Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized()));
    double low = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& v : ball.vertices)
      low = std::min(low, (T * v).z());
    placeProbe(w, T);
    EXPECT_NEAR(w.linkObjectDistance(1).distance, low - 0.05, 1e-9) << "pose " << k;
    EXPECT_NEAR(w.linkObjectDistance(1, exact).distance, low - 0.05, 1e-9) << "pose " << k;
    EXPECT_FALSE(w.linkCollidesObject(1));
  }
  // Wholly inside the object (no triangles cross): still a collision; touching the floor too.
  placeProbe(w, at(Eigen::Vector3d(0, 0, 0)));
  EXPECT_TRUE(w.linkCollidesObject(1));
  placeProbe(w, at(Eigen::Vector3d(0.3, 0, -0.14)));
  EXPECT_FALSE(w.linkCollidesObject(1));
  const CollisionReport rep = w.checkRobot();
  ASSERT_TRUE(rep.inCollision);
  EXPECT_EQ(rep.pairs[0], std::make_pair(std::string("probe"), std::string("floor")));
  // The ball's lowest vertex, its pole, is 0.03 below the centre: 0.02 into the floor (top -0.15).
  EXPECT_NEAR(w.linkObstacleDistance(1, 0).distance, -0.02, 1e-6);
}

TEST(CollisionWorld, AManyGeometryLinksMeshDistanceIsItsNearestGeometrysBruteForceDistance)
{
  // A link of three small spheres 5 cm apart above an object of two separate boxes whose pieces
  // (the boxes) enclose its mesh: the exact distance skips the geometries whose distance to the
  // pieces exceeds the nearest found. Expected: per sphere, its centre's distance to the mesh by
  // brute force over the triangles minus the radius (the tessellation lies within 0.04 mm inside
  // the sphere), the smallest of the three.
  const double r = 0.002;
  Link world, p;
  world.name = "world";
  p.name = "probe";
  for (double x : { 0.0, 0.05, 0.1 })
    p.collisions.push_back(sphere(r, Eigen::Vector3d(x, 0, 0)));
  Joint j;
  j.name = "fix";
  j.type = JointType::Fixed;
  j.parentLink = 0;
  j.childLink = 1;
  auto robot =
    std::make_shared<RobotModel>("probe", std::vector<Link>{ world, p }, std::vector<Joint>{ j });
  Mesh a = makeBox(Eigen::Vector3d(0.1, 0.1, 0.1));
  Mesh b = makeBox(Eigen::Vector3d(0.06, 0.2, 0.08));
  for (auto& v : b.vertices)
    v += Eigen::Vector3d(0.15, 0.0, 0.01);
  ObjectModel object;
  object.mesh = a;
  const int offset = static_cast<int>(a.vertices.size());
  object.mesh.vertices.insert(object.mesh.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (Eigen::Vector3i t : b.triangles)
    object.mesh.triangles.push_back(t + Eigen::Vector3i::Constant(offset));
  CollisionModel m(robot);
  m.setObject(object.mesh, { a, b }, Eigen::Isometry3d::Identity(), true);
  ASSERT_TRUE(m.objectPiecesEncloseMesh());
  CollisionWorld w(share(m));
  DistanceRequest exact;
  exact.useConvexPieces = false;
  Random rng(3);
  int told = 0;
  for (int k = 0; k < 40; ++k)
  {
    Eigen::Isometry3d T = at(Eigen::Vector3d(
      rng.uniform(-0.05, 0.2), rng.uniform(-0.1, 0.1), 0.16 + rng.uniform(0.0, 0.1)));
    T.rotate(Eigen::AngleAxisd(rng.uniform(0, M_PI),
      Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized()));
    std::vector<double> each;
    for (const Geometry& g : p.collisions)
      each.push_back(bench::distanceToMesh(object, T * g.origin.translation()) - r);
    const int nearest = static_cast<int>(std::min_element(each.begin(), each.end()) - each.begin());
    placeProbe(w, T);
    const DistanceResult d = w.linkObjectDistance(1, exact);
    EXPECT_NEAR(d.distance, each[nearest], 4e-5) << "pose " << k;
    std::vector<double> sorted = each;
    std::sort(sorted.begin(), sorted.end());
    if (sorted[1] - sorted[0] > 1e-3)
    {
      ++told;
      EXPECT_EQ(d.linkGeometry, nearest) << "pose " << k;
    }
  }
  EXPECT_GT(told, 30); // most poses tell the nearest sphere apart
}
