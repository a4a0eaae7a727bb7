// The tests' own point-to-mesh distance (tests/bench/MeshDistance.h), which checks that planned
// contacts lie on a scanned object: against distances worked out by hand for the unit right
// triangle (0,0,0), (1,0,0), (0,1,0) and a unit box.
#include "../bench/MeshDistance.h"
#include "geometry/Mesh.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace graspbox;
using bench::distanceToTriangle;

TEST(MeshDistance, PointsAboveInsideBeyondAnEdgeAndBeyondAVertex)
{
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_NEAR(distanceToTriangle({ 0.2, 0.3, 0.5 }, a, b, c), 0.5, 1e-15);  // above the inside
  EXPECT_NEAR(distanceToTriangle({ 0.2, 0.3, 0.0 }, a, b, c), 0.0, 1e-15);  // in it
  EXPECT_NEAR(distanceToTriangle({ 0.5, -2.0, 0.0 }, a, b, c), 2.0, 1e-15); // beyond edge ab
  // Beyond the hypotenuse: (1, 1, 0) is sqrt(2)/2 from the line x + y = 1, nearest at (0.5, 0.5).
  EXPECT_NEAR(distanceToTriangle({ 1.0, 1.0, 0.0 }, a, b, c), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(
    distanceToTriangle({ 2.0, -1.0, 2.0 }, a, b, c), std::sqrt(1 + 1 + 4), 1e-15); // vertex b
  EXPECT_NEAR(distanceToTriangle({ -3.0, -4.0, 0.0 }, a, b, c), 5.0, 1e-15);       // vertex a
}

TEST(MeshDistance, ABoxAtAPose)
{
  ObjectModel box;
  box.mesh = makeBox({ 0.2, 0.4, 0.6 }); // centred: faces at +-0.1, +-0.2, +-0.3
  box.pose.translation() = Eigen::Vector3d(1, 2, 3);
  EXPECT_NEAR(bench::distanceToMesh(box, { 1.0, 2.0, 3.5 }), 0.2, 1e-12); // over the top
  EXPECT_NEAR(
    bench::distanceToMesh(box, { 1.0, 2.0, 3.0 }), 0.1, 1e-12); // the centre: nearest x face
  EXPECT_NEAR(bench::distanceToMesh(box, { 1.1, 2.2, 3.3 }), 0.0, 1e-12); // a corner
  EXPECT_NEAR(bench::distanceToMesh(box, { 1.4, 2.6, 3.3 }), 0.5, 1e-12); // off an edge: 0.3, 0.4
}
