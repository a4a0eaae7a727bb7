#include "geometry/RestingPose.h"

#include "geometry/ConvexHull.h"
#include "util/Error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace graspbox
{
namespace
{

/// The outward normals of the hull's planar faces: its triangles grouped by plane (qhull
/// triangulates coplanar facets), each normal area-weighted over its group. The planes themselves
/// are found again from the vertices (supportPolygon).
std::vector<Eigen::Vector3d> faceNormals(const Mesh& hull, const RestPoseOptions& o)
{
  struct Group
  {
    Eigen::Vector3d first, weighted;
    double offset;
  };
  std::vector<Group> groups;
  const double cosTol = std::cos(o.angleTolerance);
  for (const Eigen::Vector3i& t : hull.triangles)
  {
    const Eigen::Vector3d& a = hull.vertices[t[0]];
    const Eigen::Vector3d c = (hull.vertices[t[1]] - a).cross(hull.vertices[t[2]] - a);
    if (!(c.norm() > 0.0))
      continue;
    const Eigen::Vector3d n = c.normalized();
    const double d = n.dot(a);
    auto it = std::find_if(groups.begin(), groups.end(), [&](const Group& g)
      { return g.first.dot(n) >= cosTol && std::abs(g.offset - d) <= o.planeTolerance; });
    if (it == groups.end())
      groups.push_back(Group{ n, 0.5 * c, d });
    else
      it->weighted += 0.5 * c;
  }
  std::vector<Eigen::Vector3d> normals;
  for (const Group& g : groups)
    normals.push_back(g.weighted.normalized());
  return normals;
}

/// Andrew's monotone chain: the convex hull of 2-D points, counter-clockwise, no repeated point.
std::vector<Eigen::Vector2d> hull2d(std::vector<Eigen::Vector2d> pts)
{
  std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b)
    { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (pts.size() < 3)
    return pts;
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b)
  { return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x(); };
  std::vector<Eigen::Vector2d> h(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i)
  {
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0)
      --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;)
  {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i]) <= 0)
      --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
  return h;
}

/// The support polygon of the hull resting on its side with outward normal n: the convex hull of
/// the hull vertices within `tolerance` of the supporting plane, in plane coordinates (u, v),
/// counter-clockwise in those coordinates.
struct SupportPolygon
{
  double offset = 0.0; ///< max over the hull of n . x
  Eigen::Vector3d u, v;
  std::vector<Eigen::Vector2d> corners;
};

SupportPolygon supportPolygon(const Mesh& hull, const Eigen::Vector3d& n, double tolerance)
{
  SupportPolygon sp;
  sp.offset = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& x : hull.vertices)
    sp.offset = std::max(sp.offset, n.dot(x));
  sp.u = n.unitOrthogonal();
  sp.v = n.cross(sp.u);
  std::vector<Eigen::Vector2d> touching;
  for (const Eigen::Vector3d& x : hull.vertices)
    if (n.dot(x) >= sp.offset - tolerance)
      touching.emplace_back(sp.u.dot(x), sp.v.dot(x));
  sp.corners = hull2d(std::move(touching));
  return sp;
}

/// Signed distance of p to the polygon's boundary: positive inside; -inf for a polygon of fewer
/// than three corners (an edge or a point holds nothing).
double insideMargin(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p)
{
  if (poly.size() < 3)
    return -std::numeric_limits<double>::infinity();
  double margin = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < poly.size(); ++i)
  {
    const Eigen::Vector2d e = poly[(i + 1) % poly.size()] - poly[i];
    const double len = e.norm();
    if (!(len > 0.0))
      continue;
    const Eigen::Vector2d inward(-e.y() / len, e.x() / len); // left of a counter-clockwise edge
    margin = std::min(margin, inward.dot(p - poly[i]));
  }
  return margin;
}

double polygonArea(const std::vector<Eigen::Vector2d>& poly)
{
  double a = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i)
  {
    const Eigen::Vector2d& p = poly[i];
    const Eigen::Vector2d& q = poly[(i + 1) % poly.size()];
    a += p.x() * q.y() - p.y() * q.x();
  }
  return 0.5 * std::abs(a);
}

RestPose restOn(const Eigen::Vector3d& n, const SupportPolygon& sp, const Eigen::Vector3d& com,
  double margin)
{
  RestPose r;
  r.faceNormal = n;
  r.faceOffset = sp.offset;
  r.faceArea = polygonArea(sp.corners);
  r.margin = margin;
  r.comHeight = sp.offset - n.dot(com);
  r.upright = n.dot(-Eigen::Vector3d::UnitZ()) >= std::cos(1e-9);
  r.rotation = r.upright
    ? Eigen::Matrix3d::Identity()
    : Eigen::Quaterniond::FromTwoVectors(n, -Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return r;
}

/// Keeps one rest per direction (normals within mergeAngle): the upright first, then by margin.
std::vector<RestPose> mergeNearby(std::vector<RestPose> rests, double mergeAngle)
{
  std::stable_sort(rests.begin(), rests.end(), [](const RestPose& a, const RestPose& b)
    { return a.upright != b.upright ? a.upright : a.margin > b.margin; });
  const double cosMerge = std::cos(mergeAngle);
  std::vector<RestPose> kept;
  for (const RestPose& r : rests)
    if (std::none_of(kept.begin(), kept.end(),
          [&](const RestPose& k) { return k.faceNormal.dot(r.faceNormal) >= cosMerge; }))
      kept.push_back(r);
  return kept;
}

bool restBefore(const RestPose& a, const RestPose& b)
{
  if (a.comHeight != b.comHeight)
    return a.comHeight < b.comHeight;
  for (int i = 0; i < 3; ++i)
    if (a.faceNormal[i] != b.faceNormal[i])
      return a.faceNormal[i] < b.faceNormal[i];
  return false;
}

} // namespace

std::vector<RestPose> stableRestPoses(
  const Mesh& mesh, const Eigen::Vector3d& com, const RestPoseOptions& options)
{
  requireSolid(mesh, "object mesh");
  if (!com.allFinite())
    throw GeometryError("centre of mass is not finite");
  const Mesh hull = convexHull(mesh.vertices);
  std::vector<Eigen::Vector3d> normals{ -Eigen::Vector3d::UnitZ() }; // the file's own upright
  for (const Eigen::Vector3d& n : faceNormals(hull, options))
    normals.push_back(n);
  std::vector<RestPose> rests;
  for (const Eigen::Vector3d& n : normals)
  {
    const SupportPolygon sp = supportPolygon(hull, n, options.contactTolerance);
    const Eigen::Vector2d p(sp.u.dot(com), sp.v.dot(com));
    const double margin = insideMargin(sp.corners, p);
    if (margin >= options.minMargin && margin > 0.0)
      rests.push_back(restOn(n, sp, com, margin));
  }
  rests = mergeNearby(std::move(rests), options.mergeAngle);
  std::sort(rests.begin(), rests.end(), restBefore);
  return rests;
}

int defaultRestIndex(const std::vector<RestPose>& rests)
{
  if (rests.empty())
    return -1;
  for (std::size_t i = 0; i < rests.size(); ++i)
    if (rests[i].upright)
      return static_cast<int>(i);
  return 0;
}

Eigen::Isometry3d restingPose(const RestPose& rest, const Eigen::Vector3d& com, double supportZ,
  const Eigen::Vector2d& spot)
{
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = rest.rotation;
  const Eigen::Vector3d c = rest.rotation * com;
  // rotation * faceNormal = -z, so the lowest hull point is at z = -faceOffset before the shift.
  T.translation() = Eigen::Vector3d(spot.x() - c.x(), spot.y() - c.y(), supportZ + rest.faceOffset);
  return T;
}

} // namespace graspbox
