// MeshLoader: hand-written files in every main format, checked against analytic counts, areas and
// volumes; welding across sub-meshes; unit scale; Collada unit/up-axis; bad input.
#include "TestSupport.h"
#include "geometry/Mesh.h"
#include "io/MeshLoader.h"
#include "util/Error.h"
#include "util/Log.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace graspbox;

namespace
{

// A fresh folder per test, removed afterwards.
using graspbox::test::TempDir;

// Collects warnings while alive.
using graspbox::test::LogCapture;

// Unit cube [0,1]^3 corners and its 12 outward (counter-clockwise from outside) triangles.
const double kCorner[8][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
  { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };
const int kCubeTris[12][3] = { { 0, 2, 1 }, { 0, 3, 2 }, { 4, 5, 6 }, { 4, 6, 7 }, { 0, 1, 5 },
  { 0, 5, 4 }, { 1, 2, 6 }, { 1, 6, 5 }, { 2, 3, 7 }, { 2, 7, 6 }, { 3, 0, 4 }, { 3, 4, 7 } };

std::string asciiStlCube(double side, const std::string& perturb = "")
{
  std::ostringstream s;
  s << "solid cube\n";
  for (int t = 0; t < 12; ++t)
  {
    s << "  facet normal 0 0 0\n    outer loop\n";
    for (int k = 0; k < 3; ++k)
    {
      const int v = kCubeTris[t][k];
      s << "      vertex ";
      if (v == 6 && !perturb.empty() && t == 2) // one corner written differently, once
        s << perturb << "\n";
      else
        s << kCorner[v][0] * side << " " << kCorner[v][1] * side << " " << kCorner[v][2] * side
          << "\n";
    }
    s << "    endloop\n  endfacet\n";
  }
  s << "endsolid cube\n";
  return s.str();
}

const char* kObjTetra = "# unit right tetrahedron\n"
                        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                        "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

const double kTetraArea = 1.5 + std::sqrt(3.0) / 2.0;
const double kTetraVolume = 1.0 / 6.0;

} // namespace

TEST(MeshLoader, AsciiStlCubeHasAnalyticCountsAreaAndVolume)
{
  TempDir dir;
  const Mesh m = loadMesh(dir.write("cube.stl", asciiStlCube(2.0)));
  EXPECT_EQ(m.vertices.size(), 8u); // 36 STL corners welded to 8
  EXPECT_EQ(m.triangleCount(), 12u);
  const MassProperties mp = computeMassProperties(m);
  EXPECT_TRUE(mp.closed);
  EXPECT_NEAR(mp.area, 24.0, 1e-12);
  EXPECT_NEAR(mp.volume, 8.0, 1e-12);
  EXPECT_TRUE(test::isApprox(mp.centerOfMass, Eigen::Vector3d(1, 1, 1), 1e-12));
}

TEST(MeshLoader, UnitScaleTurnsMillimetresIntoMetres)
{
  TempDir dir;
  MeshLoadOptions o;
  o.unitScale = 0.001;
  const Mesh m = loadMesh(dir.write("cube_mm.stl", asciiStlCube(20.0)), o);
  const MassProperties mp = computeMassProperties(m);
  EXPECT_NEAR(mp.volume, 8e-6, 1e-18); // (0.02 m)^3
  EXPECT_NEAR(mp.area, 6 * 4e-4, 1e-15);
  EXPECT_TRUE(test::isApprox(m.bounds().max(), Eigen::Vector3d(0.02, 0.02, 0.02), 1e-15));
}

TEST(MeshLoader, BinaryStlEqualsAscii)
{
  TempDir dir;
  std::string bin(80, ' ');
  const std::uint32_t n = 12;
  bin.append(reinterpret_cast<const char*>(&n), 4);
  for (int t = 0; t < 12; ++t)
  {
    float rec[12] = { 0, 0, 0 };
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c)
        rec[3 + 3 * k + c] = static_cast<float>(kCorner[kCubeTris[t][k]][c] * 2.0);
    bin.append(reinterpret_cast<const char*>(rec), sizeof rec);
    bin.append(2, '\0');
  }
  const Mesh b = loadMesh(dir.write("cube_bin.stl", bin));
  const Mesh a = loadMesh(dir.write("cube_ascii.stl", asciiStlCube(2.0)));
  EXPECT_EQ(b.vertices.size(), 8u);
  EXPECT_EQ(b.triangleCount(), a.triangleCount());
  EXPECT_NEAR(computeMassProperties(b).volume, computeMassProperties(a).volume, 1e-12);
}

TEST(MeshLoader, ObjTetrahedron)
{
  TempDir dir;
  const Mesh m = loadMesh(dir.write("tetra.obj", kObjTetra));
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.triangleCount(), 4u);
  const MassProperties mp = computeMassProperties(m);
  EXPECT_TRUE(mp.closed);
  EXPECT_NEAR(mp.area, kTetraArea, 1e-12);
  EXPECT_NEAR(mp.volume, kTetraVolume, 1e-12);
  EXPECT_TRUE(test::isApprox(mp.centerOfMass, Eigen::Vector3d::Constant(0.25), 1e-12));
}

TEST(MeshLoader, ObjQuadsAreTriangulatedAndSubMeshesWelded)
{
  // A unit cube as two OBJ objects with different materials (so assimp keeps two meshes), each
  // with its own copies of the corners: only welding across sub-meshes makes it closed.
  TempDir dir;
  std::ostringstream s;
  dir.write("two.mtl", "newmtl red\nKd 1 0 0\nnewmtl blue\nKd 0 0 1\n");
  s << "mtllib two.mtl\no first\nusemtl red\n";
  for (const auto& c : kCorner)
    s << "v " << c[0] << " " << c[1] << " " << c[2] << "\n";
  s << "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\n"; // bottom, top, front (quads)
  s << "o second\nusemtl blue\n";
  for (const auto& c : kCorner)
    s << "v " << c[0] << " " << c[1] << " " << c[2] << "\n";
  s << "f 10 11 15 14\nf 11 12 16 15\nf 12 9 13 16\n"; // right, back, left, on copies 9..16
  MeshLoadStats st;
  const Mesh m = loadMesh(dir.write("cube2.obj", s.str()), {}, &st);
  EXPECT_EQ(st.subMeshes, 2u);
  EXPECT_EQ(m.vertices.size(), 8u);
  EXPECT_EQ(m.triangleCount(), 12u);
  const MassProperties mp = computeMassProperties(m);
  EXPECT_TRUE(mp.closed);
  EXPECT_NEAR(mp.area, 6.0, 1e-12);
  EXPECT_NEAR(mp.volume, 1.0, 1e-12);
}

TEST(MeshLoader, PlyAsciiTetrahedron)
{
  TempDir dir;
  const std::string ply = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n"
                          "property float y\nproperty float z\nelement face 4\n"
                          "property list uchar int vertex_indices\nend_header\n"
                          "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  const Mesh m = loadMesh(dir.write("tetra.ply", ply));
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.triangleCount(), 4u);
  const MassProperties mp = computeMassProperties(m);
  EXPECT_NEAR(mp.area, kTetraArea, 1e-7); // PLY floats
  EXPECT_NEAR(mp.volume, kTetraVolume, 1e-7);
}

TEST(MeshLoader, OffCubeWithQuadFaces)
{
  TempDir dir;
  std::ostringstream s;
  s << "OFF\n8 6 0\n";
  for (const auto& c : kCorner)
    s << c[0] * 3 << " " << c[1] * 3 << " " << c[2] * 3 << "\n";
  s << "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";
  const Mesh m = loadMesh(dir.write("cube.off", s.str()));
  EXPECT_EQ(m.vertices.size(), 8u);
  EXPECT_EQ(m.triangleCount(), 12u);
  const MassProperties mp = computeMassProperties(m);
  EXPECT_TRUE(mp.closed);
  EXPECT_NEAR(mp.area, 54.0, 1e-9);
  EXPECT_NEAR(mp.volume, 27.0, 1e-9);
}

namespace
{
std::string colladaTetra(const std::string& unitMeter, const std::string& upAxis)
{
  // The tetrahedron, placed by its node 5 units up z; <unit> and <up_axis> as given.
  return R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="u" meter=")" +
    unitMeter + R"("/><up_axis>)" + upAxis + R"(</up_axis></asset>
  <library_geometries>
    <geometry id="tet" name="tet"><mesh>
      <source id="tet-pos">
        <float_array id="tet-pos-array" count="12">0 0 0 1 0 0 0 1 0 0 0 1</float_array>
        <technique_common><accessor source="#tet-pos-array" count="4" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common>
      </source>
      <vertices id="tet-vtx"><input semantic="POSITION" source="#tet-pos"/></vertices>
      <triangles count="4"><input semantic="VERTEX" source="#tet-vtx" offset="0"/>
        <p>0 2 1 0 1 3 0 3 2 1 2 3</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes><visual_scene id="scene">
    <node id="n" name="n"><translate>0 0 5</translate><instance_geometry url="#tet"/></node>
  </visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
}
} // namespace

TEST(MeshLoader, ColladaUnitAppliedUpAxisKeptAndNodeTransformBaked)
{
  TempDir dir;
  const std::string file = dir.write("tet.dae", colladaTetra("0.01", "Z_UP"));
  const Mesh m = loadMesh(file);
  EXPECT_EQ(m.triangleCount(), 4u);
  // centimetres -> metres, z stays up, the node's translation (5 cm along z) is applied.
  const Eigen::AlignedBox3d b = m.bounds();
  EXPECT_TRUE(test::isApprox(b.min(), Eigen::Vector3d(0, 0, 0.05), 1e-7));
  EXPECT_TRUE(test::isApprox(b.max(), Eigen::Vector3d(0.01, 0.01, 0.06), 1e-7));
  EXPECT_NEAR(computeMassProperties(m).volume, 1e-6 / 6.0, 1e-12);

  // Asking for assimp's up-axis conversion turns file z into y.
  MeshLoadOptions o;
  o.colladaUpAxis = true;
  const Eigen::AlignedBox3d r = loadMesh(file, o).bounds();
  EXPECT_NEAR(r.max().y(), 0.06, 1e-7);
  EXPECT_NEAR(r.min().y(), 0.05, 1e-7);
}

namespace
{
std::string base64(const std::string& bytes)
{
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3)
  {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
      (static_cast<unsigned char>(bytes[i + 1]) << 8) | static_cast<unsigned char>(bytes[i + 2]);
    out += { t[(v >> 18) & 63], t[(v >> 12) & 63], t[(v >> 6) & 63], t[v & 63] };
  }
  if (i + 1 == bytes.size())
  {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += { t[(v >> 18) & 63], t[(v >> 12) & 63], '=', '=' };
  }
  else if (i + 2 == bytes.size())
  {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
      (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += { t[(v >> 18) & 63], t[(v >> 12) & 63], t[(v >> 6) & 63], '=' };
  }
  return out;
}
} // namespace

TEST(MeshLoader, GltfWithEmbeddedBufferAndNodeTranslation)
{
  TempDir dir;
  const float pos[12] = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  const std::uint16_t idx[12] = { 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3 };
  std::string buf(reinterpret_cast<const char*>(pos), sizeof pos);
  buf.append(reinterpret_cast<const char*>(idx), sizeof idx);
  const std::string gltf = R"({"asset": {"version": "2.0"},
 "buffers": [{"byteLength": 72, "uri": "data:application/octet-stream;base64,)" +
    base64(buf) + R"("}],
 "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48, "target": 34962},
                 {"buffer": 0, "byteOffset": 48, "byteLength": 24, "target": 34963}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                "min": [0, 0, 0], "max": [1, 1, 1]},
               {"bufferView": 1, "componentType": 5123, "count": 12, "type": "SCALAR"}],
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "mode": 4}]}],
 "nodes": [{"mesh": 0, "translation": [2, 0, 0]}],
 "scenes": [{"nodes": [0]}], "scene": 0}
)";
  const Mesh m = loadMesh(dir.write("tet.gltf", gltf));
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.triangleCount(), 4u);
  EXPECT_TRUE(test::isApprox(m.bounds().min(), Eigen::Vector3d(2, 0, 0), 1e-7));
  const MassProperties mp = computeMassProperties(m);
  EXPECT_NEAR(mp.volume, kTetraVolume, 1e-7);
  EXPECT_NEAR(mp.area, kTetraArea, 1e-6);
}

TEST(MeshLoader, WeldToleranceJoinsNearlyEqualCorners)
{
  TempDir dir;
  // Corner (2,2,2) written once as 2.0001: exact welding leaves a 9th vertex and a crack.
  const std::string file = dir.write("cube.stl", asciiStlCube(2.0, "2.0001 2 2"));
  const Mesh exact = loadMesh(file);
  EXPECT_EQ(exact.vertices.size(), 9u);
  EXPECT_FALSE(isClosed(exact));
  MeshLoadOptions o;
  o.weldTolerance = 1e-3;
  const Mesh welded = loadMesh(file, o);
  EXPECT_EQ(welded.vertices.size(), 8u);
  EXPECT_TRUE(isClosed(welded));
}

TEST(MeshLoader, DropsZeroAreaTrianglesWithAWarning)
{
  TempDir dir;
  // The tetrahedron plus a triangle whose corners are collinear (0,0,0),(0.5,0,0),(1,0,0).
  const std::string obj = std::string(kObjTetra) + "v 0.5 0 0\nf 1 5 2\n";
  LogCapture logs;
  MeshLoadStats st;
  const Mesh m = loadMesh(dir.write("tetra_degenerate.obj", obj), {}, &st);
  EXPECT_EQ(m.triangleCount(), 4u);
  EXPECT_EQ(m.vertices.size(), 4u); // the unused midpoint is compacted away
  EXPECT_EQ(st.degenerateTriangles, 1u);
  EXPECT_EQ(st.inputTriangles, 5u);
  EXPECT_TRUE(logs.contains("degenerate"));
  EXPECT_NEAR(computeMassProperties(m).volume, kTetraVolume, 1e-12);
}

TEST(MeshLoader, AbsentTextureWarnsButLoads)
{
  TempDir dir;
  dir.write("tetra.mtl", "newmtl skin\nKd 1 1 1\nmap_Kd absent_texture.png\n");
  const std::string obj = "mtllib tetra.mtl\nusemtl skin\n" + std::string(kObjTetra);
  LogCapture logs;
  MeshLoadStats st;
  const Mesh m = loadMesh(dir.write("tetra.obj", obj), {}, &st);
  EXPECT_EQ(m.triangleCount(), 4u);
  ASSERT_EQ(st.missingTextures.size(), 1u);
  EXPECT_NE(st.missingTextures[0].find("absent_texture.png"), std::string::npos);
  EXPECT_TRUE(logs.contains("absent_texture.png"));
}

namespace
{
// Asserts a LoadError naming `file` and containing `fault`.
void expectLoadError(
  const std::string& file, const std::string& fault, const MeshLoadOptions& o = {})
{
  try
  {
    loadMesh(file, o);
    ADD_FAILURE() << "no error for " << file;
  }
  catch (const LoadError& e)
  {
    EXPECT_EQ(e.file(), file);
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    EXPECT_NE(e.fault().find(fault), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
}
} // namespace

TEST(MeshLoader, ErrorsNameTheFileAndTheFault)
{
  TempDir dir;
  expectLoadError(dir.path("absent.stl"), "no such file");
  expectLoadError(dir.write("empty.obj", ""), "empty");
  expectLoadError(dir.write("garbage.qqq", "this is not a mesh at all\n"), "");
  expectLoadError(dir.write("noface.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"), "no faces");
  expectLoadError(dir.write("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n"), "degenerate");
  // NaN and inf coordinates are rejected with a count.
  expectLoadError(dir.write("nan.obj", std::string(kObjTetra) + "v nan 0 0\nf 5 2 3\n"),
    "1 vertex has non-finite");
  MeshLoadOptions huge;
  huge.unitScale = 1e300; // 1e30 * 1e300 overflows to inf
  expectLoadError(dir.write("big.obj",
                    "v 0 0 0\nv 1e30 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"),
    "1 vertex has non-finite", huge);
  // A facet with four vertices in an ASCII STL.
  std::string quad = asciiStlCube(1.0);
  quad.insert(quad.find("    endloop"), "      vertex 0 0 0\n");
  expectLoadError(dir.write("quad.stl", quad), "4 vertices");
  EXPECT_THROW(loadMesh(dir.write("ok.obj", kObjTetra), MeshLoadOptions{ 0.0 }), InvalidArgument);
}

TEST(MeshLoader, EdgeReportFindsOpenAndPinchedEdges)
{
  TempDir dir;
  // Tetrahedron without its slanted face: 3 open edges.
  const Mesh open = loadMesh(
    dir.write("open.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\n"));
  const EdgeReport r = checkEdges(open);
  EXPECT_EQ(r.edges, 6u);
  EXPECT_EQ(r.boundaryEdges, 3u);
  EXPECT_FALSE(r.boundaryFree());
  // Two tetrahedra sharing the edge (0,0,0)-(0,0,1): boundary-free, one edge used 4 times.
  const Mesh two = loadMesh(dir.write("two.obj",
    std::string(kObjTetra) + "v -1 0 0\nv 0 -1 0\nf 1 6 5\nf 1 5 4\nf 1 4 6\nf 5 6 4\n"));
  const EdgeReport p = checkEdges(two);
  EXPECT_TRUE(p.boundaryFree());
  EXPECT_EQ(p.nonManifoldEdges, 1u);
  EXPECT_FALSE(isClosed(two));
  EXPECT_NEAR(computeMassProperties(two).volume, 2 * kTetraVolume, 1e-12);
}

TEST(MeshLoader, RecognisesMeshFileNames)
{
  EXPECT_TRUE(isMeshFileName("a/b/part.STL"));
  EXPECT_TRUE(isMeshFileName("x.glb"));
  EXPECT_TRUE(isMeshFileName("x.dae"));
  EXPECT_FALSE(isMeshFileName("x.urdf"));
  EXPECT_FALSE(isMeshFileName("x.object.yaml"));
}
