// The inside test of closed meshes (collision/MeshInside): the grid's verdict is ray parity over
// every triangle for points everywhere, on vertices, edges and faces included, and, away from the
// surface, the analytic inside of a sphere and of a box.
#include "TestSupport.h"
#include "collision/MeshInside.h"
#include "geometry/Mesh.h"
#include "io/MeshLoader.h"

#include <gtest/gtest.h>
#include <random>

using namespace graspbox;

namespace
{

// Points in the mesh's bounds grown by 10% on every side, then every stride-th vertex, edge
// midpoint and face centre (where a ray meets edges and vertices of other triangles).
std::vector<Eigen::Vector3d> probes(const Mesh& m, int random, std::size_t stride)
{
  std::vector<Eigen::Vector3d> out;
  const Eigen::AlignedBox3d b = m.bounds();
  const Eigen::Vector3d lo = b.min() - 0.1 * b.sizes(), size = 1.2 * b.sizes();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < random; ++i)
    out.push_back(lo + Eigen::Vector3d(u(rng), u(rng), u(rng)).cwiseProduct(size));
  for (std::size_t i = 0; i < m.vertices.size(); i += stride)
    out.push_back(m.vertices[i]);
  for (std::size_t i = 0; i < m.triangles.size(); i += stride)
  {
    const Eigen::Vector3i& t = m.triangles[i];
    out.push_back(0.5 * (m.vertices[t[0]] + m.vertices[t[1]]));
    out.push_back((m.vertices[t[0]] + m.vertices[t[1]] + m.vertices[t[2]]) / 3.0);
  }
  return out;
}

void expectSameAsEveryTriangle(const Mesh& m, int random, std::size_t stride = 1)
{
  const MeshInsideGrid grid(m);
  int insideCount = 0;
  for (const Eigen::Vector3d& p : probes(m, random, stride))
  {
    const bool all = insideMesh(m, p);
    ASSERT_EQ(grid.inside(m, p), all) << p.transpose();
    insideCount += all;
    // Every triangle the ray crosses is among the cell's candidates.
    const std::vector<std::uint32_t> c = grid.candidates(p);
    for (std::size_t t = 0; t < m.triangles.size(); ++t)
      if (rayCrosses(m, t, p))
        ASSERT_TRUE(std::binary_search(c.begin(), c.end(), static_cast<std::uint32_t>(t))) << t;
  }
  EXPECT_GT(insideCount, 0); // the probes reach both sides
}

} // namespace

TEST(MeshInside, TheGridCountsTheCrossingsOfEveryTriangle)
{
  expectSameAsEveryTriangle(makeSphere(0.05), 3000);
  for (const char* name : { "box.stl", "vase.stl", "shaver.stl", "cellular_phone.stl" })
    expectSameAsEveryTriangle(loadMesh(test::resources() + "/objects/" + name), 2000);
  // A 16k-triangle scan.
  const Mesh can =
    loadMesh(test::sourceDir() + "/tests/data/ycb/ycb/005_tomato_soup_can/google_16k/textured.obj");
  ASSERT_GT(can.triangles.size(), 10000u);
  expectSameAsEveryTriangle(can, 300, 50);
}

TEST(MeshInside, AwayFromTheSurfaceItIsTheAnalyticInside)
{
  const double r = 0.05;
  const Mesh sphere = makeSphere(r, 32, 64);
  const MeshInsideGrid grid(sphere);
  // The tessellation lies between the inscribed radius r cos(pi/32) and r.
  const double inner = r * std::cos(M_PI / 32) - 1e-6;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.5 * r, 1.5 * r);
  int checked = 0;
  for (int i = 0; i < 5000; ++i)
  {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    if (p.norm() < inner)
    {
      EXPECT_TRUE(grid.inside(sphere, p));
      ++checked;
    }
    else if (p.norm() > r + 1e-6)
    {
      EXPECT_FALSE(grid.inside(sphere, p));
      ++checked;
    }
  }
  EXPECT_GT(checked, 4500);
  const Mesh box = loadMesh(test::resources() + "/objects/box.stl");
  const MeshInsideGrid boxGrid(box);
  const Eigen::AlignedBox3d b = box.bounds();
  for (int i = 0; i < 2000; ++i)
  {
    const Eigen::Vector3d t(0.5 + u(rng) / r, 0.5 + u(rng) / r, 0.5 + u(rng) / r); // -1..2
    const Eigen::Vector3d p = b.min() + t.cwiseProduct(b.sizes());
    const Eigen::Vector3d d = (t.array() - 0.5).abs(); // 0.5: on a face
    if ((d.array() < 0.499).all())
      EXPECT_TRUE(boxGrid.inside(box, p)) << t.transpose();
    else if ((d.array() > 0.501).any())
      EXPECT_FALSE(boxGrid.inside(box, p)) << t.transpose();
  }
}

TEST(MeshInside, AnEmptyMeshHasNoInside)
{
  const Mesh empty;
  const MeshInsideGrid grid(empty);
  EXPECT_FALSE(grid.inside(empty, Eigen::Vector3d::Zero()));
  EXPECT_TRUE(grid.candidates(Eigen::Vector3d::Zero()).empty());
}
