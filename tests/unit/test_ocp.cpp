// OCP (paper Sec. III-A): area-weighted PCA boxes.
#include "TestSupport.h"
#include "geometry/Mesh.h"
#include "geometry/ObjectConvexPolygon.h"
#include "util/Error.h"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <numeric>

using namespace graspbox;
using graspbox::test::isApprox;

namespace
{

constexpr double kPi = 3.14159265358979323846;

/// Splits triangle t at an interior point p = wa a + wb b + wc c into three, keeping the winding.
/// Returns the index of the piece (a, b, p).
int splitTriangle(Mesh& m, int t, double wa, double wb)
{
  const Eigen::Vector3i tri = m.triangles[t];
  const Eigen::Vector3d p =
    wa * m.vertices[tri[0]] + wb * m.vertices[tri[1]] + (1.0 - wa - wb) * m.vertices[tri[2]];
  const int ip = static_cast<int>(m.vertices.size());
  m.vertices.push_back(p);
  m.triangles[t] = Eigen::Vector3i(tri[0], tri[1], ip);
  m.triangles.emplace_back(tri[1], tri[2], ip);
  m.triangles.emplace_back(tri[2], tri[0], ip);
  return t;
}

/// Piles many vertices into one corner of every triangle: the surface is unchanged, the vertex
/// distribution is not.
Mesh unevenlyRetessellated(Mesh m, int depth)
{
  const int n = static_cast<int>(m.triangles.size());
  for (int t = 0; t < n; t += 3) // every third triangle only: deliberately lopsided
  {
    int piece = t;
    for (int k = 0; k < depth; ++k)
      piece = splitTriangle(m, piece, 0.7, 0.2);
  }
  return m;
}

/// Principal axis (largest eigenvalue) of the unweighted covariance of the distinct vertices.
Eigen::Vector3d vertexPrincipalAxis(const Mesh& m)
{
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& v : m.vertices)
    mean += v;
  mean /= static_cast<double>(m.vertices.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& v : m.vertices)
    cov += (v - mean) * (v - mean).transpose();
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvectors().col(2);
}

std::vector<int> allTriangles(const Mesh& m)
{
  std::vector<int> t(m.triangles.size());
  std::iota(t.begin(), t.end(), 0);
  return t;
}

void expectSignRule(const ObjectConvexPolygon& o)
{
  for (int c = 0; c < 2; ++c)
  {
    Eigen::Index k;
    o.R_o.col(c).cwiseAbs().maxCoeff(&k);
    EXPECT_GT(o.R_o(k, c), 0.0) << "column " << c << "\n" << o.R_o;
  }
  EXPECT_NEAR(o.R_o.determinant(), 1.0, 1e-12);
  EXPECT_TRUE(isApprox(o.R_o.transpose() * o.R_o, Eigen::Matrix3d::Identity(), 1e-12));
  EXPECT_GE(o.e_o[0], o.e_o[1]);
  EXPECT_GE(o.e_o[1], o.e_o[2]);
}

} // namespace

TEST(Ocp, AxisAlignedBoxGivesItsOwnSizeAndSortedAxes)
{
  Mesh box = makeBox({ 0.1, 0.3, 0.2 });
  box.transform(Eigen::Isometry3d(Eigen::Translation3d(0.5, -0.25, 1.0)));
  const ObjectConvexPolygon o = computeOcp(box);
  EXPECT_TRUE(isApprox(o.e_o, Eigen::Vector3d(0.3, 0.2, 0.1), 1e-12));
  EXPECT_TRUE(isApprox(o.p_o, Eigen::Vector3d(0.5, -0.25, 1.0), 1e-12));
  Eigen::Matrix3d expected;
  expected.col(0) = Eigen::Vector3d::UnitY(); // longest edge 0.3
  expected.col(1) = Eigen::Vector3d::UnitZ(); // 0.2
  expected.col(2) = Eigen::Vector3d::UnitX(); // y x z = x
  EXPECT_TRUE(isApprox(o.R_o, expected, 1e-12));
  EXPECT_EQ(o.triangles.size(), 12u);
  EXPECT_EQ(o.region, -1);
  expectSignRule(o);
}

TEST(Ocp, AreaWeightedCovarianceOfBoxSurfaceMatchesHandComputation)
{
  const double a = 0.3, b = 0.2, c = 0.1;
  const Mesh box = makeBox({ a, b, c });
  Eigen::Matrix3d cov;
  Eigen::Vector3d mean;
  surfaceCovariance(box, allTriangles(box), cov, mean);
  // var_x: the two x faces (area bc each) sit at x^2 = a^2/4; the other four faces spread x
  // uniformly over [-a/2, a/2] (a^2/12). Likewise for y and z.
  const double total = 2 * (a * b + b * c + c * a);
  auto var = [&](double s, double faceArea, double otherArea)
  { return (2 * faceArea * s * s / 4 + 2 * otherArea * s * s / 12) / total; };
  EXPECT_NEAR(cov(0, 0), var(a, b * c, a * b + a * c), 1e-15);
  EXPECT_NEAR(cov(1, 1), var(b, a * c, a * b + b * c), 1e-15);
  EXPECT_NEAR(cov(2, 2), var(c, a * b, a * c + b * c), 1e-15);
  EXPECT_NEAR(cov(0, 1), 0.0, 1e-15);
  EXPECT_NEAR(cov(0, 2), 0.0, 1e-15);
  EXPECT_NEAR(cov(1, 2), 0.0, 1e-15);
  EXPECT_TRUE(isApprox(mean, Eigen::Vector3d::Zero(), 1e-15));
}

TEST(Ocp, RotatedBoxGivesSameEdgesAndRotatedAxes)
{
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  T.translation() << 0.2, 0.4, -0.1;
  const Mesh box = makeBox({ 0.3, 0.2, 0.1 }).transformed(T);
  const ObjectConvexPolygon o = computeOcp(box);
  EXPECT_TRUE(isApprox(o.e_o, Eigen::Vector3d(0.3, 0.2, 0.1), 1e-12));
  EXPECT_TRUE(isApprox(o.p_o, T.translation(), 1e-12));
  // Up to sign, column k of R_o is the rotated k-th box axis.
  EXPECT_TRUE(
    isApprox((o.R_o.transpose() * T.linear()).cwiseAbs(), Eigen::Matrix3d::Identity(), 1e-9));
  expectSignRule(o);
  // The same box rotated by a further half turn about one of its axes gives the same OCP (signs
  // are fixed by the rule, not by the input).
  Eigen::Isometry3d T2 = T;
  T2.linear() = T.linear() * Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const ObjectConvexPolygon o2 = computeOcp(makeBox({ 0.3, 0.2, 0.1 }).transformed(T2));
  EXPECT_TRUE(isApprox(o2.R_o, o.R_o, 1e-9));
}

TEST(Ocp, UnevenRetessellationKeepsAreaWeightedBoxButTurnsVertexPca)
{
  const Mesh box = makeBox({ 0.3, 0.2, 0.1 });
  const Mesh fine = unevenlyRetessellated(box, 12);
  ASSERT_GT(fine.vertices.size(), 50u);
  ASSERT_TRUE(isClosed(fine));
  ASSERT_NEAR(surfaceArea(fine), surfaceArea(box), 1e-14);
  const ObjectConvexPolygon a = computeOcp(box), b = computeOcp(fine);
  EXPECT_TRUE(isApprox(b.R_o, a.R_o, 1e-9));
  EXPECT_TRUE(isApprox(b.e_o, a.e_o, 1e-12));
  EXPECT_TRUE(isApprox(b.p_o, a.p_o, 1e-12));
  // The unweighted vertex covariance is pulled towards the piled-up vertices.
  const Eigen::Vector3d u0 = vertexPrincipalAxis(box), u1 = vertexPrincipalAxis(fine);
  EXPECT_NEAR(std::abs(u0.x()), 1.0, 1e-12); // the 8 corners alone do give x
  const double turned = std::acos(std::min(1.0, std::abs(u0.dot(u1))));
  EXPECT_GT(turned, 5.0 * kPi / 180.0) << "vertex PCA axis turned by " << turned << " rad";
}

TEST(Ocp, CylinderRetessellationKeepsAxes)
{
  const double r = 0.0335, L = 0.22;
  Mesh cyl = makeCylinder(r, L, 48);
  cyl.transform(Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.21)));
  const ObjectConvexPolygon a = computeOcp(cyl);
  // One long axis; the cross-section is isotropic so its axes come from the mesh frame.
  Eigen::Matrix3d expected;
  expected << 0, 1, 0, 0, 0, 1, 1, 0, 0; // columns z, x, y
  EXPECT_TRUE(isApprox(a.R_o, expected, 1e-9));
  EXPECT_TRUE(
    isApprox(a.e_o, Eigen::Vector3d(L, 2 * r, 2 * r), 1e-12)); // 48 = 4 x 12: vertices on the axes
  EXPECT_TRUE(isApprox(a.p_o, Eigen::Vector3d(0, 0, 0.21), 1e-12));
  const ObjectConvexPolygon b = computeOcp(unevenlyRetessellated(cyl, 8));
  EXPECT_TRUE(isApprox(b.R_o, a.R_o, 1e-9));
  EXPECT_TRUE(isApprox(b.e_o, a.e_o, 1e-12));
}

TEST(Ocp, CubeUsesMeshFrame)
{
  const ObjectConvexPolygon o = computeOcp(makeBox({ 0.1, 0.1, 0.1 }));
  EXPECT_TRUE(isApprox(o.R_o, Eigen::Matrix3d::Identity(), 1e-12));
  EXPECT_TRUE(isApprox(o.e_o, Eigen::Vector3d::Constant(0.1), 1e-12));
}

TEST(Ocp, FlatRegionHasZeroThickness)
{
  const Mesh box = makeBox({ 0.3, 0.2, 0.1 });
  // The two triangles of the +z face (makeBox's face order +x, -x, +y, -y, +z, -z).
  const ObjectConvexPolygon o = computeOcp(box, { 8, 9 });
  EXPECT_TRUE(isApprox(o.e_o, Eigen::Vector3d(0.3, 0.2, 0.0), 1e-12));
  EXPECT_TRUE(isApprox(o.p_o, Eigen::Vector3d(0, 0, 0.05), 1e-12));
  EXPECT_DOUBLE_EQ(o.volume(), 0.0);
  EXPECT_NEAR(std::abs(o.R_o.col(2).z()), 1.0, 1e-12);
}

TEST(Ocp, FaceHelpers)
{
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(0, 1, 1).normalized()).toRotationMatrix();
  T.translation() << 1, 2, 3;
  const ObjectConvexPolygon o = computeOcp(makeBox({ 0.4, 0.2, 0.1 }).transformed(T));
  EXPECT_NEAR(o.volume(), 0.4 * 0.2 * 0.1, 1e-14);
  for (int f = 0; f < 6; ++f)
  {
    const Eigen::Vector3d n = o.faceNormal(f);
    EXPECT_TRUE(isApprox(n, (f % 2 ? -1.0 : 1.0) * o.R_o.col(f / 2), 0.0));
    EXPECT_NEAR((o.faceCenter(f) - o.p_o).dot(n), 0.5 * o.e_o[f / 2], 1e-14);
    EXPECT_TRUE(o.contains(o.faceCenter(f), 1e-12));
    EXPECT_FALSE(o.contains(o.faceCenter(f) + 1e-3 * n, 1e-4));
  }
  EXPECT_TRUE(isApprox(o.faceEdges(0), Eigen::Vector2d(0.2, 0.1), 1e-12));
  EXPECT_TRUE(isApprox(o.faceEdges(3), Eigen::Vector2d(0.4, 0.1), 1e-12));
  EXPECT_TRUE(isApprox(o.faceEdges(5), Eigen::Vector2d(0.4, 0.2), 1e-12));
  // Corners are the transformed box's vertices (same index order as makeBox, up to the axes'
  // signs).
  const auto c = o.corners();
  const Mesh box = makeBox({ 0.4, 0.2, 0.1 }).transformed(T);
  for (const auto& corner : c)
  {
    double nearest = 1e9;
    for (const auto& v : box.vertices)
      nearest = std::min(nearest, (v - corner).norm());
    EXPECT_LT(nearest, 1e-12);
    EXPECT_TRUE(o.contains(corner, 1e-12));
  }
  EXPECT_NEAR((c[7] - c[0]).norm(), std::sqrt(0.16 + 0.04 + 0.01), 1e-12);
  const MassProperties mp = computeMassProperties(o.toMesh());
  EXPECT_TRUE(mp.closed);
  EXPECT_NEAR(mp.volume, o.volume(), 1e-14);
  EXPECT_THROW(o.faceNormal(6), InvalidArgument);
}

TEST(Ocp, DegenerateRegionsThrow)
{
  const Mesh box = makeBox({ 1, 1, 1 });
  EXPECT_THROW(computeOcp(box, {}), GeometryError);
  EXPECT_THROW(computeOcp(Mesh{}), GeometryError);
  EXPECT_THROW(computeOcp(box, { 12 }), InvalidArgument);
  EXPECT_THROW(computeOcp(box, { -1 }), InvalidArgument);
  Mesh line;
  line.vertices = { { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 } };
  line.triangles = { { 0, 1, 2 }, { 0, 2, 1 } };
  EXPECT_THROW(computeOcp(line), GeometryError);
  Mesh nan = box;
  nan.vertices[0].z() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(computeOcp(nan), GeometryError);
}
