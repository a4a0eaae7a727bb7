#include "geometry/RestingPose.h"

#include "geometry/ConvexHull.h"
#include "util/Error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace graspbox
{
namespace
{

/// One planar face of the hull: the hull triangles that share its plane.
struct HullFace
{
  Eigen::Vector3d normal = Eigen::Vector3d::Zero(); ///< area-weighted sum, normalised at the end
  double offset = 0.0;
  double area = 0.0;
  std::vector<int> triangles;
};

Eigen::Vector3d triangleNormal(const Mesh& m, const Eigen::Vector3i& t, double* area)
{
  const Eigen::Vector3d c = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
  *area = 0.5 * c.norm();
  return c.normalized();
}

/// Groups the hull's triangles by plane (qhull triangulates coplanar facets).
std::vector<HullFace> hullFaces(const Mesh& hull, const RestPoseOptions& o)
{
  std::vector<HullFace> faces;
  const double cosTol = std::cos(o.angleTolerance);
  for (int i = 0; i < static_cast<int>(hull.triangles.size()); ++i)
  {
    double area = 0.0;
    const Eigen::Vector3d n = triangleNormal(hull, hull.triangles[i], &area);
    if (!(area > 0.0))
      continue;
    const double d = n.dot(hull.vertices[hull.triangles[i][0]]);
    auto same = [&](const HullFace& f)
    { return f.triangles.size() && f.normal.normalized().dot(n) >= cosTol && std::abs(f.offset - d) <= o.planeTolerance; };
    auto it = std::find_if(faces.begin(), faces.end(), same);
    if (it == faces.end())
    {
      faces.push_back(HullFace{ Eigen::Vector3d::Zero(), d, 0.0, {} });
      it = faces.end() - 1;
    }
    it->normal += area * n;
    it->area += area;
    it->triangles.push_back(i);
  }
  for (HullFace& f : faces)
  {
    f.normal.normalize();
    double d = -std::numeric_limits<double>::infinity();
    for (int t : f.triangles)
      for (int k = 0; k < 3; ++k)
        d = std::max(d, f.normal.dot(hull.vertices[hull.triangles[t][k]]));
    f.offset = d; // the supporting plane of the merged face
  }
  return faces;
}

/// Signed distance of p (projected into the face's plane) to the face's boundary: positive inside.
/// The boundary edges are those used by one triangle of the face; the face is convex.
double insideMargin(const Mesh& hull, const HullFace& f, const Eigen::Vector3d& p)
{
  std::map<std::pair<int, int>, int> uses;
  for (int t : f.triangles)
    for (int k = 0; k < 3; ++k)
    {
      const int a = hull.triangles[t][k], b = hull.triangles[t][(k + 1) % 3];
      ++uses[{ std::min(a, b), std::max(a, b) }];
    }
  double margin = std::numeric_limits<double>::infinity();
  for (int t : f.triangles)
    for (int k = 0; k < 3; ++k)
    {
      const int a = hull.triangles[t][k], b = hull.triangles[t][(k + 1) % 3];
      if (uses[{ std::min(a, b), std::max(a, b) }] != 1)
        continue;
      const Eigen::Vector3d e = hull.vertices[b] - hull.vertices[a];
      const double len = e.norm();
      if (!(len > 0.0))
        continue;
      // Counter-clockwise seen from outside: the inside lies to the left, along n x e.
      const Eigen::Vector3d inward = f.normal.cross(e / len);
      margin = std::min(margin, inward.dot(p - hull.vertices[a]));
    }
  return margin;
}

RestPose restOn(const HullFace& f, const Eigen::Vector3d& com, double margin)
{
  RestPose r;
  r.faceNormal = f.normal;
  r.faceOffset = f.offset;
  r.faceArea = f.area;
  r.margin = margin;
  r.comHeight = f.offset - f.normal.dot(com);
  r.upright = f.normal.dot(-Eigen::Vector3d::UnitZ()) >= std::cos(1e-6);
  r.rotation = r.upright
    ? Eigen::Matrix3d::Identity()
    : Eigen::Quaterniond::FromTwoVectors(f.normal, -Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return r;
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
  std::vector<RestPose> rests;
  for (const HullFace& f : hullFaces(hull, options))
  {
    const Eigen::Vector3d p = com - (f.normal.dot(com) - f.offset) * f.normal;
    const double margin = insideMargin(hull, f, p);
    if (margin >= options.minMargin && margin > 0.0)
      rests.push_back(restOn(f, com, margin));
  }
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
