// Splitting a surface into OCP regions: by given planes, or by recursive minimum-volume cuts.
#include "geometry/ObjectSplitter.h"

#include "geometry/CutSweep.h"
#include "util/Error.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <string>

namespace graspbox
{

namespace
{

struct Obb
{
  Eigen::Vector3d c;
  Eigen::Matrix3d R;
  Eigen::Vector3d h; // half extents
};

/// Separating-axis test: true when the interiors overlap by more than eps on every axis.
bool obbOverlap(const Obb& A, const Obb& B, double eps)
{
  std::vector<Eigen::Vector3d> axes;
  for (int i = 0; i < 3; ++i)
  {
    axes.push_back(A.R.col(i));
    axes.push_back(B.R.col(i));
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
    {
      const Eigen::Vector3d x = A.R.col(i).cross(B.R.col(j));
      if (x.norm() > 1e-9)
        axes.push_back(x.normalized());
    }
  const Eigen::Vector3d d = B.c - A.c;
  for (const auto& L : axes)
  {
    double rA = 0.0, rB = 0.0;
    for (int i = 0; i < 3; ++i)
    {
      rA += A.h[i] * std::abs(L.dot(A.R.col(i)));
      rB += B.h[i] * std::abs(L.dot(B.R.col(i)));
    }
    if (rA + rB - std::abs(L.dot(d)) <= eps)
      return false;
  }
  return true;
}

double meshDiagonalOf(const Mesh& mesh)
{
  return mesh.bounds().diagonal().norm();
}

void requireUsableMesh(const Mesh& mesh, const char* who)
{
  if (mesh.triangles.empty() || mesh.vertices.empty())
    throw GeometryError(std::string(who) + ": the mesh is empty");
  if (!mesh.allFinite())
    throw GeometryError(std::string(who) + ": a vertex coordinate is not finite (NaN or infinity)");
}

struct TriangleData
{
  std::vector<Eigen::Vector3d> centroid;
  std::vector<Eigen::Vector3d> normal; // unnormalised, length = 2 x area
  std::vector<double> area;
  std::vector<SurfaceMoments> moments; // about the centre of the mesh's bounds (CutSweep)
};

TriangleData triangleData(const Mesh& mesh)
{
  TriangleData d;
  const std::size_t n = mesh.triangles.size();
  d.centroid.resize(n);
  d.normal.resize(n);
  d.area.resize(n);
  const int nv = static_cast<int>(mesh.vertices.size());
  for (std::size_t i = 0; i < n; ++i)
  {
    const Eigen::Vector3i& t = mesh.triangles[i];
    for (int k = 0; k < 3; ++k)
      if (t[k] < 0 || t[k] >= nv)
        throw InvalidArgument(
          "split: triangle " + std::to_string(i) + " refers to a vertex outside the mesh");
    const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]],
                          &c = mesh.vertices[t[2]];
    d.centroid[i] = (a + b + c) / 3.0;
    d.normal[i] = (b - a).cross(c - a);
    d.area[i] = 0.5 * d.normal[i].norm();
  }
  return d;
}

void addMoments(const Mesh& mesh, TriangleData& d)
{
  const Eigen::Vector3d ref = mesh.bounds().center();
  d.moments.resize(mesh.triangles.size());
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    d.moments[i] = triangleMoments(mesh, static_cast<int>(i), ref);
}

struct Region
{
  std::vector<int> tris;
  ObjectConvexPolygon ocp;
  int depth = 0;
  bool final = false;
};

struct Cut
{
  bool found = false;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0.0;
  double volume = std::numeric_limits<double>::infinity();
  std::vector<int> low, high;
  ObjectConvexPolygon lowOcp, highOcp;
};

/// The search's state over all candidate cuts of one region: each distinct cut's fast verdict
/// (CutSweep) and, where a decision needed it, its exact OCPs (Cut); the best so far overall and
/// along the current axis. Decisions are those of evaluating every cut exactly (computeOcp of
/// both halves): a comparison the fast volumes decide by less than `margin` (far above their
/// rounding) or an uncertain verdict is taken on the exact OCPs instead.
struct CutTrials
{
  struct Entry
  {
    int axis = 0;     // OCP axis of the region
    double position = 0.0; // of the cut along it
    CutSweep::Verdict fast;
    bool exact = false;
    Cut exactCut; // valid once exact: exactCut.found says whether the cut passes the split's rules
  };
  std::vector<Entry> entries;
  std::map<std::pair<int, double>, int> index; // (axis, cut position) -> entry
  int best = -1;                               // entry of the best cut overall
  int axisBest = -1;                           // entry of the best cut along the current axis
  double axisBestT = std::numeric_limits<double>::quiet_NaN();

  bool valid(int e) const
  {
    return entries[e].exact ? entries[e].exactCut.found : entries[e].fast.valid;
  }
  double volume(int e) const
  {
    if (!valid(e))
      return std::numeric_limits<double>::infinity();
    return entries[e].exact ? entries[e].exactCut.volume : entries[e].fast.volume;
  }
};

class AutoSplitter
{
public:
  AutoSplitter(const Mesh& mesh, const SplitOptions& o)
    : mesh_(mesh)
    , opt_(o)
    , data_(triangleData(mesh))
  {
    totalArea_ = std::accumulate(data_.area.begin(), data_.area.end(), 0.0);
    addMoments(mesh, data_);
  }

  /// The best of the candidate cuts along the region's three OCP axes (docs/geometry.md), or no
  /// cut when the best does not pass acceptRatio.
  Cut bestCut(const Region& r) const
  {
    const double parentV = r.ocp.volume();
    if (!(parentV > 0.0))
      return Cut();
    CutTrials trials;
    for (int k = 0; k < 3; ++k)
      searchAxis(r, k, trials);
    if (trials.best < 0)
      return Cut();
    makeExact(r, trials, trials.best);
    Cut& best = trials.entries[trials.best].exactCut;
    if (best.found && best.volume <= opt_.acceptRatio * parentV)
      return std::move(best);
    return Cut();
  }

private:
  /// Along axis k: `candidates` positions evenly over the centroids' range, then as many around
  /// the best of them; each snapped midway between two centroid levels.
  void searchAxis(const Region& r, int k, CutTrials& trials) const
  {
    const Eigen::Vector3d axis = r.ocp.R_o.col(k);
    std::vector<double> proj;
    proj.reserve(r.tris.size());
    for (int t : r.tris)
      proj.push_back(axis.dot(data_.centroid[t]));
    const CutSweep sweep(mesh_, r.tris, proj, data_.moments, r.ocp.R_o);
    std::vector<double> sorted = sweep.sortedProjections();
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    if (sorted.size() < 2)
      return;
    const double lo = sorted.front(), hi = sorted.back();
    const int K = opt_.candidates;
    const double step = (hi - lo) / (K + 1);
    trials.axisBest = -1;
    trials.axisBestT = std::numeric_limits<double>::quiet_NaN();
    for (int pass = 0; pass < 2; ++pass)
    {
      double from = lo, width = hi - lo;
      if (pass == 1)
      {
        if (!std::isfinite(trials.axisBestT))
          break;
        from = trials.axisBestT - step;
        width = 2.0 * step;
      }
      for (int i = 0; i < K; ++i)
      {
        const double t = from + width * (i + 1) / (K + 1);
        const auto up = std::lower_bound(sorted.begin(), sorted.end(), t);
        if (up == sorted.begin() || up == sorted.end())
          continue;
        const double cut = 0.5 * (*(up - 1) + *up); // midway between two centroid levels
        const int e = trial(r, sweep, k, cut, trials);
        if (!trials.valid(e))
          continue;
        if (improves(r, trials, e, trials.axisBest))
        {
          trials.axisBest = e;
          trials.axisBestT = t;
        }
        if (improves(r, trials, e, trials.best))
          trials.best = e;
      }
    }
  }

  /// The entry of the cut at `cut` along axis k, evaluated by the sweep when new (exactly when the
  /// sweep is unsure of it).
  int trial(const Region& r, const CutSweep& sweep, int k, double cut, CutTrials& trials) const
  {
    const auto key = std::make_pair(k, cut);
    const auto it = trials.index.find(key);
    if (it != trials.index.end())
      return it->second;
    CutTrials::Entry entry;
    entry.axis = k;
    entry.position = cut;
    entry.fast = sweep.evaluate(cut, opt_.minTriangles, opt_.minAreaFraction * totalArea_);
    trials.entries.push_back(std::move(entry));
    const int e = static_cast<int>(trials.entries.size()) - 1;
    trials.index.emplace(key, e);
    if (trials.entries[e].fast.uncertain)
      makeExact(r, trials, e);
    return e;
  }

  /// Entry e's volume below the holder's by more than 1e-12 of the region's (no holder: any valid
  /// cut), decided on exact OCPs when the fast volumes are within the margin of the threshold.
  bool improves(const Region& r, CutTrials& trials, int e, int holder) const
  {
    if (holder < 0)
      return trials.valid(e);
    const double parentV = r.ocp.volume();
    const double tol = 1e-12 * parentV, margin = 1e-8 * parentV;
    const bool bothExact = trials.entries[e].exact && trials.entries[holder].exact;
    if (!bothExact && std::abs(trials.volume(e) - (trials.volume(holder) - tol)) <= margin)
    {
      makeExact(r, trials, e);
      makeExact(r, trials, holder);
    }
    return trials.volume(e) < trials.volume(holder) - tol;
  }

  void makeExact(const Region& r, CutTrials& trials, int e) const
  {
    CutTrials::Entry& entry = trials.entries[e];
    if (entry.exact)
      return;
    entry.exact = true;
    const Eigen::Vector3d axis = r.ocp.R_o.col(entry.axis);
    std::vector<double> proj;
    proj.reserve(r.tris.size());
    for (int t : r.tris)
      proj.push_back(axis.dot(data_.centroid[t]));
    if (!evaluate(r, proj, axis, entry.position, entry.exactCut))
      entry.exactCut.found = false;
  }

  /// The cut's two halves and their OCPs (computeOcp); false when a half breaks the split's rules.
  bool evaluate(const Region& r, const std::vector<double>& proj, const Eigen::Vector3d& axis,
    double cut, Cut& c) const
  {
    c.low.clear();
    c.high.clear();
    double aLow = 0.0, aHigh = 0.0;
    for (std::size_t i = 0; i < r.tris.size(); ++i)
    {
      const int t = r.tris[i];
      if (proj[i] < cut)
      {
        c.low.push_back(t);
        aLow += data_.area[t];
      }
      else
      {
        c.high.push_back(t);
        aHigh += data_.area[t];
      }
    }
    const double minArea = opt_.minAreaFraction * totalArea_;
    if (static_cast<int>(c.low.size()) < opt_.minTriangles ||
      static_cast<int>(c.high.size()) < opt_.minTriangles || aLow < minArea || aHigh < minArea)
      return false;
    try
    {
      c.lowOcp = computeOcp(mesh_, c.low);
      c.highOcp = computeOcp(mesh_, c.high);
    }
    catch (const GeometryError&)
    {
      return false; // a half with zero area cannot be a region
    }
    c.found = true;
    c.normal = axis;
    c.offset = cut;
    c.volume = c.lowOcp.volume() + c.highOcp.volume();
    return true;
  }

  const Mesh& mesh_;
  SplitOptions opt_;
  TriangleData data_;
  double totalArea_ = 0.0;
};

} // namespace

void markTouchingFaces(std::vector<ObjectConvexPolygon>& ocps, double meshDiagonal)
{
  const double depth = 1e-3 * meshDiagonal;
  const double eps = 1e-9 * meshDiagonal;
  for (auto& a : ocps)
  {
    for (int f = 0; f < 6; ++f)
    {
      const int k = f / 2;
      Obb slab;
      slab.R = a.R_o;
      slab.c = a.faceCenter(f) + 0.5 * depth * a.faceNormal(f);
      slab.h = 0.5 * 0.95 * a.e_o;
      slab.h[k] = 0.5 * depth;
      bool touches = false;
      for (const auto& b : ocps)
      {
        if (&b == &a)
          continue;
        const Obb box{ b.p_o, b.R_o, 0.5 * b.e_o };
        if (obbOverlap(slab, box, eps))
        {
          touches = true;
          break;
        }
      }
      a.faceTouchesOther[f] = touches;
    }
  }
}

std::vector<ObjectConvexPolygon> splitByPlanes(
  const Mesh& mesh, const std::vector<SplitPlane>& planes)
{
  requireUsableMesh(mesh, "splitByPlanes");
  if (planes.size() > 63)
    throw InvalidArgument("splitByPlanes: at most 63 planes");
  std::vector<SplitPlane> unit;
  for (std::size_t k = 0; k < planes.size(); ++k)
  {
    const double n = planes[k].normal.norm();
    if (!std::isfinite(n) || !(n > 0.0) || !std::isfinite(planes[k].offset))
      throw InvalidArgument("splitByPlanes: plane " + std::to_string(k) +
        " needs a finite, non-zero normal and a finite offset");
    unit.push_back({ planes[k].normal / n, planes[k].offset / n });
  }
  const double diag = meshDiagonalOf(mesh);
  // A triangle lying in the plane (within float precision of files stored as 32-bit floats)
  // goes to the side its normal points away from.
  const double tol = 1e-6 * diag;
  const TriangleData d = triangleData(mesh);
  std::map<std::uint64_t, std::vector<int>> cells;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
  {
    std::uint64_t code = 0;
    for (std::size_t k = 0; k < unit.size(); ++k)
    {
      const double s = unit[k].normal.dot(d.centroid[i]) - unit[k].offset;
      bool positive = s > 0.0;
      if (std::abs(s) <= tol)
        positive = !(d.normal[i].dot(unit[k].normal) > 0.0);
      if (positive)
        code |= (std::uint64_t{ 1 } << k);
    }
    cells[code].push_back(static_cast<int>(i));
  }
  std::vector<ObjectConvexPolygon> out;
  for (const auto& [code, tris] : cells)
  {
    out.push_back(computeOcp(mesh, tris));
    out.back().region = static_cast<int>(out.size()) - 1;
  }
  markTouchingFaces(out, diag);
  return out;
}

std::vector<ObjectConvexPolygon> splitAutomatically(
  const Mesh& mesh, const SplitOptions& options, std::vector<SplitPlane>* cuts)
{
  requireUsableMesh(mesh, "splitAutomatically");
  if (!(options.acceptRatio > 0.0 && options.acceptRatio <= 1.0) || options.maxRegions < 1 ||
    options.maxDepth < 0 || options.candidates < 1 || options.minTriangles < 1 ||
    !(options.minAreaFraction >= 0.0 && options.minAreaFraction < 0.5))
    throw InvalidArgument("splitAutomatically: options out of range (acceptRatio in (0, 1], "
                          "maxRegions >= 1, maxDepth >= 0, candidates >= 1, minTriangles >= 1, "
                          "minAreaFraction in [0, 0.5))");
  if (cuts)
    cuts->clear();
  AutoSplitter splitter(mesh, options);
  std::vector<Region> regions(1);
  regions[0].tris.resize(mesh.triangles.size());
  std::iota(regions[0].tris.begin(), regions[0].tris.end(), 0);
  regions[0].ocp = computeOcp(mesh, regions[0].tris);

  while (static_cast<int>(regions.size()) < options.maxRegions)
  {
    int pick = -1;
    for (int i = 0; i < static_cast<int>(regions.size()); ++i)
      if (!regions[i].final && (pick < 0 || regions[i].ocp.volume() > regions[pick].ocp.volume()))
        pick = i;
    if (pick < 0)
      break;
    Region& r = regions[pick];
    if (r.depth >= options.maxDepth)
    {
      r.final = true;
      continue;
    }
    Cut c = splitter.bestCut(r);
    if (!c.found)
    {
      r.final = true;
      continue;
    }
    if (cuts)
      cuts->push_back({ c.normal, c.offset });
    Region low, high;
    low.tris = std::move(c.low);
    low.ocp = std::move(c.lowOcp);
    low.depth = r.depth + 1;
    high.tris = std::move(c.high);
    high.ocp = std::move(c.highOcp);
    high.depth = r.depth + 1;
    regions[pick] = std::move(low);
    regions.insert(regions.begin() + pick + 1, std::move(high));
  }

  std::vector<ObjectConvexPolygon> out;
  for (auto& r : regions)
  {
    out.push_back(std::move(r.ocp));
    out.back().region = static_cast<int>(out.size()) - 1;
  }
  markTouchingFaces(out, meshDiagonalOf(mesh));
  return out;
}

} // namespace graspbox
