// The automatic split's fast candidate evaluation (geometry/CutSweep) against two independent
// expectations: box volumes known by hand, and a brute-force splitter written here from the rule
// of docs/geometry.md that computes both halves' OCPs (computeOcp) for every candidate cut.
#include "TestSupport.h"
#include "geometry/CutSweep.h"
#include "geometry/Mesh.h"
#include "geometry/ObjectConvexPolygon.h"
#include "geometry/ObjectSplitter.h"
#include "io/ObjectLoader.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <numeric>

using namespace graspbox;

namespace
{

Eigen::Vector3d centroidOf(const Mesh& m, int t)
{
  const Eigen::Vector3i& f = m.triangles[t];
  return (m.vertices[f[0]] + m.vertices[f[1]] + m.vertices[f[2]]) / 3.0;
}

double triangleArea(const Mesh& m, int t)
{
  const Eigen::Vector3i& f = m.triangles[t];
  return 0.5 *
    (m.vertices[f[1]] - m.vertices[f[0]]).cross(m.vertices[f[2]] - m.vertices[f[0]]).norm();
}

/// Both halves' OCP volumes by computeOcp; NaN when a half breaks the rules.
double bruteVolume(const Mesh& mesh, const std::vector<int>& tris, const Eigen::Vector3d& axis,
  double cut, const SplitOptions& o, double totalArea)
{
  std::vector<int> low, high;
  double aLow = 0.0, aHigh = 0.0;
  for (int t : tris)
  {
    const bool isLow = axis.dot(centroidOf(mesh, t)) < cut;
    (isLow ? low : high).push_back(t);
    (isLow ? aLow : aHigh) += triangleArea(mesh, t);
  }
  const double minArea = o.minAreaFraction * totalArea;
  if (static_cast<int>(low.size()) < o.minTriangles ||
    static_cast<int>(high.size()) < o.minTriangles || aLow < minArea || aHigh < minArea)
    return std::numeric_limits<double>::quiet_NaN();
  return computeOcp(mesh, low).volume() + computeOcp(mesh, high).volume();
}

std::vector<SurfaceMoments> momentsOf(const Mesh& m, const Eigen::Vector3d& ref)
{
  std::vector<SurfaceMoments> out;
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t)
    out.push_back(triangleMoments(m, t, ref));
  return out;
}

double totalAreaOf(const Mesh& mesh)
{
  double a = 0.0;
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t)
    a += triangleArea(mesh, t);
  return a;
}

/// The brute-force automatic split: regions picked by largest box, 2 x `candidates` cut positions
/// per OCP axis, every one evaluated by computeOcp, the first strictly best (by 1e-12 of the
/// parent) kept. Returns the regions' triangle lists in the split's order.
struct BruteSplit
{
  std::vector<std::vector<int>> regions;
  std::vector<double> offsets;
};

BruteSplit bruteSplit(const Mesh& mesh, const SplitOptions& o)
{
  const double totalArea = totalAreaOf(mesh);
  struct R
  {
    std::vector<int> tris;
    double volume;
    ObjectConvexPolygon ocp;
    int depth = 0;
    bool final = false;
  };
  std::vector<R> rs(1);
  rs[0].tris.resize(mesh.triangles.size());
  std::iota(rs[0].tris.begin(), rs[0].tris.end(), 0);
  rs[0].ocp = computeOcp(mesh, rs[0].tris);
  BruteSplit out;
  while (static_cast<int>(rs.size()) < o.maxRegions)
  {
    int pick = -1;
    for (int i = 0; i < static_cast<int>(rs.size()); ++i)
      if (!rs[i].final && (pick < 0 || rs[i].ocp.volume() > rs[pick].ocp.volume()))
        pick = i;
    if (pick < 0)
      break;
    R& r = rs[pick];
    const double parentV = r.ocp.volume();
    double bestV = std::numeric_limits<double>::infinity();
    Eigen::Vector3d bestAxis;
    double bestCut = 0.0;
    for (int k = 0; k < 3 && parentV > 0.0 && r.depth < o.maxDepth; ++k)
    {
      const Eigen::Vector3d axis = r.ocp.R_o.col(k);
      std::vector<double> levels;
      for (int t : r.tris)
        levels.push_back(axis.dot(centroidOf(mesh, t)));
      std::sort(levels.begin(), levels.end());
      levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
      if (levels.size() < 2)
        continue;
      const double lo = levels.front(), hi = levels.back(), step = (hi - lo) / (o.candidates + 1);
      double axisV = std::numeric_limits<double>::infinity(), axisT = NAN;
      for (int pass = 0; pass < 2 && (pass == 0 || std::isfinite(axisT)); ++pass)
      {
        const double from = pass == 0 ? lo : axisT - step;
        const double width = pass == 0 ? hi - lo : 2.0 * step;
        for (int i = 0; i < o.candidates; ++i)
        {
          const double t = from + width * (i + 1) / (o.candidates + 1);
          const auto up = std::lower_bound(levels.begin(), levels.end(), t);
          if (up == levels.begin() || up == levels.end())
            continue;
          const double cut = 0.5 * (*(up - 1) + *up);
          const double v = bruteVolume(mesh, r.tris, axis, cut, o, totalArea);
          if (std::isnan(v))
            continue;
          if (v < axisV - 1e-12 * parentV)
          {
            axisV = v;
            axisT = t;
          }
          if (v < bestV - 1e-12 * parentV)
          {
            bestV = v;
            bestAxis = axis;
            bestCut = cut;
          }
        }
      }
    }
    if (!(bestV <= o.acceptRatio * parentV))
    {
      r.final = true;
      continue;
    }
    R low, high;
    for (int t : r.tris)
      (bestAxis.dot(centroidOf(mesh, t)) < bestCut ? low : high).tris.push_back(t);
    low.ocp = computeOcp(mesh, low.tris);
    high.ocp = computeOcp(mesh, high.tris);
    low.depth = high.depth = r.depth + 1;
    out.offsets.push_back(bestCut);
    rs[pick] = std::move(low);
    rs.insert(rs.begin() + pick + 1, std::move(high));
  }
  for (const R& r : rs)
    out.regions.push_back(r.tris);
  return out;
}

void expectSameSplit(const Mesh& mesh, const char* what)
{
  SCOPED_TRACE(what);
  std::vector<SplitPlane> cuts;
  const auto ocps = splitAutomatically(mesh, SplitOptions(), &cuts);
  const BruteSplit ref = bruteSplit(mesh, SplitOptions());
  ASSERT_EQ(ocps.size(), ref.regions.size());
  ASSERT_EQ(cuts.size(), ref.offsets.size());
  for (std::size_t i = 0; i < cuts.size(); ++i)
    EXPECT_EQ(cuts[i].offset, ref.offsets[i]) << "cut " << i;
  for (std::size_t i = 0; i < ocps.size(); ++i)
  {
    EXPECT_EQ(ocps[i].triangles, ref.regions[i]) << "region " << i;
    // The same triangles in the same order: computeOcp gives the same box to the last bit.
    const ObjectConvexPolygon direct = computeOcp(mesh, ref.regions[i]);
    EXPECT_EQ(ocps[i].e_o, direct.e_o) << "region " << i;
    EXPECT_EQ(ocps[i].p_o, direct.p_o) << "region " << i;
    EXPECT_EQ(ocps[i].R_o, direct.R_o) << "region " << i;
  }
}

Mesh sampleVase()
{
  std::vector<Eigen::Vector2d> rz;
  for (int i = 0; i <= 5; ++i)
    rz.emplace_back(0.06, 0.02 * i);
  for (int i = 0; i <= 11; ++i)
    rz.emplace_back(0.0335, 0.10 + 0.02 * i);
  for (int i = 0; i <= 3; ++i)
    rz.emplace_back(0.05, 0.32 + 0.02 * i);
  return makeRevolution(rz, 48);
}

/// Two boxes side by side along x, the second turned about z, both turned together about a
/// skew axis.
Mesh twoBoxes(Eigen::Isometry3d& whole)
{
  Eigen::Isometry3d a = Eigen::Isometry3d::Identity(), b = Eigen::Isometry3d::Identity();
  a.translation() = Eigen::Vector3d(-0.2, 0.0, 0.0);
  b.translation() = Eigen::Vector3d(0.2, 0.01, 0.0);
  b.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Mesh m = makeBox({ 0.10, 0.06, 0.04 }).transformed(a);
  const Mesh second = makeBox({ 0.08, 0.05, 0.03 }).transformed(b);
  const int base = static_cast<int>(m.vertices.size());
  m.vertices.insert(m.vertices.end(), second.vertices.begin(), second.vertices.end());
  for (const auto& t : second.triangles)
    m.triangles.push_back(t + Eigen::Vector3i::Constant(base));
  whole = Eigen::Isometry3d::Identity();
  whole.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  return m.transformed(whole);
}

} // namespace

TEST(CutSweep, TwoBoxesCutBetweenThemGiveTheirOwnVolumes)
{
  Eigen::Isometry3d whole;
  const Mesh m = twoBoxes(whole);
  std::vector<int> tris(m.triangles.size());
  std::iota(tris.begin(), tris.end(), 0);
  const Eigen::Vector3d axis = whole.linear() * Eigen::Vector3d::UnitX();
  std::vector<double> proj;
  for (int t : tris)
    proj.push_back(axis.dot(centroidOf(m, t)));
  const std::vector<SurfaceMoments> moments = momentsOf(m, Eigen::Vector3d::Zero());
  const CutSweep sweep(m, tris, proj, moments);
  const CutSweep::Verdict v = sweep.evaluate(0.0, 4, 0.0);
  ASSERT_TRUE(v.valid);
  EXPECT_FALSE(v.uncertain);
  // Each half is one closed box: its OCP is that box (by hand: the boxes' own volumes).
  EXPECT_NEAR(v.volume, 0.10 * 0.06 * 0.04 + 0.08 * 0.05 * 0.03, 1e-15);
  // Rules: a half with 12 triangles has fewer than 13; a half below the area limit.
  EXPECT_FALSE(sweep.evaluate(0.0, 13, 0.0).valid);
  // The smaller half's area by hand: the second box's surface.
  const double areaB = 2 * (0.08 * 0.05 + 0.08 * 0.03 + 0.05 * 0.03);
  EXPECT_TRUE(sweep.evaluate(0.0, 4, 0.99 * areaB).valid);
  EXPECT_FALSE(sweep.evaluate(0.0, 4, 1.01 * areaB).valid);
  // A cut beyond every centroid leaves one half empty.
  EXPECT_FALSE(sweep.evaluate(1.0, 1, 0.0).valid);
}

TEST(CutSweep, EveryCandidateCutAgreesWithComputeOcp)
{
  Eigen::Isometry3d whole;
  const std::vector<std::pair<const char*, Mesh>> meshes{ { "vase", sampleVase() },
    { "two boxes", twoBoxes(whole) },
    { "sphere", makeSphere(0.05, 12, 20) } };
  for (const auto& [name, m] : meshes)
  {
    SCOPED_TRACE(name);
    const double totalArea = totalAreaOf(m);
    std::vector<int> tris(m.triangles.size());
    std::iota(tris.begin(), tris.end(), 0);
    const ObjectConvexPolygon whole = computeOcp(m, tris);
    const std::vector<SurfaceMoments> moments = momentsOf(m, whole.p_o);
    int compared = 0;
    for (int k = 0; k < 3; ++k)
    {
      const Eigen::Vector3d axis = whole.R_o.col(k);
      std::vector<double> proj;
      for (int t : tris)
        proj.push_back(axis.dot(centroidOf(m, t)));
      const CutSweep sweep(m, tris, proj, moments);
      std::vector<double> levels = proj;
      std::sort(levels.begin(), levels.end());
      levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
      for (std::size_t i = 1; i < levels.size(); ++i)
      {
        const double cut = 0.5 * (levels[i - 1] + levels[i]);
        const double ref = bruteVolume(m, tris, axis, cut, SplitOptions(), totalArea);
        const CutSweep::Verdict v = sweep.evaluate(cut, 4, 0.02 * totalArea);
        if (v.uncertain)
          continue; // the caller decides these on computeOcp itself
        ASSERT_EQ(v.valid, !std::isnan(ref)) << "axis " << k << " cut " << cut;
        if (v.valid)
        {
          EXPECT_NEAR(v.volume, ref, 1e-10 * whole.volume()) << "axis " << k << " cut " << cut;
          ++compared;
        }
      }
    }
    EXPECT_GT(compared, 10);
  }
}

TEST(CutSweep, SplitEqualsTheBruteForceSplitOnSyntheticMeshes)
{
  Eigen::Isometry3d whole;
  expectSameSplit(sampleVase(), "vase");
  expectSameSplit(twoBoxes(whole), "two boxes");
  expectSameSplit(makeCylinder(0.03, 0.3, 32), "cylinder");
}

TEST(CutSweep, SplitEqualsTheBruteForceSplitOnThePapersObjects)
{
  for (const char* name : { "cellular_phone", "shaver", "vase" })
  {
    const ObjectModel o =
      loadObject(test::resources() + "/objects/" + std::string(name) + ".object.yaml");
    expectSameSplit(o.mesh, name);
  }
}

TEST(CutSweep, SplitEqualsTheBruteForceSplitOnScannedMeshes)
{
  GRASPBOX_REQUIRE_SHARED(shared);
  const std::string dir = shared + "/models/objects/ycb/ycb/";
  for (const char* name : { "banana", "power_drill", "tomato_soup_can", "mug" })
    expectSameSplit(loadObject(dir + std::string(name) + ".urdf").mesh, name);
}
