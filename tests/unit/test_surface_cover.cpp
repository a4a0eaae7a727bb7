// The object's surface cover (geometry/PatchBoxes.h, CollisionModel::linkObjectSurfaceBound) and
// the bounded exact distance (DistanceRequest::exactUpTo), against a brute-force distance over
// the triangles (tests/bench/MeshDistance.h) on a torus of 8,192 triangles: concave inside its
// hole, where a convex hull would bridge it.
#include "../bench/MeshDistance.h"
#include "MeshBuilders.h"
#include "ModelBuilders.h"
#include "collision/CollisionModel.h"
#include "geometry/PatchBoxes.h"
#include "util/Error.h"

#include <cmath>
#include <gtest/gtest.h>
#include <memory>
#include <random>

using namespace graspbox;

namespace
{

constexpr double kRing = 0.05;   // torus: centre circle radius, m
constexpr double kTube = 0.02;   // tube radius, m
constexpr double kBall = 0.005;  // the link's sphere, m
constexpr double kTessel = 1e-4; // the sphere's tessellation lies this close inside it

Mesh torus(int around, int tube)
{
  Mesh m;
  for (int i = 0; i < around; ++i)
    for (int j = 0; j < tube; ++j)
    {
      const double u = 2.0 * M_PI * i / around, v = 2.0 * M_PI * j / tube;
      const double rr = kRing + kTube * std::cos(v);
      m.vertices.emplace_back(rr * std::cos(u), rr * std::sin(u), kTube * std::sin(v));
    }
  auto at = [&](int i, int j) { return (i % around) * tube + (j % tube); };
  for (int i = 0; i < around; ++i)
    for (int j = 0; j < tube; ++j)
    {
      m.triangles.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.triangles.emplace_back(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return m;
}

std::shared_ptr<CollisionModel> ballAndObject(const Mesh& object)
{
  return test::ballAndObject(object, kBall);
}

/// Ball centres around the torus: outside it, in its hole, above and below; none inside the tube.
std::vector<Eigen::Vector3d> ballCentres(int count)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.09, 0.09);
  std::vector<Eigen::Vector3d> out;
  while (static_cast<int>(out.size()) < count)
  {
    const Eigen::Vector3d p(u(rng), u(rng), 0.5 * u(rng));
    const double ring = std::hypot(p.x(), p.y()) - kRing;
    if (std::hypot(ring, p.z()) > kTube + kBall + 1e-4)
      out.push_back(p);
  }
  return out;
}

double bruteGap(const ObjectModel& object, const Eigen::Vector3d& centre)
{
  return bench::distanceToMesh(object, centre) - kBall;
}

} // namespace

TEST(PatchBoxes, EveryTriangleIsInOnePatchWhoseBoxHoldsItsVertices)
{
  const Mesh m = torus(64, 64);
  for (int maxTriangles : { 1, 16, 64, 100000 })
  {
    PatchLimits limits;
    limits.maxTriangles = maxTriangles;
    const std::vector<PatchBox> boxes = patchBoxes(m, limits);
    std::vector<int> seen(m.triangles.size(), 0);
    for (const PatchBox& b : boxes)
    {
      EXPECT_LE(static_cast<int>(b.triangles.size()), maxTriangles);
      EXPECT_FALSE(b.triangles.empty());
      const Eigen::Matrix3d R = b.pose.linear();
      EXPECT_TRUE((R.transpose() * R).isIdentity(1e-12));
      EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
      EXPECT_TRUE((b.halfExtents.array() >= 1e-7).all());
      for (int t : b.triangles)
      {
        ++seen[t];
        for (int k = 0; k < 3; ++k)
        {
          const Eigen::Vector3d p = b.pose.inverse() * m.vertices[m.triangles[t][k]];
          EXPECT_TRUE((p.cwiseAbs().array() <= b.halfExtents.array() + 1e-12).all());
        }
      }
    }
    for (int s : seen)
      ASSERT_EQ(s, 1) << "maxTriangles " << maxTriangles;
    // Median splits of 8,192 triangles: 8,192 / maxTriangles patches, rounded up to a power of 2.
    const int expected = maxTriangles >= 8192 ? 1 : 8192 / maxTriangles;
    EXPECT_EQ(static_cast<int>(boxes.size()), expected);
  }
  const std::vector<PatchBox> again = patchBoxes(m), first = patchBoxes(m);
  ASSERT_EQ(again.size(), first.size());
  for (std::size_t i = 0; i < first.size(); ++i)
  {
    EXPECT_TRUE(again[i].pose.isApprox(first[i].pose, 0.0));
    EXPECT_EQ(again[i].triangles, first[i].triangles);
  }
}

TEST(PatchBoxes, AFlatSquareGetsAThinSolidBoxAndBadArgumentsThrow)
{
  Mesh square; // 0.1 x 0.06 in the plane z = 0.02, two triangles
  square.vertices = { { 0, 0, 0.02 }, { 0.1, 0, 0.02 }, { 0.1, 0.06, 0.02 }, { 0, 0.06, 0.02 } };
  square.triangles = { { 0, 1, 2 }, { 0, 2, 3 } };
  PatchLimits limits;
  limits.maxTriangles = 2;
  limits.minHalfExtent = 1e-6;
  const std::vector<PatchBox> one = patchBoxes(square, limits);
  ASSERT_EQ(one.size(), 1u);
  Eigen::Vector3d h = one[0].halfExtents;
  std::sort(h.data(), h.data() + 3);
  EXPECT_NEAR(h[0], 1e-6, 1e-15);
  EXPECT_NEAR(h[1], 0.03, 1e-12);
  EXPECT_NEAR(h[2], 0.05, 1e-12);
  EXPECT_TRUE(one[0].pose.translation().isApprox(Eigen::Vector3d(0.05, 0.03, 0.02), 1e-12));
  EXPECT_TRUE(patchBoxes(Mesh()).empty());
  for (auto bad : { PatchLimits{ 0, 0.0 }, PatchLimits{ 4, -1.0 } })
    EXPECT_THROW(patchBoxes(square, bad), InvalidArgument);
}

TEST(SurfaceCover, BoundsTheDistanceToTheTrianglesFromBelowAndCloselyInTheHole)
{
  const Mesh m = torus(64, 64); // 8,192 triangles
  ASSERT_GT(static_cast<int>(m.triangles.size()), CollisionModel::kSurfaceCoverMinTriangles);
  const auto model = ballAndObject(m);
  ASSERT_TRUE(model->objectHasSurfaceCover());
  ObjectModel object;
  object.mesh = m;
  for (const Eigen::Vector3d& c : ballCentres(200))
  {
    const LinkPoses poses{ Eigen::Isometry3d(Eigen::Translation3d(c)) };
    const double gap = bruteGap(object, c);
    const double bound = model->linkObjectSurfaceBound(poses, 0);
    EXPECT_LE(bound, gap + 1e-12) << c.transpose();
    EXPECT_GT(bound, gap - 0.01) << c.transpose(); // patches of about 2 x 2.5 cm, 4-6 mm deep
    // Stopping early: still a lower bound; at most `enough` where the full bound is, else it.
    for (double enough : { gap - 0.004, gap + 0.01 })
    {
      const double early = model->linkObjectSurfaceBound(poses, 0, enough);
      EXPECT_LE(early, gap + 1e-12);
      if (bound <= enough)
        EXPECT_LE(early, enough);
      else
        EXPECT_EQ(early, bound);
    }
  }
  // In the hole, on the axis: 0.025 m from the ball to the tube's inner side, where the torus's
  // convex hull would give a negative distance; the boxes of the inner side's patches (a few mm
  // deep) keep the bound positive and within their depth.
  const LinkPoses centre{ Eigen::Isometry3d::Identity() };
  const double hole = model->linkObjectSurfaceBound(centre, 0);
  EXPECT_GT(hole, kRing - kTube - kBall - 0.007);
  EXPECT_LE(hole, bruteGap(object, Eigen::Vector3d::Zero()) + 1e-12);
}

TEST(SurfaceCover, IsTightAboveAFlatFace)
{
  // A 0.1 m cube with faces of 20 x 20 squares (4,800 triangles, patches of about 2.5 cm): a
  // patch within a face is flat, its box 2e-7 m deep, so near the middle of a face the bound is
  // the height minus the radius. (Farther up, the boxes of patches folded over the cube's edges,
  // tilted and a centimetre deep, come nearer than the face: there it is only a lower bound.)
  const Mesh cube =
    test::gridBoxBetween(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(0.1), 20);
  const auto model = ballAndObject(cube);
  ASSERT_TRUE(model->objectHasSurfaceCover());
  for (double h : { 0.0051, 0.008, 0.0101, 0.012, 0.02, 0.05 })
    for (double x : { 0.04, 0.05, 0.06 })
    {
      const LinkPoses poses{ Eigen::Isometry3d(Eigen::Translation3d(x, 0.05, 0.1 + h)) };
      const double bound = model->linkObjectSurfaceBound(poses, 0);
      EXPECT_LE(bound, h - kBall + 1e-12);
      if (h <= 0.012)
        EXPECT_GE(bound, h - kBall - 1e-6) << "h " << h << " x " << x;
    }
}

TEST(SurfaceCover, SmallMeshesHaveNoCover)
{
  const auto model = ballAndObject(torus(32, 32)); // 2,048 triangles
  EXPECT_FALSE(model->objectHasSurfaceCover());
  EXPECT_EQ(model->linkObjectSurfaceBound({ Eigen::Isometry3d::Identity() }, 0),
    std::numeric_limits<double>::infinity());
}

TEST(ExactUpTo, ExactBelowTheLimitAndTheLimitAsALowerBoundBeyondIt)
{
  const Mesh m = torus(64, 64);
  const auto model = ballAndObject(m);
  ObjectModel object;
  object.mesh = m;
  int beyond = 0;
  for (const Eigen::Vector3d& c : ballCentres(100))
  {
    const LinkPoses poses{ Eigen::Isometry3d(Eigen::Translation3d(c)) };
    const double gap = bruteGap(object, c);
    DistanceRequest req;
    req.useConvexPieces = false;
    const DistanceResult full = model->linkObjectDistance(poses, 0, req);
    EXPECT_NEAR(full.distance, gap, kTessel);
    EXPECT_FALSE(full.beyond);
    req.exactUpTo = gap + 1e-3;
    const DistanceResult near = model->linkObjectDistance(poses, 0, req);
    EXPECT_FALSE(near.beyond);
    EXPECT_NEAR(near.distance, gap, kTessel);
    EXPECT_EQ(near.distance, full.distance);
    EXPECT_TRUE(near.pointOnObject.isApprox(full.pointOnObject, 0.0));
    EXPECT_NEAR(bench::distanceToMesh(object, near.pointOnObject), 0.0, 1e-12);
    if (gap > 2e-3)
    {
      req.exactUpTo = gap - 1e-3;
      const DistanceResult far = model->linkObjectDistance(poses, 0, req);
      EXPECT_TRUE(far.beyond);
      EXPECT_EQ(far.distance, gap - 1e-3);
      EXPECT_LE(far.distance, gap);
      ++beyond;
    }
  }
  EXPECT_GT(beyond, 50);
}
