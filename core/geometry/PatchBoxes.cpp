#include "geometry/PatchBoxes.h"

#include "util/Error.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <limits>

namespace graspbox
{

namespace
{

using Centroids = std::vector<Eigen::Vector3d>;

/// The patch's box: principal axes of its triangles' vertices, extents over them.
PatchBox boxOf(const Mesh& mesh, std::vector<int> tris, double minHalfExtent)
{
  std::vector<int> verts;
  for (int t : tris)
    for (int k = 0; k < 3; ++k)
      verts.push_back(mesh.triangles[t][k]);
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int v : verts)
    mean += mesh.vertices[v];
  mean /= static_cast<double>(verts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int v : verts)
  {
    const Eigen::Vector3d d = mesh.vertices[v] - mean;
    cov += d * d.transpose();
  }
  Eigen::Matrix3d axes = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvectors();
  if (axes.determinant() < 0.0)
    axes.col(0) = -axes.col(0);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (int v : verts)
  {
    const Eigen::Vector3d p = axes.transpose() * (mesh.vertices[v] - mean);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  PatchBox box;
  box.pose.linear() = axes;
  box.pose.translation() = mean + axes * (0.5 * (lo + hi));
  box.halfExtents = (0.5 * (hi - lo)).cwiseMax(minHalfExtent);
  box.triangles = std::move(tris);
  return box;
}

/// Splits tris[begin, end) at the median centroid along the longest side of their bounds.
void split(const Mesh& mesh, const Centroids& c, std::vector<int>& tris, std::size_t begin,
  std::size_t end, const PatchLimits& limits, std::vector<PatchBox>& out)
{
  if (end - begin <= static_cast<std::size_t>(limits.maxTriangles))
  {
    out.push_back(boxOf(
      mesh, std::vector<int>(tris.begin() + begin, tris.begin() + end), limits.minHalfExtent));
    return;
  }
  Eigen::AlignedBox3d bounds;
  for (std::size_t i = begin; i < end; ++i)
    bounds.extend(c[tris[i]]);
  int axis = 0;
  bounds.sizes().maxCoeff(&axis);
  const std::size_t mid = begin + (end - begin) / 2;
  // Ties broken by index, so that the split does not depend on the library's nth_element.
  std::nth_element(tris.begin() + begin, tris.begin() + mid, tris.begin() + end,
    [&](int a, int b) { return c[a][axis] < c[b][axis] || (c[a][axis] == c[b][axis] && a < b); });
  split(mesh, c, tris, begin, mid, limits, out);
  split(mesh, c, tris, mid, end, limits, out);
}

} // namespace

std::vector<PatchBox> patchBoxes(const Mesh& mesh, const PatchLimits& limits)
{
  if (limits.maxTriangles < 1)
    throw InvalidArgument("patchBoxes: maxTriangles must be at least 1");
  if (!(limits.minHalfExtent >= 0.0))
    throw InvalidArgument("patchBoxes: minHalfExtent must be non-negative");
  std::vector<PatchBox> out;
  if (mesh.triangles.empty())
    return out;
  Centroids c(mesh.triangles.size());
  std::vector<int> tris(mesh.triangles.size());
  for (std::size_t t = 0; t < tris.size(); ++t)
  {
    const Eigen::Vector3i& f = mesh.triangles[t];
    c[t] = (mesh.vertices[f[0]] + mesh.vertices[f[1]] + mesh.vertices[f[2]]) / 3.0;
    tris[t] = static_cast<int>(t);
  }
  split(mesh, c, tris, 0, tris.size(), limits, out);
  return out;
}

} // namespace graspbox
