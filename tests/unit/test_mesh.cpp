// Mesh operations and mass properties against analytic formulas.
#include "TestSupport.h"
#include "geometry/ConvexHull.h"
#include "geometry/Mesh.h"
#include "util/Error.h"
#include "util/Random.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>

using namespace graspbox;
using graspbox::test::isApprox;

namespace
{

constexpr double kPi = 3.14159265358979323846;

/// Signed volume by a second route: tetrahedra from the origin, no abs, no reference shift.
double signedVolume(const Mesh& m)
{
  double v = 0.0;
  for (const auto& t : m.triangles)
    v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6.0;
  return v;
}

/// Every triangle's normal points away from `inside` (valid for convex meshes).
bool outwardFrom(const Mesh& m, const Eigen::Vector3d& inside)
{
  for (const auto& t : m.triangles)
  {
    const Eigen::Vector3d a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.dot((a + b + c) / 3.0 - inside) <= 0.0)
      return false;
  }
  return true;
}

/// Exact volume and area of a surface of revolution built from a regular n-gon cross-section:
/// each band between two profile samples is a frustum of a regular n-gonal pyramid
/// (V = h/3 (A1 + A2 + sqrt(A1 A2)), A = n/2 r^2 sin(2 pi / n)) with n planar trapezoid sides.
struct PolyRevolution
{
  double volume = 0.0, area = 0.0;
};
PolyRevolution polygonalRevolution(const std::vector<Eigen::Vector2d>& rz, int n, bool caps)
{
  PolyRevolution out;
  auto polyArea = [n](double r) { return 0.5 * n * r * r * std::sin(2.0 * kPi / n); };
  for (std::size_t i = 0; i + 1 < rz.size(); ++i)
  {
    const double r1 = rz[i][0], r2 = rz[i + 1][0], h = rz[i + 1][1] - rz[i][1];
    const double A1 = polyArea(r1), A2 = polyArea(r2);
    out.volume += h / 3.0 * (A1 + A2 + std::sqrt(A1 * A2));
    const double s1 = 2.0 * r1 * std::sin(kPi / n), s2 = 2.0 * r2 * std::sin(kPi / n);
    const double slant = std::hypot(h, (r1 - r2) * std::cos(kPi / n));
    out.area += n * 0.5 * (s1 + s2) * slant;
  }
  if (caps)
    out.area += polyArea(rz.front()[0]) + polyArea(rz.back()[0]);
  return out;
}

PolyRevolution polygonalSphere(double R, int rings, int n)
{
  std::vector<Eigen::Vector2d> rz;
  for (int k = rings; k >= 0; --k) // from the south pole up
  {
    const double th = kPi * k / rings;
    rz.emplace_back(R * std::sin(th), R * std::cos(th));
  }
  rz.front()[0] = 0.0;
  rz.back()[0] = 0.0;
  return polygonalRevolution(rz, n, false);
}

} // namespace

TEST(Mesh, BoxAreaVolumeAndClosed)
{
  const Mesh box = makeBox({ 0.1, 0.2, 0.3 });
  EXPECT_EQ(box.triangleCount(), 12u);
  EXPECT_TRUE(isClosed(box));
  const MassProperties mp = computeMassProperties(box);
  EXPECT_NEAR(mp.volume, 0.1 * 0.2 * 0.3, 1e-15);
  EXPECT_NEAR(mp.area, 2 * (0.1 * 0.2 + 0.2 * 0.3 + 0.1 * 0.3), 1e-15);
  EXPECT_NEAR(surfaceArea(box), mp.area, 1e-15);
  EXPECT_TRUE(mp.closed);
  EXPECT_TRUE(isApprox(mp.centerOfMass, Eigen::Vector3d::Zero(), 1e-15));
  EXPECT_NEAR(signedVolume(box), 0.006, 1e-15); // outward wound
  EXPECT_TRUE(outwardFrom(box, Eigen::Vector3d::Zero()));
  const Eigen::AlignedBox3d b = box.bounds();
  EXPECT_TRUE(isApprox(b.min(), Eigen::Vector3d(-0.05, -0.1, -0.15)));
  EXPECT_TRUE(isApprox(b.max(), Eigen::Vector3d(0.05, 0.1, 0.15)));
}

TEST(Mesh, CentreOfMassOfTransformedBox)
{
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(1.5, -2.0, 0.25);
  const Mesh box = makeBox({ 0.4, 0.1, 0.2 }).transformed(T);
  const MassProperties mp = computeMassProperties(box);
  EXPECT_TRUE(isApprox(mp.centerOfMass, T.translation(), 1e-12));
  EXPECT_TRUE(isApprox(mp.surfaceCentroid, T.translation(), 1e-12));
  EXPECT_NEAR(mp.volume, 0.4 * 0.1 * 0.2, 1e-14);
}

TEST(Mesh, CentreOfMassOfTwoBoxesIsVolumeWeighted)
{
  Mesh a = makeBox({ 1, 1, 1 });
  Mesh b = makeBox({ 2, 2, 2 }); // 8x the volume
  b.transform(Eigen::Isometry3d(Eigen::Translation3d(3, 0, 0)));
  a.append(b);
  EXPECT_EQ(a.vertices.size(), 16u);
  EXPECT_EQ(a.triangleCount(), 24u);
  EXPECT_TRUE(isClosed(a));
  const MassProperties mp = computeMassProperties(a);
  EXPECT_NEAR(mp.volume, 9.0, 1e-12);
  // (1 * 0 + 8 * 3) / 9 along x
  EXPECT_TRUE(isApprox(mp.centerOfMass, Eigen::Vector3d(24.0 / 9.0, 0, 0), 1e-12));
  // surface: areas 6 and 24
  EXPECT_TRUE(isApprox(mp.surfaceCentroid, Eigen::Vector3d(24.0 * 3 / 30.0, 0, 0), 1e-12));
}

TEST(Mesh, CylinderMatchesPrismAndApproachesCircle)
{
  const double r = 0.05, L = 0.2;
  const int n = 32;
  const Mesh cyl = makeCylinder(r, L, n);
  EXPECT_TRUE(isClosed(cyl));
  const MassProperties mp = computeMassProperties(cyl);
  // Exact: a regular 32-gon prism.
  const double polyA = 0.5 * n * r * r * std::sin(2 * kPi / n);
  const double side = 2 * r * std::sin(kPi / n);
  EXPECT_NEAR(mp.volume, polyA * L, 1e-15);
  EXPECT_NEAR(mp.area, 2 * polyA + n * side * L, 1e-14);
  EXPECT_TRUE(isApprox(mp.centerOfMass, Eigen::Vector3d::Zero(), 1e-14));
  // Versus the smooth cylinder: the n-gon/circle area ratio is sin(2pi/n)/(2pi/n), the
  // perimeter ratio sin(pi/n)/(pi/n); the relative error is below 1 minus those.
  const double volErr = 1.0 - std::sin(2 * kPi / n) / (2 * kPi / n);
  EXPECT_LT(mp.volume, kPi * r * r * L);
  EXPECT_LE(std::abs(mp.volume - kPi * r * r * L) / (kPi * r * r * L), volErr + 1e-12);
  EXPECT_LT(volErr, 0.007); // 32 segments: under 0.7 %
  const double smoothArea = 2 * kPi * r * r + 2 * kPi * r * L;
  EXPECT_LT(mp.area, smoothArea);
  EXPECT_LT((smoothArea - mp.area) / smoothArea, volErr + 1e-12);
  EXPECT_TRUE(outwardFrom(cyl, Eigen::Vector3d::Zero()));
}

TEST(Mesh, SphereMatchesPolyhedronAndConvergesQuadratically)
{
  const double R = 0.1;
  const double smoothV = 4.0 / 3.0 * kPi * R * R * R, smoothA = 4 * kPi * R * R;
  double prevErr = 0.0;
  for (int level = 0; level < 3; ++level)
  {
    const int rings = 8 << level, segments = 16 << level;
    const Mesh s = makeSphere(R, rings, segments);
    EXPECT_TRUE(isClosed(s));
    EXPECT_TRUE(outwardFrom(s, Eigen::Vector3d::Zero()));
    const MassProperties mp = computeMassProperties(s);
    const PolyRevolution exact = polygonalSphere(R, rings, segments);
    EXPECT_NEAR(mp.volume, exact.volume, 1e-14);
    EXPECT_NEAR(mp.area, exact.area, 1e-13);
    EXPECT_TRUE(isApprox(mp.centerOfMass, Eigen::Vector3d::Zero(), 1e-14));
    // Inscribed: smaller than the ball, and the error falls ~4x per refinement.
    EXPECT_LT(mp.volume, smoothV);
    EXPECT_LT(mp.area, smoothA);
    const double err = (smoothV - mp.volume) / smoothV;
    if (level > 0)
    {
      EXPECT_GT(prevErr / err, 3.5);
      EXPECT_LT(prevErr / err, 4.5);
    }
    prevErr = err;
  }
  // Default tessellation (16 x 32): volume within 2 %.
  const MassProperties mp = computeMassProperties(makeSphere(R));
  EXPECT_LT((smoothV - mp.volume) / smoothV, 0.02);
}

TEST(Mesh, RevolutionWithStepsMatchesFrusta)
{
  // A vase-like profile with horizontal steps (two samples at the same z).
  const std::vector<Eigen::Vector2d> rz = { { 0.06, 0.0 }, { 0.06, 0.10 }, { 0.0335, 0.10 },
    { 0.0335, 0.32 }, { 0.05, 0.32 }, { 0.05, 0.38 } };
  const Mesh vase = makeRevolution(rz, 48);
  EXPECT_TRUE(isClosed(vase));
  const MassProperties mp = computeMassProperties(vase);
  const PolyRevolution exact = polygonalRevolution(rz, 48, true);
  EXPECT_NEAR(mp.volume, exact.volume, 1e-15);
  EXPECT_NEAR(mp.area, exact.area, 1e-14);
  // Centre of mass by hand: three 48-gon prisms.
  const double k = 0.5 * 48 * std::sin(2 * kPi / 48);
  const double v1 = k * 0.06 * 0.06 * 0.10, v2 = k * 0.0335 * 0.0335 * 0.22,
               v3 = k * 0.05 * 0.05 * 0.06;
  const double zc = (v1 * 0.05 + v2 * 0.21 + v3 * 0.35) / (v1 + v2 + v3);
  EXPECT_TRUE(isApprox(mp.centerOfMass, Eigen::Vector3d(0, 0, zc), 1e-14));
}

TEST(Mesh, InwardWoundMeshStillHasPositiveVolume)
{
  Mesh box = makeBox({ 0.3, 0.2, 0.1 });
  box.transform(Eigen::Isometry3d(Eigen::Translation3d(0.5, 0.5, 0.5)));
  for (auto& t : box.triangles)
    std::swap(t[1], t[2]);
  EXPECT_LT(signedVolume(box), 0.0);
  const MassProperties mp = computeMassProperties(box);
  EXPECT_NEAR(mp.volume, 0.006, 1e-15);
  EXPECT_TRUE(isApprox(mp.centerOfMass, Eigen::Vector3d(0.5, 0.5, 0.5), 1e-14));
}

TEST(Mesh, ScalingScalesVolumeAndKeepsOutwardWinding)
{
  Mesh box = makeBox({ 1, 1, 1 });
  box.scale({ 2, 3, 0.5 });
  EXPECT_NEAR(signedVolume(box), 3.0, 1e-14);
  EXPECT_TRUE(outwardFrom(box, Eigen::Vector3d::Zero()));
  // A reflection: the determinant is negative, the winding must be flipped back.
  Mesh mirrored = makeBox({ 1, 1, 1 });
  mirrored.transform(Eigen::Isometry3d(Eigen::Translation3d(1, 0, 0)));
  mirrored.scale({ -2, 1, 1 });
  EXPECT_NEAR(signedVolume(mirrored), 2.0, 1e-14);
  EXPECT_TRUE(outwardFrom(mirrored, Eigen::Vector3d(-2, 0, 0)));
  EXPECT_TRUE(
    isApprox(computeMassProperties(mirrored).centerOfMass, Eigen::Vector3d(-2, 0, 0), 1e-14));
  // Two reflections are a rotation: no flip.
  Mesh twice = makeBox({ 1, 1, 1 });
  twice.scale({ -1, -1, 1 });
  EXPECT_NEAR(signedVolume(twice), 1.0, 1e-14);
}

TEST(Mesh, OpenMeshIsNotClosed)
{
  Mesh box = makeBox({ 1, 1, 1 });
  box.triangles.pop_back();
  EXPECT_FALSE(isClosed(box));
  EXPECT_FALSE(computeMassProperties(box).closed);
  EXPECT_FALSE(isClosed(Mesh{}));
  // Three triangles on one edge: not a closed 2-manifold either.
  Mesh fan;
  fan.vertices = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 0, -1, 1 } };
  fan.triangles = { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } };
  EXPECT_FALSE(isClosed(fan));
}

TEST(Mesh, ConvexMeshesAreTheClosedOutwardOnesWithNoVertexOutsideAFace)
{
  EXPECT_TRUE(isConvex(makeBox({ 0.02, 0.03, 0.05 })));
  EXPECT_TRUE(isConvex(makeSphere(0.01)));
  EXPECT_TRUE(isConvex(makeCylinder(0.01, 0.04)));
  // An hourglass: its waist's ring lies inside the planes of the wider rings' faces.
  EXPECT_FALSE(isConvex(makeRevolution({ { 0.03, 0.0 }, { 0.01, 0.02 }, { 0.03, 0.04 } })));
  // A box with one corner pushed in by 1 mm: that corner's neighbours lie outside the plane of
  // the dented triangles.
  Mesh dented = makeBox({ 0.1, 0.1, 0.1 });
  dented.vertices[0] *= 0.98;
  EXPECT_FALSE(isConvex(dented));
  // Outward by as little as the tolerance allows (1e-6 x the diagonal, 0.17 um): still convex.
  Mesh bulged = makeBox({ 0.1, 0.1, 0.1 });
  bulged.vertices[0] *= 1.0 + 1e-7;
  EXPECT_TRUE(isConvex(bulged));
  // Wound inward: every vertex is outside every face.
  Mesh inward = makeBox({ 0.1, 0.1, 0.1 });
  for (auto& t : inward.triangles)
    std::swap(t[1], t[2]);
  EXPECT_FALSE(isConvex(inward));
  Mesh open = makeBox({ 0.1, 0.1, 0.1 });
  open.triangles.pop_back();
  EXPECT_FALSE(isConvex(open));
  EXPECT_FALSE(isConvex(Mesh{}));
  // Two boxes apart: each one's vertices lie outside the other's faces.
  Mesh two = makeBox({ 0.1, 0.1, 0.1 });
  Mesh other = makeBox({ 0.1, 0.1, 0.1 });
  for (auto& v : other.vertices)
    v.x() += 0.5;
  const int offset = static_cast<int>(two.vertices.size());
  two.vertices.insert(two.vertices.end(), other.vertices.begin(), other.vertices.end());
  for (Eigen::Vector3i t : other.triangles)
    two.triangles.push_back(t + Eigen::Vector3i::Constant(offset));
  EXPECT_FALSE(isConvex(two));
  // Beyond the work bound (triangles x vertices) the answer is "not convex", untested.
  const Mesh ball = makeSphere(0.01);
  const double work = static_cast<double>(ball.triangles.size() * ball.vertices.size());
  EXPECT_TRUE(isConvex(ball, 1e-6, work));
  EXPECT_FALSE(isConvex(ball, 1e-6, work - 1));
}

TEST(Mesh, AffineDimension)
{
  Mesh m;
  EXPECT_EQ(affineDimension(m), -1);
  m.vertices = { { 1, 1, 1 }, { 1, 1, 1 } };
  EXPECT_EQ(affineDimension(m), 0);
  m.vertices = { { 0, 0, 0 }, { 1, 1, 1 }, { 2, 2, 2 }, { -3, -3, -3 } };
  EXPECT_EQ(affineDimension(m), 1);
  m.vertices.push_back({ 0, 0, 1 });
  EXPECT_EQ(affineDimension(m), 2);
  m.vertices.push_back({ 1, 0, 0 });
  EXPECT_EQ(affineDimension(m), 3);
  // Tolerance is relative: a micro-scale tetrahedron is still a solid.
  EXPECT_EQ(affineDimension(makeBox({ 1e-5, 1e-5, 1e-5 })), 3);
  EXPECT_EQ(affineDimension(makeBox({ 1, 1, 1e-12 })), 2);
}

TEST(Mesh, DegenerateMeshesThrow)
{
  EXPECT_THROW(computeMassProperties(Mesh{}), GeometryError);

  Mesh flat;
  flat.vertices = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } };
  flat.triangles = { { 0, 1, 2 }, { 0, 2, 3 }, { 0, 2, 1 }, { 0, 3, 2 } };
  try
  {
    computeMassProperties(flat);
    FAIL() << "a flat mesh must throw";
  }
  catch (const GeometryError& e)
  {
    EXPECT_NE(std::string(e.what()).find("coplanar"), std::string::npos) << e.what();
  }

  Mesh line;
  line.vertices = { { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 } };
  line.triangles = { { 0, 1, 2 } };
  try
  {
    requireSolid(line, "handle");
    FAIL() << "a collinear mesh must throw";
  }
  catch (const GeometryError& e)
  {
    const std::string w = e.what();
    EXPECT_NE(w.find("collinear"), std::string::npos) << w;
    EXPECT_NE(w.find("handle"), std::string::npos) << w;
  }

  Mesh nan = makeBox({ 1, 1, 1 });
  nan.vertices[3].y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(nan.allFinite());
  EXPECT_THROW(computeMassProperties(nan), GeometryError);

  Mesh inf = makeBox({ 1, 1, 1 });
  inf.vertices[0].x() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(requireSolid(inf), GeometryError);

  Mesh badIndex = makeBox({ 1, 1, 1 });
  badIndex.triangles[0][1] = 8;
  EXPECT_THROW(computeMassProperties(badIndex), GeometryError);
  EXPECT_NO_THROW(surfaceArea(badIndex));

  // Non-coplanar vertices but a surface that encloses nothing (a sheet covered twice).
  Mesh sheet;
  sheet.vertices = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  sheet.triangles = { { 0, 1, 2 }, { 0, 2, 1 } };
  EXPECT_THROW(computeMassProperties(sheet), GeometryError);

  EXPECT_THROW(Mesh{}.bounds(), GeometryError);
  EXPECT_DOUBLE_EQ(surfaceArea(Mesh{}), 0.0);
}

TEST(Mesh, PrimitivesRejectBadArguments)
{
  EXPECT_THROW(makeBox({ 1, 0, 1 }), InvalidArgument);
  EXPECT_THROW(makeCylinder(-1, 1), InvalidArgument);
  EXPECT_THROW(makeCylinder(1, 1, 2), InvalidArgument);
  EXPECT_THROW(makeSphere(1, 1, 8), InvalidArgument);
  EXPECT_THROW(makeRevolution({ { 1, 0 } }), InvalidArgument);
  EXPECT_THROW(makeRevolution({ { 1, 1 }, { 1, 0 } }), InvalidArgument);
  EXPECT_THROW(makeRevolution({ { 0, 0 }, { 1, 1 } }), InvalidArgument);
  EXPECT_THROW(makeRevolution({ { 1, 0 }, { 2, 0 } }), InvalidArgument);
}

TEST(Mesh, RotationKeepsVolumeAndArea)
{
  const Mesh s = makeSphere(0.07, 10, 20);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() =
    Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -1, 0.2).normalized()).toRotationMatrix();
  T.translation() << 0.3, 0.1, -0.2;
  const MassProperties a = computeMassProperties(s), b = computeMassProperties(s.transformed(T));
  EXPECT_NEAR(a.volume, b.volume, 1e-15);
  EXPECT_NEAR(a.area, b.area, 1e-15);
  EXPECT_TRUE(isApprox(b.centerOfMass, T * a.centerOfMass, 1e-14));
}

TEST(ConvexHull, CubeCornersWithInteriorPoints)
{
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 8; ++i)
    pts.emplace_back(i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5);
  Random rng(7);
  for (int i = 0; i < 200; ++i)
    pts.push_back(rng.uniformInBox(Eigen::Vector3d::Constant(0.49)));
  pts.push_back({ 0.5, 0.0, 0.0 }); // on a face: not a vertex of the hull
  const Mesh hull = convexHull(pts);
  EXPECT_EQ(hull.triangleCount(), 12u);
  EXPECT_EQ(hull.vertices.size(), 8u);
  EXPECT_TRUE(isClosed(hull));
  EXPECT_NEAR(signedVolume(hull), 1.0, 1e-12); // outward wound
  EXPECT_TRUE(outwardFrom(hull, Eigen::Vector3d::Zero()));
  EXPECT_NEAR(computeMassProperties(hull).area, 6.0, 1e-12);
}

TEST(ConvexHull, SpherePointsGiveTheInscribedPolyhedron)
{
  const double R = 0.08;
  const Mesh sphere = makeSphere(R, 12, 24);
  const Mesh hull = convexHull(sphere.vertices);
  EXPECT_TRUE(isClosed(hull));
  EXPECT_EQ(hull.vertices.size(), sphere.vertices.size());
  const double v = signedVolume(hull);
  // The UV sphere is convex, so its hull is the same solid: the frusta formula is exact.
  EXPECT_NEAR(v, polygonalSphere(R, 12, 24).volume, 1e-13);
  const double ball = 4.0 / 3.0 * kPi * R * R * R;
  EXPECT_LT(v, ball);
  EXPECT_GT(v, 0.97 * ball);
}

TEST(ConvexHull, DegenerateInputThrowsWithoutAborting)
{
  EXPECT_THROW(convexHull({}), GeometryError);
  EXPECT_THROW(convexHull({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }), GeometryError);
  std::vector<Eigen::Vector3d> flat;
  for (int i = 0; i < 10; ++i)
    flat.emplace_back(std::cos(i), std::sin(i), 0.25);
  try
  {
    convexHull(flat);
    FAIL() << "coplanar points must throw";
  }
  catch (const GeometryError& e)
  {
    EXPECT_NE(std::string(e.what()).find("coplanar"), std::string::npos) << e.what();
  }
  std::vector<Eigen::Vector3d> line = { { 0, 0, 0 }, { 1, 1, 1 }, { 2, 2, 2 }, { 3, 3, 3 },
    { 4, 4, 4 } };
  EXPECT_THROW(convexHull(line), GeometryError);
  std::vector<Eigen::Vector3d> nan = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  nan[2].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(convexHull(nan), GeometryError);
  // Duplicates of a tetrahedron's corners are fine.
  std::vector<Eigen::Vector3d> dup = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
    { 0, 0, 0 }, { 1, 0, 0 } };
  const Mesh tet = convexHull(dup);
  EXPECT_EQ(tet.triangleCount(), 4u);
  EXPECT_NEAR(signedVolume(tet), 1.0 / 6.0, 1e-15);
}
