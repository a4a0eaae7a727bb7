#include "collision/SphereBroadPhase.h"

#include "model/Kinematics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace graspbox
{

// Bounding spheres of a link's collision geometries (link frame), a little inflated.
std::vector<SphereBroadPhase::Sphere> SphereBroadPhase::linkSpheres(
  const RobotModel& robot, int link)
{
  std::vector<Sphere> out;
  for (const Geometry& g : robot.link(link).collisions)
  {
    Sphere s;
    s.link = link;
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    double r = 0.0;
    switch (g.kind)
    {
      case Geometry::Kind::Box:
        r = 0.5 * g.size.norm();
        break;
      case Geometry::Kind::Cylinder:
        r = std::hypot(g.radius, 0.5 * g.length);
        break;
      case Geometry::Kind::Sphere:
        r = g.radius;
        break;
      case Geometry::Kind::Mesh:
        if (g.mesh && !g.mesh->vertices.empty())
        {
          Eigen::Vector3d lo = g.mesh->vertices.front(), hi = lo;
          for (const auto& v : g.mesh->vertices)
            lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
          c = 0.5 * (lo + hi);
          for (const auto& v : g.mesh->vertices)
            r = std::max(r, (v - c).norm());
        }
        else
          r = std::numeric_limits<double>::infinity();
        break;
    }
    s.center = g.origin * c;
    s.radius = r * 1.01 + 1e-3;
    out.push_back(s);
  }
  return out;
}

SphereBroadPhase::SphereBroadPhase(
  const RobotModel& r, CollisionWorld& w, const ObjectModel* object)
  : robot(r)
  , world(w)
{
  const int nl = static_cast<int>(robot.links().size());
  for (int l = 0; l < nl; ++l)
    spheres.push_back(
      world.collisionModel().linkHasGeometry(l) ? linkSpheres(robot, l) : std::vector<Sphere>{});
  for (int a = 0; a < nl; ++a)
    for (int b = a + 1; b < nl; ++b)
      if (!spheres[a].empty() && !spheres[b].empty() && !world.collisionModel().isAllowed(a, b))
        selfPairs.emplace_back(a, b);
  if (object && !object->mesh.vertices.empty() && world.collisionModel().hasObject())
  {
    // Slabs across the longest extent of the object's box (object frame); each slab's box holds
    // the vertices of every triangle reaching into it, so it holds the surface there and hence
    // the solid's cross-section (a closed surface surrounds it).
    const Mesh& mesh = object->mesh;
    Eigen::AlignedBox3d all;
    for (const auto& v : mesh.vertices)
      all.extend(v);
    int axis = 0;
    all.sizes().maxCoeff(&axis);
    const double lo = all.min()[axis], extent = std::max(all.sizes()[axis], 1e-9);
    const int slabs = std::clamp(static_cast<int>(std::ceil(extent / 0.03)), 1, 32);
    objectBoxes.assign(slabs, Eigen::AlignedBox3d());
    for (const auto& t : mesh.triangles)
    {
      double tmin = std::numeric_limits<double>::infinity(), tmax = -tmin;
      for (int c = 0; c < 3; ++c)
      {
        tmin = std::min(tmin, mesh.vertices[t[c]][axis]);
        tmax = std::max(tmax, mesh.vertices[t[c]][axis]);
      }
      const int a =
        std::clamp(static_cast<int>(std::floor((tmin - lo) / extent * slabs)), 0, slabs - 1);
      const int b =
        std::clamp(static_cast<int>(std::floor((tmax - lo) / extent * slabs)), 0, slabs - 1);
      for (int k = a; k <= b; ++k)
        for (int c = 0; c < 3; ++c)
          objectBoxes[k].extend(mesh.vertices[t[c]]);
    }
    for (auto& box : objectBoxes)
      if (!box.isEmpty())
        box = Eigen::AlignedBox3d(box.min().array() - 1e-3, box.max().array() + 1e-3);
    objectPoseInverse = object->pose.inverse();
    objectCenter = all.center();
    objectRadius = 0.5 * all.sizes().norm() + 1e-3;
    haveObjectBounds = true;
  }
}

// Whether a sphere (world frame) can touch the object's solid.
bool SphereBroadPhase::nearObject(const Eigen::Vector3d& center, double radius) const
{
  const Eigen::Vector3d c = objectPoseInverse * center;
  if ((c - objectCenter).norm() > radius + objectRadius)
    return false;
  for (const auto& box : objectBoxes)
    if (!box.isEmpty() && box.squaredExteriorDistance(c) <= radius * radius)
      return true;
  return false;
}

// True when q is in collision.
bool SphereBroadPhase::collides(const Eigen::VectorXd& q, const std::vector<int>& excluded)
{
  ++checks_;
  const auto poses = forwardKinematics(robot, q);
  world.setRobotState(poses);
  std::vector<std::vector<Eigen::Vector3d>> centers(spheres.size());
  for (std::size_t l = 0; l < spheres.size(); ++l)
    for (const auto& s : spheres[l])
      centers[l].push_back(poses[l] * s.center);
  auto near = [&](int a, int b)
  {
    for (std::size_t i = 0; i < spheres[a].size(); ++i)
      for (std::size_t j = 0; j < spheres[b].size(); ++j)
        if ((centers[a][i] - centers[b][j]).norm() <= spheres[a][i].radius + spheres[b][j].radius)
          return true;
    return false;
  };
  CollisionCheckRequest env;
  env.self = false;
  env.object = false;
  env.stopAtFirst = true;
  if (world.checkRobot(env).inCollision)
    return true;
  for (const auto& [a, b] : selfPairs)
    if (near(a, b) && world.linksCollide(a, b))
      return true;
  if (!world.collisionModel().hasObject())
    return false;
  if (!haveObjectBounds)
  {
    CollisionCheckRequest obj;
    obj.self = false;
    obj.environment = false;
    obj.objectExcludedLinks = excluded;
    obj.stopAtFirst = true;
    return world.checkRobot(obj).inCollision;
  }
  for (std::size_t l = 0; l < spheres.size(); ++l)
  {
    if (spheres[l].empty() ||
      std::find(excluded.begin(), excluded.end(), static_cast<int>(l)) != excluded.end())
      continue;
    bool close = false;
    for (std::size_t i = 0; i < spheres[l].size() && !close; ++i)
      close = nearObject(centers[l][i], spheres[l][i].radius);
    if (close && world.linkCollidesObject(static_cast<int>(l)))
      return true;
  }
  return false;
}
// Every colliding pair, for a reason text (CollisionWorld::checkRobot itself).
CollisionReport SphereBroadPhase::report(const Eigen::VectorXd& q, const std::vector<int>& excluded)
{
  world.setJointValues(q);
  CollisionCheckRequest request;
  request.objectExcludedLinks = excluded;
  return world.checkRobot(request);
}

} // namespace graspbox
