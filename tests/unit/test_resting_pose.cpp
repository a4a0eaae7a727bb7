// Stable rests on a horizontal support, against hand-computed faces, heights and margins.
#include "TestSupport.h"
#include "geometry/RestingPose.h"
#include "util/Error.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace graspbox;

namespace
{

/// A prism: the triangle (x, y) = a, b, c extruded from z = -h/2 to h/2, outward wound.
Mesh prism(Eigen::Vector2d a, Eigen::Vector2d b, Eigen::Vector2d c, double h)
{
  Mesh m;
  for (double z : { -0.5 * h, 0.5 * h })
    for (const auto& p : { a, b, c })
      m.vertices.emplace_back(p.x(), p.y(), z);
  m.triangles = { { 0, 2, 1 }, { 3, 4, 5 }, { 0, 1, 4 }, { 0, 4, 3 }, { 1, 2, 5 }, { 1, 5, 4 },
    { 2, 0, 3 }, { 2, 3, 5 } };
  return m;
}

int countNormal(const std::vector<RestPose>& rests, const Eigen::Vector3d& n)
{
  int k = 0;
  for (const RestPose& r : rests)
    k += (r.faceNormal - n).norm() < 1e-9;
  return k;
}

} // namespace

TEST(RestingPose, ABoxRestsOnEachOfItsSixFacesLowestFirst)
{
  const Mesh box = makeBox({ 0.1, 0.2, 0.4 });
  const auto rests = stableRestPoses(box, Eigen::Vector3d::Zero());
  ASSERT_EQ(rests.size(), 6u);
  // Heights are the half extents, each twice: 0.2 (on a +-z face), 0.1, 0.05 (on a +-x face).
  const double expected[] = { 0.05, 0.05, 0.1, 0.1, 0.2, 0.2 };
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(rests[i].comHeight, expected[i], 1e-12) << i;
  // On a +-x face the centre projects to the middle of a 0.2 x 0.4 rectangle: margin 0.1.
  EXPECT_NEAR(rests[0].margin, 0.1, 1e-12);
  EXPECT_NEAR(rests[0].faceArea, 0.2 * 0.4, 1e-12);
  // The file's own upright (resting on its -z face) is listed and is the default.
  const int up = defaultRestIndex(rests);
  ASSERT_GE(up, 0);
  EXPECT_TRUE(rests[up].upright);
  EXPECT_TRUE(rests[up].rotation.isApprox(Eigen::Matrix3d::Identity(), 1e-15));
  EXPECT_NEAR(rests[up].comHeight, 0.2, 1e-12);
}

TEST(RestingPose, ACentreOfMassNearAnEdgeRemovesTheRestsItOverhangs)
{
  const Mesh cube = makeBox({ 0.1, 0.1, 0.1 });
  // com 0.049 towards +x: on the four side faces around x it projects 0.001 m from the +x edge,
  // within the 2 mm margin; on the +-x faces it projects to their centre (margin 0.05).
  const auto rests = stableRestPoses(cube, Eigen::Vector3d(0.049, 0, 0));
  ASSERT_EQ(rests.size(), 2u);
  EXPECT_EQ(countNormal(rests, Eigen::Vector3d::UnitX()), 1);
  EXPECT_EQ(countNormal(rests, -Eigen::Vector3d::UnitX()), 1);
  // Lowest: on the +x face (0.05 - 0.049 = 0.001 m above it), then -x (0.099).
  EXPECT_NEAR(rests[0].comHeight, 0.001, 1e-12);
  EXPECT_NEAR(rests[1].comHeight, 0.099, 1e-12);
  // No upright rest: the default is the lowest.
  EXPECT_EQ(defaultRestIndex(rests), 0);
  // With no margin required the four side faces come back (0.001 m inside).
  RestPoseOptions o;
  o.minMargin = 0.0;
  const auto all = stableRestPoses(cube, Eigen::Vector3d(0.049, 0, 0), o);
  ASSERT_EQ(all.size(), 6u);
  // Heights 0.001 (+x), 0.05 four times (the sides), 0.099 (-x); the sides' margin is 0.001.
  for (int i = 1; i <= 4; ++i)
  {
    EXPECT_NEAR(all[i].comHeight, 0.05, 1e-12) << i;
    EXPECT_NEAR(all[i].margin, 0.001, 1e-12) << i;
  }
}

TEST(RestingPose, AnObtuseTriangularPrismCannotRestOnItsShortSide)
{
  // Triangle (0,0), (0.1,0), (0.3,0.1): its centroid (0.1333, 0.0333) lies beyond the side y = 0,
  // which ends at x = 0.1, so that face is unstable. The long side from (0,0) to (0.3,0.1) and the
  // side from (0.1,0) to (0.3,0.1) and the two triangular ends hold.
  const Mesh m = prism({ 0, 0 }, { 0.1, 0 }, { 0.3, 0.1 }, 0.2);
  const Eigen::Vector3d com((0 + 0.1 + 0.3) / 3.0, 0.1 / 3.0, 0.0);
  const auto rests = stableRestPoses(m, com);
  EXPECT_EQ(countNormal(rests, -Eigen::Vector3d::UnitY()), 0);
  EXPECT_EQ(countNormal(rests, Eigen::Vector3d::UnitZ()), 1);
  EXPECT_EQ(countNormal(rests, -Eigen::Vector3d::UnitZ()), 1);
  // The long side: outward normal (1, -3)/sqrt(10) ... pointing away from the third vertex (0.1, 0).
  const Eigen::Vector3d nLong = Eigen::Vector3d(0.1, -0.3, 0).normalized() * -1.0;
  const Eigen::Vector3d nOut = (nLong.dot(Eigen::Vector3d(0.1, 0, 0)) > 0) ? -nLong : nLong;
  ASSERT_EQ(countNormal(rests, nOut), 1);
  // Its height: the distance from com to the line through the origin with direction (0.3, 0.1).
  const Eigen::Vector2d dir = Eigen::Vector2d(0.3, 0.1).normalized();
  const double dist = std::abs(dir.x() * com.y() - dir.y() * com.x());
  for (const RestPose& r : rests)
    if ((r.faceNormal - nOut).norm() < 1e-9)
      EXPECT_NEAR(r.comHeight, dist, 1e-12);
  EXPECT_EQ(rests.size(), 4u);
}

TEST(RestingPose, TheRestingPoseTouchesTheSupportWithTheCentreAboveTheSpot)
{
  const Mesh box = makeBox({ 0.1, 0.2, 0.4 });
  const Eigen::Vector3d com(0.01, -0.02, 0.03);
  const auto rests = stableRestPoses(box, com);
  ASSERT_FALSE(rests.empty());
  for (const RestPose& r : rests)
  {
    const Eigen::Isometry3d T = restingPose(r, com, 0.75, { 0.45, -0.25 });
    double lowest = 1e9;
    for (const auto& v : box.vertices)
      lowest = std::min(lowest, (T * v).z());
    EXPECT_NEAR(lowest, 0.75, 1e-12);
    const Eigen::Vector3d c = T * com;
    EXPECT_NEAR(c.x(), 0.45, 1e-12);
    EXPECT_NEAR(c.y(), -0.25, 1e-12);
    EXPECT_NEAR(c.z() - 0.75, r.comHeight, 1e-12);
    // The face rests flat: its normal points straight down.
    EXPECT_NEAR((T.linear() * r.faceNormal - Eigen::Vector3d(0, 0, -1)).norm(), 0.0, 1e-12);
  }
}

TEST(RestingPose, BadInputIsAClearError)
{
  EXPECT_THROW(stableRestPoses(Mesh{}, Eigen::Vector3d::Zero()), GeometryError);
  EXPECT_THROW(stableRestPoses(makeBox({ 0.1, 0.1, 0.1 }), Eigen::Vector3d(NAN, 0, 0)),
    GeometryError);
  // A centre of mass outside the hull: nowhere to rest.
  EXPECT_TRUE(stableRestPoses(makeBox({ 0.1, 0.1, 0.1 }), Eigen::Vector3d(1, 1, 1)).empty());
  EXPECT_EQ(defaultRestIndex({}), -1);
}
