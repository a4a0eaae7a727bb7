// ObjectLoader: mesh files with and without a sidecar, sidecars, one-link URDFs; option
// precedence; mass, scale, pose and split-plane parsing; errors.
#include "TestSupport.h"
#include "io/ObjectLoader.h"
#include "util/Error.h"
#include "util/Log.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <mutex>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace graspbox;

namespace
{

using graspbox::test::TempDir;

using graspbox::test::LogCapture;

// Cube [0, s]^3 as an OBJ with quads.
std::string objCube(double s)
{
  std::string out;
  for (int i = 0; i < 8; ++i)
    out += "v " + std::to_string((i & 1) * s) + " " + std::to_string(((i >> 1) & 1) * s) + " " +
      std::to_string(((i >> 2) & 1) * s) + "\n";
  // corners: bit0 = x, bit1 = y, bit2 = z (1-based below)
  out += "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
  return out;
}

template<typename F>
void expectLoadError(F f, const std::vector<std::string>& parts, const std::string& file = "")
{
  try
  {
    f();
    ADD_FAILURE() << "no LoadError";
  }
  catch (const LoadError& e)
  {
    if (!file.empty())
      EXPECT_EQ(e.file(), file) << e.what();
    for (const std::string& p : parts)
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos)
        << "'" << p << "' not in: " << e.what();
  }
}

double volume(const ObjectModel& o)
{
  return computeMassProperties(o.mesh).volume;
}

} // namespace

TEST(ObjectLoader, SidecarGivesNameMassScalePoseAndSplitPlanes)
{
  TempDir dir;
  dir.write("meshes/vase_mm.obj", objCube(100.0)); // 100 mm cube
  const std::string side = dir.write("vase.object.yaml", R"(graspbox_object: 1
name: vase
mesh: meshes/vase_mm.obj
mass: 0.5
unit_scale: 0.001
pose: {position: [0.45, -0.25, 0.75], rpy: [0, 0, 1.5707963267948966]}
split_planes:
  - {normal: [0, 0, 2], offset: 0.10}
  - {normal: [1, 0, 0], offset: -0.02}
)");
  const ObjectModel o = loadObject(side);
  EXPECT_EQ(o.name, "vase");
  EXPECT_EQ(o.sourceFile, side);
  EXPECT_DOUBLE_EQ(o.mass, 0.5);
  EXPECT_NEAR(volume(o), 1e-3, 1e-15); // (0.1 m)^3
  EXPECT_TRUE(test::isApprox(o.mesh.bounds().max(), Eigen::Vector3d(0.1, 0.1, 0.1), 1e-12));
  EXPECT_TRUE(test::isApprox(o.pose.translation(), Eigen::Vector3d(0.45, -0.25, 0.75)));
  EXPECT_TRUE(test::isApprox(o.pose.linear() * Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()));
  ASSERT_EQ(o.splitPlanes.size(), 2u);
  // (0,0,2).x = 0.1 is the plane z = 0.05 once normalised.
  EXPECT_TRUE(test::isApprox(o.splitPlanes[0].normal, Eigen::Vector3d::UnitZ()));
  EXPECT_DOUBLE_EQ(o.splitPlanes[0].offset, 0.05);
  EXPECT_TRUE(test::isApprox(o.splitPlanes[1].normal, Eigen::Vector3d::UnitX()));
  EXPECT_DOUBLE_EQ(o.splitPlanes[1].offset, -0.02);
}

TEST(ObjectLoader, MeshFileReadsTheSidecarBesideIt)
{
  TempDir dir;
  const std::string mesh = dir.write("box.obj", objCube(2.0));
  dir.write("box.object.yaml", "graspbox_object: 1\nmass: 1.25\nunit_scale: 0.5\n");
  const ObjectModel o = loadObject(mesh);
  EXPECT_EQ(o.name, "box"); // the file's stem
  EXPECT_DOUBLE_EQ(o.mass, 1.25);
  EXPECT_NEAR(volume(o), 1.0, 1e-12);
  EXPECT_TRUE(o.pose.isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_TRUE(o.splitPlanes.empty());
}

TEST(ObjectLoader, OptionsOverrideTheFile)
{
  TempDir dir;
  const std::string mesh = dir.write("box.obj", objCube(2.0));
  dir.write("box.object.yaml",
    "graspbox_object: 1\nname: file_name\nmass: 1.25\nunit_scale: 0.5\n"
    "pose: {position: [1, 2, 3]}\n");
  ObjectLoadOptions opts;
  opts.mass = 3.0;
  opts.unitScale = 0.25;
  opts.name = "given";
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(-1, 0, 0);
  opts.pose = pose;
  const ObjectModel o = loadObject(mesh, opts);
  EXPECT_EQ(o.name, "given");
  EXPECT_DOUBLE_EQ(o.mass, 3.0);
  EXPECT_NEAR(volume(o), 0.125, 1e-12); // (2 * 0.25)^3
  EXPECT_TRUE(test::isApprox(o.pose.translation(), Eigen::Vector3d(-1, 0, 0)));
}

TEST(ObjectLoader, MeshWithoutAnyMassTellsToPassMass)
{
  TempDir dir;
  const std::string mesh = dir.write("box.stl.obj", objCube(1.0));
  expectLoadError([&] { loadObject(mesh); }, { "--mass" }, mesh);
  ObjectLoadOptions opts;
  opts.mass = 0.2;
  EXPECT_DOUBLE_EQ(loadObject(mesh, opts).mass, 0.2);
}

TEST(ObjectLoader, BadMassIsRejected)
{
  TempDir dir;
  const std::string mesh = dir.write("box.obj", objCube(1.0));
  for (const double bad : { 0.0, -1.0, std::nan("") })
  {
    ObjectLoadOptions opts;
    opts.mass = bad;
    expectLoadError([&] { loadObject(mesh, opts); }, { "mass must be > 0 kg" }, mesh);
  }
  const std::string zero =
    dir.write("zero.object.yaml", "graspbox_object: 1\nmesh: box.obj\nmass: 0\n");
  expectLoadError([&] { loadObject(zero); }, { "mass must be > 0 kg" }, zero);
  const std::string nan =
    dir.write("nan.object.yaml", "graspbox_object: 1\nmesh: box.obj\nmass: .nan\n");
  expectLoadError([&] { loadObject(nan); }, { "mass" }, nan);
  const std::string text =
    dir.write("text.object.yaml", "graspbox_object: 1\nmesh: box.obj\nmass: heavy\n");
  expectLoadError([&] { loadObject(text); }, { "'mass'", "number" }, text);
}

TEST(ObjectLoader, SidecarErrors)
{
  TempDir dir;
  dir.write("box.obj", objCube(1.0));
  const std::string broken =
    dir.write("broken.object.yaml", "graspbox_object: 1\nmesh: [box.obj\n");
  expectLoadError([&] { loadObject(broken); }, { "malformed YAML", "line" }, broken);
  const std::string noMesh = dir.write("nomesh.object.yaml", "graspbox_object: 1\nmass: 1\n");
  expectLoadError([&] { loadObject(noMesh); }, { "mesh" }, noMesh);
  const std::string absent =
    dir.write("absent.object.yaml", "graspbox_object: 1\nmesh: nope.obj\nmass: 1\n");
  expectLoadError([&] { loadObject(absent); }, { "nope.obj", "not found" }, absent);
  const std::string version =
    dir.write("v2.object.yaml", "graspbox_object: 2\nmesh: box.obj\nmass: 1\n");
  expectLoadError([&] { loadObject(version); }, { "version" }, version);
  const std::string plane = dir.write("plane.object.yaml",
    "graspbox_object: 1\nmesh: box.obj\nmass: 1\nsplit_planes:\n  - {normal: [0, 0, 0], offset: "
    "1}\n");
  expectLoadError([&] { loadObject(plane); }, { "split_planes[0]", "normal" }, plane);
  const std::string pose = dir.write(
    "pose.object.yaml", "graspbox_object: 1\nmesh: box.obj\nmass: 1\npose: {position: [1, 2]}\n");
  expectLoadError([&] { loadObject(pose); }, { "pose.position", "3 numbers" }, pose);
  const std::string scale =
    dir.write("scale.object.yaml", "graspbox_object: 1\nmesh: box.obj\nmass: 1\nunit_scale: -1\n");
  expectLoadError([&] { loadObject(scale); }, { "unit scale" }, scale);
}

TEST(ObjectLoader, UnknownKeysWarn)
{
  TempDir dir;
  dir.write("box.obj", objCube(1.0));
  const std::string side = dir.write("box2.object.yaml",
    "graspbox_object: 1\nmesh: box.obj\nmass: 1\ncolour: red\npose: {position: [0, 0, 0], spin: "
    "3}\n");
  LogCapture logs;
  const ObjectModel o = loadObject(side);
  EXPECT_DOUBLE_EQ(o.mass, 1.0);
  EXPECT_TRUE(logs.contains("colour"));
  EXPECT_TRUE(logs.contains("pose.spin"));
}

TEST(ObjectLoader, FlatOrEmptyMeshIsAnErrorNamingTheMesh)
{
  TempDir dir;
  const std::string flat =
    dir.write("flat.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n");
  ObjectLoadOptions opts;
  opts.mass = 1.0;
  expectLoadError([&] { loadObject(flat, opts); }, { "flat.obj", "coplanar" });
  const std::string empty = dir.write("empty.obj", "");
  expectLoadError([&] { loadObject(empty, opts); }, { "empty.obj" }, empty);
  expectLoadError([&] { loadObject(dir.path("none.obj"), opts); }, { "no such file" });
}

TEST(ObjectLoader, OneLinkUrdfUsesVisualMeshOriginAndInertialMass)
{
  TempDir dir;
  dir.write("meshes/visual.obj", objCube(0.1));
  dir.write("meshes/collision.obj", objCube(0.5)); // must not be used
  const std::string urdf = dir.write("can.urdf", R"(<robot name="can">
  <link name="base_link">
    <visual><origin xyz="-0.05 -0.05 0"/><geometry><mesh filename="meshes/visual.obj"/></geometry></visual>
    <collision><geometry><mesh filename="meshes/collision.obj"/></geometry></collision>
    <inertial><mass value="0.349"/><inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/></inertial>
  </link>
</robot>)");
  const ObjectModel o = loadObject(urdf);
  EXPECT_EQ(o.name, "can");
  EXPECT_DOUBLE_EQ(o.mass, 0.349);
  // assimp reads coordinates as float: 0.1 is exact only to ~1e-8.
  EXPECT_NEAR(volume(o), 1e-3, 1e-9);
  EXPECT_TRUE(test::isApprox(o.mesh.bounds().min(), Eigen::Vector3d(-0.05, -0.05, 0), 1e-8));
  EXPECT_TRUE(test::isApprox(o.mesh.bounds().max(), Eigen::Vector3d(0.05, 0.05, 0.1), 1e-8));
  // A sidecar pointing at the URDF overrides its mass.
  const std::string side =
    dir.write("light_can.object.yaml", "graspbox_object: 1\nmesh: can.urdf\nmass: 0.1\n");
  EXPECT_DOUBLE_EQ(loadObject(side).mass, 0.1);
}

TEST(ObjectLoader, UrdfWithoutMassOrWithTwoLinks)
{
  TempDir dir;
  const std::string noMass = dir.write("box.urdf", R"(<robot name="b">
  <link name="l"><visual><geometry><box size="0.1 0.2 0.3"/></geometry></visual></link></robot>)");
  expectLoadError([&] { loadObject(noMass); }, { "--mass" }, noMass);
  ObjectLoadOptions opts;
  opts.mass = 0.3;
  const ObjectModel box = loadObject(noMass, opts);
  EXPECT_NEAR(volume(box), 0.1 * 0.2 * 0.3, 1e-12); // a tessellated primitive
  const std::string two = dir.write("two.urdf", R"(<robot name="t">
  <link name="a"><visual><geometry><box size="1 1 1"/></geometry></visual></link><link name="b"/>
  <joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint></robot>)");
  expectLoadError([&] { loadObject(two, opts); }, { "exactly one link" }, two);
}

TEST(ObjectLoader, RecognisesSidecarNames)
{
  EXPECT_TRUE(isObjectSidecarName("a/vase.object.yaml"));
  EXPECT_TRUE(isObjectSidecarName("vase.YML"));
  EXPECT_FALSE(isObjectSidecarName("vase.stl"));
  EXPECT_FALSE(isObjectSidecarName("vase.urdf"));
}
