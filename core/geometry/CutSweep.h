#pragma once
// The two halves' OCP volumes of many parallel cuts of one region, by one sweep along the cut
// axis (the automatic split's candidate cuts, docs/geometry.md "Splitting").
#include "geometry/Mesh.h"
#include "geometry/SurfaceMoments.h"

#include <Eigen/Core>

#include <vector>

namespace graspbox
{

/// A region's vertices for the sweep's box queries: each vertex with the first and the last rank
/// of its triangles in the sorted order, so that the lower half of the cut at rank m holds the
/// vertices whose first rank is below m and the upper half those whose last rank is at least m.
/// Kept so that a half's box along any three axes costs far less than a pass over its vertices:
/// in groups of consecutive first ranks (a vertex's two ranks are close, its triangles being
/// neighbours, so a cut leaves only the groups around it partly in a half), each group clustered
/// into small blocks, groups and blocks with their bounding boxes; a query scans only the blocks
/// whose box (and whose group's box) reaches beyond the extremes found so far (exact: a skipped
/// block cannot hold an extreme), and the partly included groups point by point.
class RankedPoints
{
public:
  RankedPoints() = default;
  /// `points` by ascending `first`; last[i] >= first[i].
  RankedPoints(std::vector<Eigen::Vector3d> points, std::vector<int> first, std::vector<int> last);
  /// The extents (max - min) along the columns of `axes` of the lower (first rank < m) or upper
  /// (last rank >= m) half's points.
  Eigen::Vector3d extents(const Eigen::Matrix3d& axes, int m, bool lower) const;

private:
  struct Block
  {
    int begin, end; // rows
    Eigen::Vector3d centre, half;
  };
  struct Group
  {
    Block box;          // its rows and their bounding box
    int firstBlock = 0, endBlock = 0; // its blocks
    int minFirst, maxFirst, minLast, maxLast;
  };
  void scan(int begin, int end, const Eigen::Matrix3d& axes, Eigen::Vector3d& lo,
    Eigen::Vector3d& hi) const;
  /// scan over the rows the half holds.
  void scanHeld(int begin, int end, int m, bool lower, const Eigen::Matrix3d& axes,
    Eigen::Vector3d& lo, Eigen::Vector3d& hi) const;

  std::vector<Eigen::Vector3d> points_; // group by group, clustered inside each group
  std::vector<int> first_, last_;       // ranks of each row
  std::vector<Block> blocks_;
  std::vector<Group> groups_;
  mutable std::vector<double> bounds_; // scratch: per group, its interval along each axis
  mutable std::vector<char> state_;    // scratch: per group, 0 out, 1 partly in, 2 wholly in
};

/// Cuts of a region (a list of triangles) by planes axis . x = cut, the triangles split by their
/// centroid's projection `proj` (the lower half: proj < cut), as the automatic split makes them.
/// Built once per region and axis: the triangles are sorted by projection; prefix sums of their
/// surface moments (every 64 triangles, the rest added on demand) give each half's covariance,
/// hence its PCA axes (pcaAxesOf); each half's box comes from the region's vertices (in `frame`)
/// as RankedPoints. A cut then costs a fraction of one pass over the region's vertices instead of
/// two OCPs of the region's triangles. Per-call state: evaluate uses scratch space, so one sweep
/// serves one thread.
/// The volumes equal computeOcp's up to rounding; `uncertain` marks a cut whose verdict rounding
/// could change (a half's eigenvalue gaps near the 1e-7 rule of pcaAxes, an area at its limit), for
/// which the caller computes the OCPs themselves.
class CutSweep
{
public:
  /// `tris`: the region's triangles; `proj[i]`: the projection of tris[i]'s centroid on the axis;
  /// `moments[t]`: triangle t's own moments (triangleMoments, about one point for all);
  /// `frame`: a rotation whose axes follow the region's shape (its OCP's R_o), in which the
  /// vertices' blocks are boxed tightly (any rotation gives the same volumes).
  CutSweep(const Mesh& mesh, const std::vector<int>& tris, const std::vector<double>& proj,
    const std::vector<SurfaceMoments>& moments,
    const Eigen::Matrix3d& frame = Eigen::Matrix3d::Identity());

  struct Verdict
  {
    bool valid = false;     ///< both halves have minTriangles and minArea
    bool uncertain = false; ///< rounding could change `valid` or a half's PCA axes
    double volume = 0.0;    ///< sum of the two halves' OCP box volumes, m^3
  };
  /// The cut at `cut`: halves with fewer than minTriangles triangles or less than minArea (m^2)
  /// are not valid; a half whose area is at most 1e-14 x its extent squared neither (computeOcp's
  /// zero-area rule).
  Verdict evaluate(double cut, int minTriangles, double minArea) const;
  /// The projections, ascending.
  const std::vector<double>& sortedProjections() const
  {
    return sortedProj_;
  }

private:
  /// The moments of the first m triangles in sorted order.
  SurfaceMoments prefix(int m) const;

  const std::vector<SurfaceMoments>& moments_;
  Eigen::Matrix3d frame_;
  std::vector<int> sortedTris_;             // mesh triangle of each rank
  std::vector<double> sortedProj_;          // ascending
  std::vector<SurfaceMoments> blockPrefix_; // [b]: the first 64 b triangles
  SurfaceMoments total_;
  RankedPoints points_;
  double extent2_ = 0.0; // squared diagonal of the region's bounds
};

} // namespace graspbox
