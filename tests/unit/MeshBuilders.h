#pragma once
// Meshes and small collision models built in code for the collision, finger-closing and thread
// tests.
#include "ModelBuilders.h"
#include "collision/CollisionModel.h"
#include "geometry/Mesh.h"

#include <Eigen/Core>

#include <memory>

namespace graspbox::test
{

/// The box between lo and hi with each face a grid of n x n squares (12 n^2 triangles).
inline Mesh gridBoxBetween(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int n)
{
  Mesh m;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side)
    {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const int base = static_cast<int>(m.vertices.size());
      for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j)
        {
          Eigen::Vector3d p;
          p[axis] = side ? hi[axis] : lo[axis];
          p[u] = lo[u] + (hi[u] - lo[u]) * i / n;
          p[v] = lo[v] + (hi[v] - lo[v]) * j / n;
          m.vertices.push_back(p);
        }
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
        {
          const int a = base + i * (n + 1) + j, b = a + n + 1;
          // Counter-clockwise seen from outside: u x v is +axis.
          if (side)
          {
            m.triangles.emplace_back(a, b, b + 1);
            m.triangles.emplace_back(a, b + 1, a + 1);
          }
          else
          {
            m.triangles.emplace_back(a, b + 1, b);
            m.triangles.emplace_back(a, a + 1, b + 1);
          }
        }
    }
  return m;
}

/// A one-link robot whose link is a sphere of `radius` at the link frame, and `object` as the
/// model's object at the identity (no convex pieces). Queries take the link's pose directly.
inline std::shared_ptr<CollisionModel> ballAndObject(const Mesh& object, double radius)
{
  Link ball = makeLink("ball");
  Geometry g;
  g.kind = Geometry::Kind::Sphere;
  g.radius = radius;
  ball.collisions.push_back(g);
  auto robot =
    std::make_shared<RobotModel>("ball", std::vector<Link>{ ball }, std::vector<Joint>{});
  auto model = std::make_shared<CollisionModel>(robot);
  model->setObject(object, {}, Eigen::Isometry3d::Identity());
  return model;
}

} // namespace graspbox::test
