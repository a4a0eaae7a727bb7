// Volumes of the automatic split's candidate cuts by one sorted sweep per region and axis.
#include "geometry/CutSweep.h"

#include "geometry/PcaAxes.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace graspbox
{

namespace
{

constexpr int kGroup = 128;      // joins per group
constexpr int kBlock = 16;       // points per block, at most
constexpr int kPrefixEvery = 64; // triangles between stored prefix sums

/// Gaps (relative to the largest eigenvalue) in this band make pcaAxes depend on rounding: near its
/// 1e-7 rule the rule that applies, just above it eigenvectors conditioned by 1 / gap.
bool axesUncertain(const Eigen::Vector2d& gaps)
{
  for (int i = 0; i < 2; ++i)
    if (gaps[i] >= 1e-8 && gaps[i] <= 1e-5)
      return true;
  return false;
}

/// Is x at least `limit`, and is that sure under rounding of relative size 1e-9?
bool atLeast(double x, double limit, bool& uncertain)
{
  if (std::abs(x - limit) <= 1e-9 * std::max(std::abs(limit), std::abs(x)))
    uncertain = true;
  return x >= limit;
}

} // namespace

RankedPoints::RankedPoints(
  std::vector<Eigen::Vector3d> points, std::vector<int> first, std::vector<int> last)
{
  const int n = static_cast<int>(points.size());
  points_.reserve(n);
  first_.reserve(n);
  last_.reserve(n);
  // Inside a group the order is free: median splits along the longest side make compact blocks.
  std::vector<int> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  auto cluster = [&](auto&& self, int begin, int end) -> void {
    Eigen::AlignedBox3d box;
    for (int i = begin; i < end; ++i)
      box.extend(points[perm[i]]);
    if (end - begin <= kBlock)
    {
      const int row = static_cast<int>(points_.size());
      for (int i = begin; i < end; ++i)
      {
        points_.push_back(points[perm[i]]);
        first_.push_back(first[perm[i]]);
        last_.push_back(last[perm[i]]);
      }
      blocks_.push_back({ row, row + (end - begin), box.center(), 0.5 * box.sizes() });
      return;
    }
    int axis = 0;
    box.sizes().maxCoeff(&axis);
    const int mid = begin + (end - begin) / 2;
    std::nth_element(perm.begin() + begin, perm.begin() + mid, perm.begin() + end,
      [&](int a, int b) { return points[a][axis] < points[b][axis]; });
    self(self, begin, mid);
    self(self, mid, end);
  };
  for (int g0 = 0; g0 < n; g0 += kGroup)
  {
    const int g1 = std::min(n, g0 + kGroup);
    Group g;
    g.firstBlock = static_cast<int>(blocks_.size());
    Eigen::AlignedBox3d box;
    g.minFirst = g.minLast = std::numeric_limits<int>::max();
    g.maxFirst = g.maxLast = std::numeric_limits<int>::min();
    for (int i = g0; i < g1; ++i)
    {
      box.extend(points[i]);
      g.minFirst = std::min(g.minFirst, first[i]);
      g.maxFirst = std::max(g.maxFirst, first[i]);
      g.minLast = std::min(g.minLast, last[i]);
      g.maxLast = std::max(g.maxLast, last[i]);
    }
    g.box = { g0, g1, box.center(), 0.5 * box.sizes() };
    cluster(cluster, g0, g1);
    g.endBlock = static_cast<int>(blocks_.size());
    groups_.push_back(g);
  }
}

void RankedPoints::scan(int begin, int end, const Eigen::Matrix3d& axes, Eigen::Vector3d& lo,
  Eigen::Vector3d& hi) const
{
  const double* a = axes.data(); // column-major: column i is a[3i..3i+2]
  double lo0 = lo[0], lo1 = lo[1], lo2 = lo[2], hi0 = hi[0], hi1 = hi[1], hi2 = hi[2];
  for (int r = begin; r < end; ++r)
  {
    const double x = points_[r].x(), y = points_[r].y(), z = points_[r].z();
    const double q0 = a[0] * x + a[1] * y + a[2] * z;
    const double q1 = a[3] * x + a[4] * y + a[5] * z;
    const double q2 = a[6] * x + a[7] * y + a[8] * z;
    lo0 = std::min(lo0, q0);
    hi0 = std::max(hi0, q0);
    lo1 = std::min(lo1, q1);
    hi1 = std::max(hi1, q1);
    lo2 = std::min(lo2, q2);
    hi2 = std::max(hi2, q2);
  }
  lo = Eigen::Vector3d(lo0, lo1, lo2);
  hi = Eigen::Vector3d(hi0, hi1, hi2);
}

void RankedPoints::scanHeld(int begin, int end, int m, bool lower, const Eigen::Matrix3d& axes,
  Eigen::Vector3d& lo, Eigen::Vector3d& hi) const
{
  const double* a = axes.data();
  for (int r = begin; r < end; ++r)
  {
    if (lower ? first_[r] >= m : last_[r] < m)
      continue;
    const Eigen::Vector3d& p = points_[r];
    const Eigen::Vector3d q(a[0] * p.x() + a[1] * p.y() + a[2] * p.z(),
      a[3] * p.x() + a[4] * p.y() + a[5] * p.z(), a[6] * p.x() + a[7] * p.y() + a[8] * p.z());
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
}

namespace
{

/// A box's interval along each of three axes: out[2i], out[2i + 1] = min, max along axes.col(i).
inline void intervals(const Eigen::Vector3d& c, const Eigen::Vector3d& h, const double* a,
  const double* absA, double* out)
{
  for (int i = 0; i < 3; ++i)
  {
    const double ci = a[3 * i] * c.x() + a[3 * i + 1] * c.y() + a[3 * i + 2] * c.z();
    const double ri = absA[3 * i] * h.x() + absA[3 * i + 1] * h.y() + absA[3 * i + 2] * h.z();
    out[2 * i] = ci - ri;
    out[2 * i + 1] = ci + ri;
  }
}

/// Could a box with these intervals widen [lo, hi]?
inline bool widens(const double* bd, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi)
{
  return bd[0] < lo[0] || bd[1] > hi[0] || bd[2] < lo[1] || bd[3] > hi[1] || bd[4] < lo[2] ||
    bd[5] > hi[2];
}

} // namespace

Eigen::Vector3d RankedPoints::extents(const Eigen::Matrix3d& axes, int m, bool lower) const
{
  const int ng = static_cast<int>(groups_.size());
  const Eigen::Matrix3d absAxes = axes.cwiseAbs();
  const double *a = axes.data(), *absA = absAxes.data();
  // Which groups the half holds wholly or in part; the wholly held ones' intervals, and per
  // extreme (min, max along each axis) the most promising of them.
  bounds_.resize(static_cast<std::size_t>(ng) * 6);
  state_.assign(ng, 0);
  int seed[6] = { -1, -1, -1, -1, -1, -1 };
  for (int g = 0; g < ng; ++g)
  {
    const Group& G = groups_[g];
    const bool all = lower ? G.maxFirst < m : G.minLast >= m;
    const bool none = lower ? G.minFirst >= m : G.maxLast < m;
    state_[g] = all ? 2 : none ? 0 : 1;
    if (!all)
      continue;
    double* bd = &bounds_[6 * g];
    intervals(G.box.centre, G.box.half, a, absA, bd);
    for (int k = 0; k < 6; ++k)
      if (seed[k] < 0 ||
        ((k % 2 == 0) ? bd[k] < bounds_[6 * seed[k] + k] : bd[k] > bounds_[6 * seed[k] + k]))
        seed[k] = g;
  }
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(inf), hi = Eigen::Vector3d::Constant(-inf);
  double bd[6];
  // First, in each seed group, the block that promises most for its extreme; then the partly
  // held groups, point by point; then every block of a held group that could still widen the box.
  for (int k = 0; k < 6; ++k)
  {
    if (seed[k] < 0)
      continue;
    int best = -1;
    double bestValue = 0.0;
    for (int b = groups_[seed[k]].firstBlock; b < groups_[seed[k]].endBlock; ++b)
    {
      intervals(blocks_[b].centre, blocks_[b].half, a, absA, bd);
      if (best < 0 || ((k % 2 == 0) ? bd[k] < bestValue : bd[k] > bestValue))
      {
        best = b;
        bestValue = bd[k];
      }
    }
    scan(blocks_[best].begin, blocks_[best].end, axes, lo, hi);
  }
  for (int g = 0; g < ng; ++g)
    if (state_[g] == 1)
      scanHeld(groups_[g].box.begin, groups_[g].box.end, m, lower, axes, lo, hi);
  for (int g = 0; g < ng; ++g)
  {
    if (state_[g] != 2 || !widens(&bounds_[6 * g], lo, hi))
      continue;
    for (int b = groups_[g].firstBlock; b < groups_[g].endBlock; ++b)
    {
      intervals(blocks_[b].centre, blocks_[b].half, a, absA, bd);
      if (widens(bd, lo, hi))
        scan(blocks_[b].begin, blocks_[b].end, axes, lo, hi);
    }
  }
  if (!(hi[0] >= lo[0]))
    return Eigen::Vector3d::Zero(); // no point in the half
  return (hi - lo).cwiseMax(0.0);
}

CutSweep::CutSweep(const Mesh& mesh, const std::vector<int>& tris, const std::vector<double>& proj,
  const std::vector<SurfaceMoments>& moments, const Eigen::Matrix3d& frame)
  : moments_(moments)
  , frame_(frame)
{
  const int n = static_cast<int>(tris.size());
  // Sorted by projection, ties by position: one total order.
  std::vector<std::pair<double, int>> order(n);
  for (int i = 0; i < n; ++i)
    order[i] = { proj[i], i };
  std::sort(order.begin(), order.end());
  sortedProj_.resize(n);
  sortedTris_.resize(n);
  blockPrefix_.reserve(n / kPrefixEvery + 1);
  blockPrefix_.emplace_back();
  for (int r = 0; r < n; ++r)
  {
    sortedProj_[r] = order[r].first;
    sortedTris_[r] = tris[order[r].second];
    total_ += moments_[sortedTris_[r]];
    if ((r + 1) % kPrefixEvery == 0)
      blockPrefix_.push_back(total_);
  }
  // Each vertex the region uses, in the order of its first triangle, with its last one's rank.
  std::vector<int> lastOf(mesh.vertices.size(), -1);
  for (int r = 0; r < n; ++r)
    for (int k = 0; k < 3; ++k)
      lastOf[mesh.triangles[sortedTris_[r]][k]] = r;
  std::vector<Eigen::Vector3d> pts;
  std::vector<int> first, last;
  Eigen::AlignedBox3d box;
  for (int r = 0; r < n; ++r)
    for (int k = 0; k < 3; ++k)
    {
      const int v = mesh.triangles[sortedTris_[r]][k];
      if (lastOf[v] < 0)
        continue; // taken already
      const Eigen::Vector3d& p = mesh.vertices[v];
      pts.emplace_back(frame.col(0).dot(p), frame.col(1).dot(p), frame.col(2).dot(p));
      box.extend(p);
      first.push_back(r);
      last.push_back(lastOf[v]);
      lastOf[v] = -1;
    }
  extent2_ = pts.empty() ? 0.0 : box.diagonal().squaredNorm();
  points_ = RankedPoints(std::move(pts), std::move(first), std::move(last));
}

SurfaceMoments CutSweep::prefix(int m) const
{
  const int b = m / kPrefixEvery;
  SurfaceMoments s = blockPrefix_[b];
  for (int r = b * kPrefixEvery; r < m; ++r)
    s += moments_[sortedTris_[r]];
  return s;
}

CutSweep::Verdict CutSweep::evaluate(double cut, int minTriangles, double minArea) const
{
  Verdict v;
  const int n = static_cast<int>(sortedProj_.size());
  const int m = static_cast<int>(
    std::lower_bound(sortedProj_.begin(), sortedProj_.end(), cut) - sortedProj_.begin());
  if (m < minTriangles || n - m < minTriangles)
    return v;
  const SurfaceMoments low = prefix(m);
  SurfaceMoments high = total_;
  high -= low;
  bool ok = atLeast(low.area, minArea, v.uncertain);
  ok = atLeast(high.area, minArea, v.uncertain) && ok;
  // computeOcp's zero-area rule compares with the half's own extent, at most the region's.
  const double zeroArea = 1e-14 * extent2_;
  if (!(low.area > zeroArea * (1.0 + 1e-9)) || !(high.area > zeroArea * (1.0 + 1e-9)))
    v.uncertain = true;
  if (!ok)
    return v;
  v.valid = true;
  for (int half = 0; half < 2; ++half)
  {
    const PcaAxes pca = pcaAxesOf((half == 0 ? low : high).covariance());
    if (axesUncertain(pca.gaps))
      v.uncertain = true;
    const Eigen::Matrix3d axes = frame_.transpose() * pca.axes; // in the points' frame
    v.volume += points_.extents(axes, m, half == 0).prod();
  }
  return v;
}

} // namespace graspbox
