// Closing a finger onto the object (hand/FingerCloser.h) against the analytic contact angle of a
// one-joint finger whose tip sphere swings into a box's face, for an object of two separate boxes
// whose convex pieces enclose its mesh (the closer then skips mesh queries by the pieces' lower
// bounds) and for the same pieces not declared as enclosing it; and a tip sweeping past a box's
// edge at a gap within and beyond the tolerance, on a coarse mesh and on a fine one large enough
// for the surface cover (CollisionModel::linkObjectSurfaceBound).
#include "../bench/MeshDistance.h"
#include "MeshBuilders.h"
#include "ModelBuilders.h"
#include "TestSupport.h"
#include "collision/CollisionWorld.h"
#include "hand/FingerCloser.h"
#include "model/RobotModel.h"

#include <cmath>
#include <gtest/gtest.h>
#include <memory>

using namespace graspbox;

namespace
{

constexpr double kR = 0.005;     // sphere radius, m
constexpr double kTip = 0.11;    // the distal sphere's distance from the joint axis, m
constexpr double kFace = 0.04;   // box A's near face: y = 0.04
constexpr double kTol = 2e-3;    // contact tolerance, m
constexpr double kTessel = 1e-4; // the spheres' tessellation lies this close inside them

Geometry sphereAt(double x)
{
  Geometry g;
  g.kind = Geometry::Kind::Sphere;
  g.radius = kR;
  g.origin.translation() = Eigen::Vector3d(x, 0, 0);
  return g;
}

/// world -(revolute about z at the origin)- proximal (a sphere 0.05 from the axis) -(fixed at
/// x = 0.08)- distal (a sphere 0.03 further: 0.11 from the axis).
std::shared_ptr<RobotModel> finger()
{
  Link world = test::makeLink("world"), proximal = test::makeLink("proximal"),
       distal = test::makeLink("distal");
  proximal.collisions.push_back(sphereAt(0.05));
  distal.collisions.push_back(sphereAt(0.03));
  const Joint j = test::makeJoint(
    "j", JointType::Revolute, 0, 1, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), -1.0, 1.5);
  const Joint f = test::makeJoint("f", JointType::Fixed, 1, 2, Eigen::Vector3d(0.08, 0, 0));
  return std::make_shared<RobotModel>(
    "finger", std::vector<Link>{ world, proximal, distal }, std::vector<Joint>{ j, f });
}

Mesh boxBetween(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi)
{
  Mesh m = makeBox(hi - lo);
  for (auto& v : m.vertices)
    v += 0.5 * (lo + hi);
  return m;
}

struct TwoBoxes
{
  Mesh a = boxBetween({ 0.09, kFace, -0.02 }, { 0.13, 0.08, 0.02 });  // in the tip's sweep
  Mesh b = boxBetween({ -0.2, -0.05, -0.02 }, { -0.15, 0.05, 0.02 }); // behind the finger
  Mesh both() const
  {
    Mesh m = a;
    const int offset = static_cast<int>(m.vertices.size());
    m.vertices.insert(m.vertices.end(), b.vertices.begin(), b.vertices.end());
    for (Eigen::Vector3i t : b.triangles)
      m.triangles.push_back(t + Eigen::Vector3i::Constant(offset));
    return m;
  }
};

CloseResult close(bool enclose, double q0)
{
  const auto robot = finger();
  const TwoBoxes boxes;
  auto model = std::make_shared<CollisionModel>(robot);
  model->setObject(boxes.both(), { boxes.a, boxes.b }, Eigen::Isometry3d::Identity(), enclose);
  EXPECT_EQ(model->objectPiecesEncloseMesh(), enclose);
  CollisionWorld world(model);
  CloseRequest req;
  req.closingVariable = 0;
  req.closingSign = 1.0;
  req.contactLinks = { 1, 2 };
  req.contactTolerance = kTol;
  Eigen::VectorXd q(1);
  q[0] = q0;
  return closeFinger(*robot, world, q, req);
}

/// The contact the analysis predicts: the distal sphere on box A's face y = 0.04, the joint at an
/// angle where the sphere's gap to that face, 0.04 - (0.11 sin q + r), is within the tolerance;
/// the gap by brute force over the object's triangles agrees.
void expectDistalOnTheFace(const CloseResult& r)
{
  ASSERT_TRUE(r.contact) << r.reason;
  EXPECT_EQ(r.link, 2);
  const double q = r.q[0];
  const double gap = kFace - (kTip * std::sin(q) + kR);
  EXPECT_GT(gap, -kTessel);
  EXPECT_LE(gap, kTol + kTessel);
  EXPECT_NEAR(r.distance.distance, gap, kTessel);
  EXPECT_NEAR(r.distance.pointOnObject.y(), kFace, 1e-9);
  ObjectModel object;
  object.mesh = TwoBoxes().both();
  const Eigen::Vector3d centre(kTip * std::cos(q), kTip * std::sin(q), 0.0);
  EXPECT_NEAR(bench::distanceToMesh(object, centre) - kR, gap, 1e-12);
  // The proximal sphere, 0.05 from the axis, is far from both boxes.
  const Eigen::Vector3d proximal(0.05 * std::cos(q), 0.05 * std::sin(q), 0.0);
  EXPECT_GT(bench::distanceToMesh(object, proximal) - kR, 0.02);
}

/// A box beyond the tip's circle (radius 0.11 about the joint axis) whose edge along z, at angle
/// 0.3 rad, is `gap` outside the tip sphere's sweep: the box spans x >= Px, y >= Py from that
/// edge, so the edge is the box's nearest point to every position of the tip.
Mesh edgeBox(double gap, int grid)
{
  const double r = kTip + kR + gap;
  const Eigen::Vector3d lo(r * std::cos(0.3), r * std::sin(0.3), -0.02);
  const Eigen::Vector3d hi = lo + Eigen::Vector3d(0.04, 0.04, 0.04);
  return grid > 1 ? test::gridBoxBetween(lo, hi, grid) : boxBetween(lo, hi);
}

CloseResult sweepPastTheEdge(double gap, int grid, bool enclose)
{
  const auto robot = finger();
  auto model = std::make_shared<CollisionModel>(robot);
  const Mesh mesh = edgeBox(gap, grid);
  model->setObject(mesh, { edgeBox(gap, 1) }, Eigen::Isometry3d::Identity(), enclose);
  EXPECT_EQ(model->objectHasSurfaceCover(), grid >= 19); // 12 * 19^2 = 4,332 triangles
  CollisionWorld world(model);
  CloseRequest req;
  req.closingVariable = 0;
  req.closingSign = 1.0;
  req.contactLinks = { 2 };
  req.contactTolerance = kTol;
  return closeFinger(*robot, world, Eigen::VectorXd::Zero(1), req);
}

} // namespace

TEST(FingerCloser, ATipSweepingPastAnEdgeTouchesItWithinTheToleranceOnly)
{
  for (int grid : { 1, 20 })
    for (bool enclose : { true, false })
    {
      SCOPED_TRACE("grid " + std::to_string(grid) + (enclose ? ", enclosing pieces" : ""));
      // 1 mm from the sweep: a contact, at a gap the brute-force distance confirms.
      const CloseResult near = sweepPastTheEdge(1e-3, grid, enclose);
      ASSERT_TRUE(near.contact) << near.reason;
      ObjectModel object;
      object.mesh = edgeBox(1e-3, grid);
      const double q = near.q[0];
      const Eigen::Vector3d tip(kTip * std::cos(q), kTip * std::sin(q), 0.0);
      const double gap = bench::distanceToMesh(object, tip) - kR;
      EXPECT_GT(gap, 1e-3 - kTessel);
      EXPECT_LE(gap, kTol + kTessel);
      EXPECT_NEAR(near.distance.distance, gap, kTessel);
      // 3 mm from it: the tip passes the edge and the joint reaches its limit.
      const CloseResult far = sweepPastTheEdge(3e-3, grid, enclose);
      EXPECT_FALSE(far.contact);
      EXPECT_EQ(far.reason, "joint limit reached without contact");
      EXPECT_DOUBLE_EQ(far.q[0], 1.5);
    }
}

TEST(FingerCloser, ClosesTheTipOntoTheFaceAtTheAnalyticAngle)
{
  expectDistalOnTheFace(close(true, 0.0));
  expectDistalOnTheFace(close(false, 0.0));
  // Contact at q* = asin((0.04 - r) / 0.11) = 0.3236 rad, reached from below.
  const CloseResult r = close(true, 0.0);
  EXPECT_LE(r.q[0], std::asin((kFace - kR) / kTip) + 1e-3);
}

TEST(FingerCloser, AFingerStartingInsideTheObjectOpensThenCloses)
{
  // At q = 0.5 the distal sphere's centre (0.0965, 0.0527) is inside box A.
  const CloseResult in = close(true, 0.5);
  expectDistalOnTheFace(in);
  EXPECT_LT(in.q[0], 0.5);
  expectDistalOnTheFace(close(false, 0.5));
}
