// The mesh cache behind loadMesh (io/MeshCache.h): a second load of an unchanged file is a cached
// copy equal to what a load without the cache gives, with the same statistics and warnings; a
// changed file, a changed material library or other options load again; formats that read other
// files are never kept; failed loads are not kept. The geometry checked against the hand-written
// files' own counts and coordinates.
#include "TestSupport.h"
#include "io/MeshCache.h"
#include "io/MeshLoader.h"
#include "util/Error.h"

#include <gtest/gtest.h>

#include <string>

using namespace graspbox;

namespace
{

const char* kTetra = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

void expectSame(const Mesh& a, const Mesh& b)
{
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  for (std::size_t i = 0; i < a.vertices.size(); ++i)
    EXPECT_EQ(a.vertices[i], b.vertices[i]);
  for (std::size_t i = 0; i < a.triangles.size(); ++i)
    EXPECT_EQ(a.triangles[i], b.triangles[i]);
}

} // namespace

TEST(MeshCache, ASecondLoadIsACopyWithTheSameStatisticsAndWarnings)
{
  test::TempDir dir;
  dir.write("skin.mtl", "newmtl skin\nmap_Kd absent.png\n");
  // The tetrahedron and a zero-area triangle: one warning each for the texture and the triangle.
  const std::string file = dir.write(
    "tetra.obj", "mtllib skin.mtl\nusemtl skin\n" + std::string(kTetra) + "v 0.5 0 0\nf 1 5 2\n");
  clearMeshCache();
  MeshLoadStats first, second;
  test::LogCapture logs1;
  const Mesh a = loadMesh(file, {}, &first);
  const auto warnings1 = logs1.messages();
  EXPECT_EQ(meshCacheCounts().misses, 1u);
  EXPECT_EQ(meshCacheCounts().entries, 1u);
  test::LogCapture logs2;
  const Mesh b = loadMesh(file, {}, &second);
  EXPECT_EQ(meshCacheCounts().hits, 1u);
  EXPECT_EQ(logs2.messages(), warnings1);
  ASSERT_EQ(warnings1.size(), 2u);
  // The file's own numbers: 4 triangles and 4 vertices kept, 5 read, 1 degenerate.
  EXPECT_EQ(a.triangleCount(), 4u);
  EXPECT_EQ(a.vertices.size(), 4u);
  expectSame(a, b);
  EXPECT_EQ(second.inputTriangles, 5u);
  EXPECT_EQ(second.degenerateTriangles, first.degenerateTriangles);
  EXPECT_EQ(second.weldedVertices, first.weldedVertices);
  EXPECT_EQ(second.subMeshes, first.subMeshes);
  EXPECT_EQ(second.missingTextures, (std::vector<std::string>{ "absent.png" }));
  // The texture appears: the cached copy is still used, and no longer warns about it.
  dir.write("absent.png", "not really a picture");
  MeshLoadStats third;
  loadMesh(file, {}, &third);
  EXPECT_EQ(meshCacheCounts().hits, 2u);
  EXPECT_TRUE(third.missingTextures.empty());
}

TEST(MeshCache, AChangedFileLibraryOrOptionLoadsAgain)
{
  test::TempDir dir;
  dir.write("a.mtl", "newmtl a\n");
  const std::string file = dir.write("t.obj", "mtllib a.mtl\n" + std::string(kTetra));
  clearMeshCache();
  const Mesh a = loadMesh(file);
  // Rewritten at once with the same size (the fourth vertex moved from z = 1 to z = 2): the
  // content, not the clock, tells.
  std::string moved = "mtllib a.mtl\n" + std::string(kTetra);
  moved.replace(moved.find("v 0 0 1"), 7, "v 0 0 2");
  dir.write("t.obj", moved);
  const Mesh b = loadMesh(file);
  EXPECT_EQ(meshCacheCounts().hits, 0u);
  ASSERT_EQ(b.vertices.size(), 4u);
  EXPECT_DOUBLE_EQ(b.bounds().max().z(), 2.0);
  EXPECT_DOUBLE_EQ(a.bounds().max().z(), 1.0);
  // The material library changed: loaded again.
  dir.write("a.mtl", "newmtl b\n");
  loadMesh(file);
  EXPECT_EQ(meshCacheCounts().hits, 0u);
  // Other units: loaded again, every coordinate scaled.
  MeshLoadOptions mm;
  mm.unitScale = 0.001;
  const Mesh c = loadMesh(file, mm);
  EXPECT_EQ(meshCacheCounts().hits, 0u);
  EXPECT_DOUBLE_EQ(c.bounds().max().z(), 0.002);
  // The same again: cached.
  expectSame(loadMesh(file, mm), c);
  EXPECT_EQ(meshCacheCounts().hits, 1u);
}

TEST(MeshCache, FormatsReadingOtherFilesAndFailedLoadsAreNotKept)
{
  test::TempDir dir;
  clearMeshCache();
  // glTF may read external buffers: never kept.
  const std::string gltf = dir.write("t.gltf",
    R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
    R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
    R"("buffers":[{"byteLength":42,"uri":"data:application/octet-stream;base64,)"
    R"(AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAABAAIA"}],)"
    R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},)"
    R"({"buffer":0,"byteOffset":36,"byteLength":6}],)"
    R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3",)"
    R"("min":[0,0,0],"max":[1,1,0]},{"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}]})");
  const Mesh g = loadMesh(gltf);
  EXPECT_EQ(g.triangleCount(), 1u);
  loadMesh(gltf);
  EXPECT_EQ(meshCacheCounts().entries, 0u);
  EXPECT_EQ(meshCacheCounts().hits, 0u);
  // A file of degenerate triangles only fails, is not kept, and fails again.
  const std::string flat = dir.write("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
  EXPECT_THROW(loadMesh(flat), LoadError);
  EXPECT_EQ(meshCacheCounts().entries, 0u);
  EXPECT_THROW(loadMesh(flat), LoadError);
}

TEST(MeshCache, KeepsAtMost4096MeshesTheLeastRecentlyUsedGoingFirst)
{
  test::TempDir dir;
  clearMeshCache();
  std::vector<std::string> files;
  for (int i = 0; i < 4100; ++i)
  {
    std::string tetra = kTetra;
    tetra.replace(tetra.find("v 0 0 1"), 7, "v 0 0 " + std::to_string(i + 1));
    files.push_back(dir.write("t" + std::to_string(i) + ".obj", tetra));
    loadMesh(files.back());
  }
  EXPECT_EQ(meshCacheCounts().entries, 4096u);
  EXPECT_EQ(meshCacheCounts().misses, 4100u);
  // The newest is kept (a hit, its own height), the four oldest are gone (misses).
  EXPECT_DOUBLE_EQ(loadMesh(files.back()).bounds().max().z(), 4100.0);
  EXPECT_EQ(meshCacheCounts().hits, 1u);
  EXPECT_DOUBLE_EQ(loadMesh(files.front()).bounds().max().z(), 1.0);
  EXPECT_EQ(meshCacheCounts().misses, 4101u);
}
