// OCP: area-weighted PCA box of a region of the surface.
#include "geometry/ObjectConvexPolygon.h"

#include "geometry/PcaAxes.h"
#include "geometry/SurfaceMoments.h"
#include "util/Error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

namespace graspbox
{

namespace
{

void checkTriangles(const Mesh& mesh, const std::vector<int>& triangles)
{
  if (triangles.empty())
    throw GeometryError("OCP: the region has no triangles");
  const int nt = static_cast<int>(mesh.triangles.size());
  const int nv = static_cast<int>(mesh.vertices.size());
  for (int t : triangles)
  {
    if (t < 0 || t >= nt)
      throw InvalidArgument("OCP: triangle index " + std::to_string(t) + " outside the mesh (" +
        std::to_string(nt) + " triangles)");
    const Eigen::Vector3i& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k)
    {
      if (tri[k] < 0 || tri[k] >= nv)
        throw InvalidArgument("OCP: triangle " + std::to_string(t) + " refers to vertex " +
          std::to_string(tri[k]) + " outside the mesh");
      if (!mesh.vertices[tri[k]].allFinite())
        throw GeometryError("OCP: a vertex coordinate is not finite (NaN or infinity)");
    }
  }
}

/// Flips v so that its largest-magnitude component (the first on a tie) is positive.
Eigen::Vector3d canonicalSign(const Eigen::Vector3d& v)
{
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(v[i]) > std::abs(v[k]) + 1e-12)
      k = i;
  return v[k] < 0.0 ? Eigen::Vector3d(-v) : v;
}

void boxInFrame(const Mesh& mesh, const std::vector<int>& vertexIds, const Eigen::Matrix3d& R,
  const Eigen::Vector3d& origin, Eigen::Vector3d& lo, Eigen::Vector3d& hi)
{
  lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  hi = -lo;
  for (int v : vertexIds)
  {
    const Eigen::Vector3d q = R.transpose() * (mesh.vertices[v] - origin);
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
}

} // namespace

void surfaceCovariance(
  const Mesh& mesh, const std::vector<int>& triangles, Eigen::Matrix3d& cov, Eigen::Vector3d& mean)
{
  checkTriangles(mesh, triangles);
  Eigen::Vector3d ref = Eigen::Vector3d::Zero();
  for (int t : triangles)
    ref += mesh.vertices[mesh.triangles[t][0]];
  ref /= static_cast<double>(triangles.size());

  double extent = 0.0;
  SurfaceMoments m;
  for (int t : triangles)
  {
    for (int k = 0; k < 3; ++k)
      extent = std::max(extent, (mesh.vertices[mesh.triangles[t][k]] - ref).norm());
    m += triangleMoments(mesh, t, ref);
  }
  if (!(m.area > 1e-14 * extent * extent) || !(extent > 0.0))
    throw GeometryError("OCP: the region's triangles have zero area");
  const Eigen::Vector3d mu = m.m1 / m.area;
  cov = m.covariance();
  mean = ref + mu;
}

ObjectConvexPolygon computeOcp(const Mesh& mesh, const std::vector<int>& triangles)
{
  Eigen::Matrix3d cov;
  Eigen::Vector3d mean;
  surfaceCovariance(mesh, triangles, cov, mean);

  const Eigen::Matrix3d axes = pcaAxesOf(cov).axes;

  std::vector<char> used(mesh.vertices.size(), 0);
  std::vector<int> vertexIds;
  for (int t : triangles)
    for (int k = 0; k < 3; ++k)
    {
      const int v = mesh.triangles[t][k];
      if (!used[v])
      {
        used[v] = 1;
        vertexIds.push_back(v);
      }
    }

  Eigen::Vector3d lo, hi;
  boxInFrame(mesh, vertexIds, axes, mean, lo, hi);
  const Eigen::Vector3d ext = hi - lo;
  const double tieTol = 1e-9 * ext.maxCoeff();
  std::array<int, 3> order{ { 0, 1, 2 } };
  std::stable_sort(
    order.begin(), order.end(), [&](int i, int j) { return ext[i] > ext[j] + tieTol; });

  ObjectConvexPolygon ocp;
  ocp.R_o.col(0) = canonicalSign(axes.col(order[0]));
  ocp.R_o.col(1) = canonicalSign(axes.col(order[1]));
  ocp.R_o.col(2) = ocp.R_o.col(0).cross(ocp.R_o.col(1)).normalized();
  boxInFrame(mesh, vertexIds, ocp.R_o, mean, lo, hi);
  ocp.e_o = (hi - lo).cwiseMax(0.0);
  ocp.p_o = mean + ocp.R_o * (0.5 * (lo + hi));
  ocp.triangles = triangles;
  return ocp;
}

ObjectConvexPolygon computeOcp(const Mesh& mesh)
{
  std::vector<int> all(mesh.triangles.size());
  std::iota(all.begin(), all.end(), 0);
  return computeOcp(mesh, all);
}

Eigen::Vector3d ObjectConvexPolygon::faceNormal(int f) const
{
  if (f < 0 || f > 5)
    throw InvalidArgument("OCP: face index " + std::to_string(f) + " outside 0..5");
  const double sign = (f % 2 == 0) ? 1.0 : -1.0;
  return sign * R_o.col(f / 2);
}

Eigen::Vector3d ObjectConvexPolygon::faceCenter(int f) const
{
  return p_o + 0.5 * e_o[f / 2] * faceNormal(f);
}

Eigen::Vector2d ObjectConvexPolygon::faceEdges(int f) const
{
  if (f < 0 || f > 5)
    throw InvalidArgument("OCP: face index " + std::to_string(f) + " outside 0..5");
  const int a = f / 2;
  const int i = (a == 0) ? 1 : 0;
  const int j = (a == 2) ? 1 : 2;
  return Eigen::Vector2d(e_o[i], e_o[j]);
}

std::array<Eigen::Vector3d, 8> ObjectConvexPolygon::corners() const
{
  std::array<Eigen::Vector3d, 8> c;
  for (int i = 0; i < 8; ++i)
  {
    const Eigen::Vector3d s((i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5, (i & 4) ? 0.5 : -0.5);
    c[i] = p_o + R_o * s.cwiseProduct(e_o);
  }
  return c;
}

bool ObjectConvexPolygon::contains(const Eigen::Vector3d& x, double tol) const
{
  const Eigen::Vector3d q = R_o.transpose() * (x - p_o);
  return (q.cwiseAbs().array() <= (0.5 * e_o).array() + tol).all();
}

double ObjectConvexPolygon::volume() const
{
  return e_o.prod();
}

Mesh ObjectConvexPolygon::toMesh() const
{
  Mesh m;
  const auto c = corners();
  m.vertices.assign(c.begin(), c.end());
  const int faces[6][4] = { { 1, 3, 7, 5 }, { 0, 4, 6, 2 }, { 2, 6, 7, 3 }, { 0, 1, 5, 4 },
    { 4, 5, 7, 6 }, { 0, 2, 3, 1 } };
  for (const auto& f : faces)
  {
    m.triangles.emplace_back(f[0], f[1], f[2]);
    m.triangles.emplace_back(f[0], f[2], f[3]);
  }
  return m;
}

} // namespace graspbox
