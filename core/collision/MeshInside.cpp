#include "collision/MeshInside.h"

#include <algorithm>
#include <cmath>

namespace graspbox
{

const Eigen::Vector3d& insideRayDirection()
{
  static const Eigen::Vector3d dir = Eigen::Vector3d(0.5477, 0.3163, 0.7746).normalized();
  return dir;
}

int rayCrosses(const Mesh& m, std::size_t t, const Eigen::Vector3d& p)
{
  const Eigen::Vector3d& dir = insideRayDirection();
  const Eigen::Vector3i& f = m.triangles[t];
  const Eigen::Vector3d& a = m.vertices[f[0]];
  const Eigen::Vector3d e1 = m.vertices[f[1]] - a, e2 = m.vertices[f[2]] - a;
  const Eigen::Vector3d h = dir.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) < 1e-14)
    return 0;
  const double inv = 1.0 / det;
  const Eigen::Vector3d s = p - a;
  const double u = s.dot(h) * inv;
  if (u < 0.0 || u > 1.0)
    return 0;
  const Eigen::Vector3d qv = s.cross(e1);
  const double v = dir.dot(qv) * inv;
  if (v < 0.0 || u + v > 1.0)
    return 0;
  return e2.dot(qv) * inv > 0.0 ? 1 : 0;
}

bool insideMesh(const Mesh& m, const Eigen::Vector3d& p)
{
  int hits = 0;
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    hits += rayCrosses(m, t, p);
  return hits % 2 == 1;
}

MeshInsideGrid::MeshInsideGrid(const Mesh& mesh)
{
  const Eigen::Vector3d& dir = insideRayDirection();
  u_ = dir.cross(Eigen::Vector3d::UnitX()).normalized();
  v_ = dir.cross(u_);
  const std::size_t n = mesh.triangles.size();
  // Each triangle's shadow box, widened by far more than the rounding of the crossing test, so
  // that a triangle the test could count is never left out of a cell.
  std::vector<Eigen::Vector4d> boxes(n); // min u, min v, max u, max v
  double lo[2] = { INFINITY, INFINITY }, hi[2] = { -INFINITY, -INFINITY };
  for (std::size_t t = 0; t < n; ++t)
  {
    Eigen::Vector4d b(INFINITY, INFINITY, -INFINITY, -INFINITY);
    for (int k = 0; k < 3; ++k)
    {
      const Eigen::Vector3d& x = mesh.vertices[mesh.triangles[t][k]];
      const double pu = x.dot(u_), pv = x.dot(v_);
      b = Eigen::Vector4d(
        std::min(b[0], pu), std::min(b[1], pv), std::max(b[2], pu), std::max(b[3], pv));
    }
    boxes[t] = b;
    lo[0] = std::min(lo[0], b[0]);
    lo[1] = std::min(lo[1], b[1]);
    hi[0] = std::max(hi[0], b[2]);
    hi[1] = std::max(hi[1], b[3]);
  }
  if (n == 0)
    return;
  const double pad = 1e-9 *
    (1.0 + std::max(hi[0] - lo[0], hi[1] - lo[1]) +
      std::max({ std::abs(lo[0]), std::abs(lo[1]), std::abs(hi[0]), std::abs(hi[1]) }));
  cells_ = std::clamp(static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n)))), 1, 128);
  minU_ = lo[0] - pad;
  minV_ = lo[1] - pad;
  cellU_ = std::max((hi[0] - lo[0] + 2 * pad) / cells_, 1e-300);
  cellV_ = std::max((hi[1] - lo[1] + 2 * pad) / cells_, 1e-300);
  auto range = [&](double a, double b, double min, double size)
  {
    const int i0 = std::clamp(static_cast<int>(std::floor((a - min) / size)), 0, cells_ - 1);
    const int i1 = std::clamp(static_cast<int>(std::floor((b - min) / size)), 0, cells_ - 1);
    return std::pair<int, int>(i0, i1);
  };
  // Two passes (count, then fill) into one array: cell c's triangles are
  // tris_[start_[c] .. start_[c + 1]), ascending.
  std::vector<std::uint32_t> count(static_cast<std::size_t>(cells_) * cells_ + 1, 0);
  for (int pass = 0; pass < 2; ++pass)
  {
    for (std::size_t t = 0; t < n; ++t)
    {
      const auto [u0, u1] = range(boxes[t][0] - pad, boxes[t][2] + pad, minU_, cellU_);
      const auto [v0, v1] = range(boxes[t][1] - pad, boxes[t][3] + pad, minV_, cellV_);
      for (int i = u0; i <= u1; ++i)
        for (int j = v0; j <= v1; ++j)
        {
          const std::size_t c = static_cast<std::size_t>(i) * cells_ + j;
          if (pass == 0)
            ++count[c + 1];
          else
            tris_[start_[c] + count[c]++] = static_cast<std::uint32_t>(t);
        }
    }
    if (pass == 0)
    {
      start_ = count;
      for (std::size_t c = 1; c < start_.size(); ++c)
        start_[c] += start_[c - 1];
      tris_.resize(start_.back());
      std::fill(count.begin(), count.end(), 0);
    }
  }
}

bool MeshInsideGrid::cell(const Eigen::Vector3d& p, std::size_t& index) const
{
  if (start_.empty())
    return false;
  const double pu = (p.dot(u_) - minU_) / cellU_, pv = (p.dot(v_) - minV_) / cellV_;
  // Outside every shadow: the ray crosses nothing.
  if (!(pu >= 0.0 && pv >= 0.0 && pu < cells_ && pv < cells_))
    return false;
  index = static_cast<std::size_t>(pu) * cells_ + static_cast<std::size_t>(pv);
  return true;
}

std::vector<std::uint32_t> MeshInsideGrid::candidates(const Eigen::Vector3d& p) const
{
  std::size_t c = 0;
  if (!cell(p, c))
    return {};
  return { tris_.begin() + start_[c], tris_.begin() + start_[c + 1] };
}

bool MeshInsideGrid::inside(const Mesh& mesh, const Eigen::Vector3d& p) const
{
  std::size_t c = 0;
  if (!cell(p, c))
    return false;
  int hits = 0;
  for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k)
    hits += rayCrosses(mesh, tris_[k], p);
  return hits % 2 == 1;
}

} // namespace graspbox
