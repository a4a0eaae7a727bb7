// Splitting an object into OCP regions: by hand planes (the paper's vase, Fig. 4) and
// automatically.
#include "TestSupport.h"
#include "geometry/Mesh.h"
#include "geometry/ObjectSplitter.h"
#include "util/Error.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numeric>

using namespace graspbox;
using graspbox::test::isApprox;

namespace
{

/// The sample vase (docs/geometry.md has the same profile): a solid of revolution about z, 0.38 m
/// tall, in three parts like the paper's Fig. 4 — a body of radius 0.06 m over z in [0, 0.10], a
/// neck of radius 0.0335 m over [0.10, 0.32] (region B: 0.22 x 0.067 x 0.067 m) and a lip of radius
/// 0.05 m over [0.32, 0.38]. Rings every 0.02 m, 48 segments.
Mesh makeSampleVase()
{
  std::vector<Eigen::Vector2d> rz;
  auto straight = [&rz](double r, double z0, double z1)
  {
    const int n = static_cast<int>(std::lround((z1 - z0) / 0.02));
    for (int i = 0; i <= n; ++i)
      rz.emplace_back(r, z0 + (z1 - z0) * i / n);
  };
  straight(0.06, 0.0, 0.10);
  straight(0.0335, 0.10, 0.32);
  straight(0.05, 0.32, 0.38);
  return makeRevolution(rz, 48);
}

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();

/// Which faces of each vase OCP must touch another: the body's top, both ends of the neck, the
/// lip's bottom. Region order: body, neck, lip.
void expectVaseTouching(const std::vector<ObjectConvexPolygon>& ocps)
{
  ASSERT_EQ(ocps.size(), 3u);
  for (int i = 0; i < 3; ++i)
    for (int f = 0; f < 6; ++f)
    {
      const double up = ocps[i].faceNormal(f).dot(kUp);
      const bool expected =
        (i == 0 && up > 0.99) || (i == 1 && std::abs(up) > 0.99) || (i == 2 && up < -0.99);
      EXPECT_EQ(ocps[i].faceTouchesOther[f], expected) << "region " << i << " face " << f;
    }
}

void expectVaseBoxes(const std::vector<ObjectConvexPolygon>& ocps, double tol)
{
  ASSERT_EQ(ocps.size(), 3u);
  // Body 0.12 x 0.12 x 0.10, neck (region B) 0.22 x 0.067 x 0.067, lip 0.10 x 0.10 x 0.06.
  EXPECT_TRUE(isApprox(ocps[0].e_o, Eigen::Vector3d(0.12, 0.12, 0.10), tol));
  EXPECT_TRUE(isApprox(ocps[1].e_o, Eigen::Vector3d(0.22, 0.067, 0.067), tol));
  EXPECT_TRUE(isApprox(ocps[2].e_o, Eigen::Vector3d(0.10, 0.10, 0.06), tol));
  EXPECT_NEAR(std::abs(ocps[1].R_o.col(0).dot(kUp)), 1.0, 1e-9); // the neck's long axis is z
  EXPECT_TRUE(isApprox(ocps[0].p_o, Eigen::Vector3d(0, 0, 0.05), tol));
  EXPECT_TRUE(isApprox(ocps[1].p_o, Eigen::Vector3d(0, 0, 0.21), tol));
  EXPECT_TRUE(isApprox(ocps[2].p_o, Eigen::Vector3d(0, 0, 0.35), tol));
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(ocps[i].region, i);
}

} // namespace

TEST(Splitter, VaseByHandPlanesGivesPaperRegionB)
{
  const Mesh vase = makeSampleVase();
  ASSERT_TRUE(isClosed(vase));
  const std::vector<SplitPlane> planes = { { kUp, 0.10 }, { kUp, 0.32 } };
  const auto ocps = splitByPlanes(vase, planes);
  ASSERT_EQ(ocps.size(), 3u);
  // Paper, Sec. V: region B's OCP is (0.22, 0.067, 0.067) m. The 48-gon has vertices on x and y,
  // so the neck's box is exact here; allow 3 mm as the paper's figures are rounded.
  expectVaseBoxes(ocps, 3e-3);
  EXPECT_TRUE(isApprox(ocps[1].e_o, Eigen::Vector3d(0.22, 0.067, 0.067), 1e-9));
  expectVaseTouching(ocps);
  // Every triangle in exactly one region; the steps' annuli (centroids on the planes) stay with the
  // body and the lip they close, so the neck is its side wall alone: 11 bands of 2 x 48 triangles.
  std::size_t total = 0;
  for (const auto& o : ocps)
    total += o.triangles.size();
  EXPECT_EQ(total, vase.triangleCount());
  EXPECT_EQ(ocps[1].triangles.size(), 11u * 2u * 48u);
}

TEST(Splitter, VaseSplitsAutomaticallyIntoThreeRegions)
{
  const Mesh vase = makeSampleVase();
  std::vector<SplitPlane> cuts;
  const auto ocps = splitAutomatically(vase, SplitOptions(), &cuts);
  ASSERT_EQ(ocps.size(), 3u);
  expectVaseBoxes(ocps, 3e-3);
  expectVaseTouching(ocps);
  ASSERT_EQ(cuts.size(), 2u);
  // The cuts are horizontal, at the steps (within a ring spacing).
  std::vector<double> heights;
  for (const auto& c : cuts)
  {
    EXPECT_NEAR(std::abs(c.normal.dot(kUp)), 1.0, 1e-9);
    heights.push_back(c.offset * c.normal.z());
  }
  std::sort(heights.begin(), heights.end());
  EXPECT_NEAR(heights[0], 0.10, 0.01);
  EXPECT_NEAR(heights[1], 0.32, 0.01);
  // The total box volume: the three boxes by hand, about 55 % of the single box (0.38 x 0.12 x
  // 0.12).
  double v = 0.0;
  for (const auto& o : ocps)
    v += o.volume();
  EXPECT_NEAR(v, 0.12 * 0.12 * 0.10 + 0.22 * 0.067 * 0.067 + 0.10 * 0.10 * 0.06, 2e-5);
}

TEST(Splitter, BoxIsNotSplit)
{
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  const Mesh box = makeBox({ 0.3, 0.2, 0.1 }).transformed(T);
  const auto ocps = splitAutomatically(box);
  ASSERT_EQ(ocps.size(), 1u);
  EXPECT_TRUE(isApprox(ocps[0].e_o, Eigen::Vector3d(0.3, 0.2, 0.1), 1e-12));
  for (bool t : ocps[0].faceTouchesOther)
    EXPECT_FALSE(t);
  // A cylinder cut anywhere still needs the same box in total: no gain, no split.
  EXPECT_EQ(splitAutomatically(makeCylinder(0.03, 0.3, 32)).size(), 1u);
}

TEST(Splitter, HammerSplitsIntoHeadAndHandle)
{
  // A 0.1 m cube head and a 0.2 x 0.02 x 0.02 m handle: one cut saves 64 % of the box volume.
  Mesh m = makeBox({ 0.1, 0.1, 0.1 });
  m.transform(Eigen::Isometry3d(Eigen::Translation3d(-0.15, 0, 0)));
  m.append(makeBox({ 0.2, 0.02, 0.02 }));
  std::vector<SplitPlane> cuts;
  const auto ocps = splitAutomatically(m, SplitOptions(), &cuts);
  ASSERT_EQ(ocps.size(), 2u);
  ASSERT_EQ(cuts.size(), 1u);
  EXPECT_NEAR(std::abs(cuts[0].normal.x()), 1.0, 1e-9);
  EXPECT_TRUE(isApprox(ocps[0].p_o, Eigen::Vector3d(-0.15, 0, 0), 1e-9));
  EXPECT_TRUE(isApprox(ocps[0].e_o, Eigen::Vector3d::Constant(0.1), 1e-9));
  EXPECT_TRUE(isApprox(ocps[1].p_o, Eigen::Vector3d(0, 0, 0), 1e-9));
  EXPECT_TRUE(isApprox(ocps[1].e_o, Eigen::Vector3d(0.2, 0.02, 0.02), 1e-9));
  // The handle's end lies on the head's face: exactly those two faces touch.
  for (int f = 0; f < 6; ++f)
  {
    EXPECT_EQ(ocps[0].faceTouchesOther[f], ocps[0].faceNormal(f).x() > 0.99) << "head face " << f;
    EXPECT_EQ(ocps[1].faceTouchesOther[f], ocps[1].faceNormal(f).x() < -0.99)
      << "handle face " << f;
  }
}

TEST(Splitter, GreedyCutsDoNotSplitASymmetricDumbbell)
{
  // Documented limitation (docs/geometry.md): two cubes joined by a thin bar need two cuts before
  // any volume is saved (after one cut the bar-plus-cube half still needs the full-height box), so
  // the one-cut-at-a-time rule keeps it whole. Hand planes split it.
  Mesh m = makeBox({ 0.1, 0.1, 0.1 });
  m.transform(Eigen::Isometry3d(Eigen::Translation3d(-0.15, 0, 0)));
  m.append(makeBox({ 0.2, 0.02, 0.02 }));
  Mesh right = makeBox({ 0.1, 0.1, 0.1 });
  right.transform(Eigen::Isometry3d(Eigen::Translation3d(0.15, 0, 0)));
  m.append(right);
  EXPECT_EQ(splitAutomatically(m).size(), 1u);
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  const auto ocps = splitByPlanes(m, { { x, -0.1 }, { x, 0.1 } });
  ASSERT_EQ(ocps.size(), 3u);
  EXPECT_TRUE(isApprox(ocps[1].e_o, Eigen::Vector3d(0.2, 0.02, 0.02), 1e-9));
}

TEST(Splitter, StoppingRulesLimitTheSplit)
{
  const Mesh vase = makeSampleVase();
  SplitOptions one;
  one.maxRegions = 1;
  EXPECT_EQ(splitAutomatically(vase, one).size(), 1u);
  SplitOptions shallow;
  shallow.maxDepth = 1;
  EXPECT_EQ(splitAutomatically(vase, shallow).size(), 2u);
  SplitOptions strict;
  strict.acceptRatio = 0.5; // the vase's first cut saves about 22 %: rejected
  EXPECT_EQ(splitAutomatically(vase, strict).size(), 1u);
  SplitOptions bad;
  bad.acceptRatio = 0.0;
  EXPECT_THROW(splitAutomatically(vase, bad), InvalidArgument);
}

TEST(Splitter, PlaneSplitEdgeCases)
{
  const Mesh box = makeBox({ 0.2, 0.2, 0.2 });
  // No planes: the whole object.
  const auto whole = splitByPlanes(box, {});
  ASSERT_EQ(whole.size(), 1u);
  EXPECT_TRUE(isApprox(whole[0].e_o, Eigen::Vector3d::Constant(0.2), 1e-12));
  // A plane missing the object leaves one region; a non-unit normal is normalised (2 z = 0.1 is
  // z = 0.05).
  EXPECT_EQ(splitByPlanes(box, { { kUp, 1.0 } }).size(), 1u);
  const auto halves = splitByPlanes(box, { { 2.0 * kUp, 0.1 } });
  EXPECT_EQ(halves.size(), 2u);
  EXPECT_THROW(splitByPlanes(box, { { Eigen::Vector3d::Zero(), 0.0 } }), InvalidArgument);
  EXPECT_THROW(splitByPlanes(Mesh{}, {}), GeometryError);
  EXPECT_THROW(splitAutomatically(Mesh{}), GeometryError);
}
