// UrdfLoader and package paths: small URDFs written into a temp folder, checked against the
// values written; resolution rules; every error path names the file and the fault.
#include "TestSupport.h"
#include "io/PackagePath.h"
#include "io/UrdfLoader.h"
#include "util/Error.h"
#include "util/Log.h"

#include <cmath>
#include <cstdlib>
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

// Sets an environment variable for the scope; restores the old value.
class ScopedEnv
{
public:
  ScopedEnv(const char* name, const std::string& value)
    : name_(name)
  {
    if (const char* old = std::getenv(name))
      old_ = old, had_ = true;
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv()
  {
    if (had_)
      ::setenv(name_, old_.c_str(), 1);
    else
      ::unsetenv(name_);
  }

private:
  const char* name_;
  std::string old_;
  bool had_ = false;
};

using graspbox::test::LogCapture;

const char* kTetraObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

std::string robot(const std::string& body)
{
  return "<?xml version=\"1.0\"?>\n<robot name=\"test_robot\">\n" + body + "</robot>\n";
}

// Runs `f`, expects a LoadError for `file` whose fault contains every one of `parts`.
template<typename F>
void expectLoadError(F f, const std::string& file, const std::vector<std::string>& parts)
{
  try
  {
    f();
    ADD_FAILURE() << "no LoadError";
  }
  catch (const LoadError& e)
  {
    EXPECT_EQ(e.file(), file) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    for (const std::string& p : parts)
      EXPECT_NE(e.fault().find(p), std::string::npos) << "'" << p << "' not in: " << e.what();
  }
}

const char* kArm = R"(
  <material name="red"><color rgba="1 0 0 1"/></material>
  <link name="base">
    <inertial><mass value="2.5"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <visual><origin xyz="0 0 0.05"/><geometry><box size="0.1 0.2 0.3"/></geometry>
      <material name="red"/></visual>
    <visual><geometry><sphere radius="0.04"/></geometry>
      <material name="green"><color rgba="0 1 0 0.5"/></material></visual>
    <collision><geometry><cylinder radius="0.05" length="0.4"/></geometry></collision>
  </link>
  <link name="l1"/>
  <link name="l2"/>
  <link name="l3"/>
  <link name="l4"/>
  <link name="l5"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0.1 0.2 0.3" rpy="0 0 1.5707963267948966"/>
    <axis xyz="0 0 2"/>
    <limit lower="-1" upper="2" velocity="3" effort="4"/>
  </joint>
  <joint name="j2" type="prismatic">
    <parent link="l1"/><child link="l2"/>
    <axis xyz="1 1 0"/>
    <limit lower="0" upper="0.25" velocity="0.5" effort="100"/>
  </joint>
  <joint name="j3" type="continuous">
    <parent link="l2"/><child link="l3"/>
    <origin rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 1 0"/>
    <limit velocity="6" effort="7"/>
  </joint>
  <joint name="j4" type="fixed">
    <parent link="l3"/><child link="l4"/><origin xyz="0 0 1"/>
  </joint>
  <joint name="j5" type="revolute">
    <parent link="l1"/><child link="l5"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" velocity="1" effort="1"/>
    <mimic joint="j1" multiplier="-2" offset="0.5"/>
  </joint>
)";

} // namespace

TEST(UrdfLoader, JointsLimitsAxesOriginsAndMimicAsWritten)
{
  TempDir dir;
  const RobotModel r = loadUrdf(dir.write("arm.urdf", robot(kArm)));
  EXPECT_EQ(r.name(), "test_robot");
  ASSERT_EQ(r.links().size(), 6u);
  ASSERT_EQ(r.joints().size(), 5u);
  EXPECT_EQ(r.dof(), 4);                          // j1, j2, j3, j5
  EXPECT_EQ(r.independentVariables().size(), 3u); // j5 follows j1
  EXPECT_EQ(r.link(r.rootLink()).name, "base");

  const Joint& j1 = r.joint(r.jointIndex("j1"));
  EXPECT_EQ(j1.type, JointType::Revolute);
  EXPECT_EQ(r.link(j1.parentLink).name, "base");
  EXPECT_EQ(r.link(j1.childLink).name, "l1");
  EXPECT_TRUE(test::isApprox(j1.origin.translation(), Eigen::Vector3d(0.1, 0.2, 0.3)));
  // yaw pi/2: x -> y
  EXPECT_TRUE(
    test::isApprox(j1.origin.linear() * Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(test::isApprox(j1.axis, Eigen::Vector3d::UnitZ())); // normalised from (0,0,2)
  EXPECT_DOUBLE_EQ(j1.lower, -1.0);
  EXPECT_DOUBLE_EQ(j1.upper, 2.0);
  EXPECT_DOUBLE_EQ(j1.velocity, 3.0);
  EXPECT_DOUBLE_EQ(j1.effort, 4.0);
  EXPECT_FALSE(j1.isMimic());

  const Joint& j2 = r.joint(r.jointIndex("j2"));
  EXPECT_EQ(j2.type, JointType::Prismatic);
  EXPECT_TRUE(test::isApprox(j2.axis, Eigen::Vector3d(1, 1, 0) / std::sqrt(2.0)));
  EXPECT_DOUBLE_EQ(j2.upper, 0.25);
  EXPECT_TRUE(j2.origin.isApprox(Eigen::Isometry3d::Identity()));

  const Joint& j3 = r.joint(r.jointIndex("j3"));
  EXPECT_EQ(j3.type, JointType::Continuous);
  EXPECT_DOUBLE_EQ(j3.lower, -M_PI);
  EXPECT_DOUBLE_EQ(j3.upper, M_PI);
  EXPECT_DOUBLE_EQ(j3.velocity, 6.0);
  // roll pi/2: y -> z
  EXPECT_TRUE(
    test::isApprox(j3.origin.linear() * Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()));

  const Joint& j4 = r.joint(r.jointIndex("j4"));
  EXPECT_EQ(j4.type, JointType::Fixed);
  EXPECT_EQ(j4.variable, -1);
  EXPECT_TRUE(test::isApprox(j4.origin.translation(), Eigen::Vector3d(0, 0, 1)));

  const Joint& j5 = r.joint(r.jointIndex("j5"));
  EXPECT_TRUE(j5.isMimic());
  EXPECT_EQ(j5.mimicJoint, r.jointIndex("j1"));
  EXPECT_DOUBLE_EQ(j5.mimicMultiplier, -2.0);
  EXPECT_DOUBLE_EQ(j5.mimicOffset, 0.5);
  // The mimic relation in action: q5 = -2 q1 + 0.5.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(r.dof());
  q[j1.variable] = 0.75;
  r.applyMimic(q);
  EXPECT_DOUBLE_EQ(q[j5.variable], -1.0);
}

TEST(UrdfLoader, LinkGeometryMaterialsAndMass)
{
  TempDir dir;
  const RobotModel r = loadUrdf(dir.write("arm.urdf", robot(kArm)));
  const Link& base = r.link(r.linkIndex("base"));
  EXPECT_DOUBLE_EQ(base.mass, 2.5);
  ASSERT_EQ(base.visuals.size(), 2u);
  ASSERT_EQ(base.collisions.size(), 1u);
  const Geometry& box = base.visuals[0];
  EXPECT_EQ(box.kind, Geometry::Kind::Box);
  EXPECT_TRUE(test::isApprox(box.size, Eigen::Vector3d(0.1, 0.2, 0.3)));
  EXPECT_TRUE(test::isApprox(box.origin.translation(), Eigen::Vector3d(0, 0, 0.05)));
  EXPECT_TRUE(test::isApprox(box.rgba, Eigen::Vector4d(1, 0, 0, 1))); // by name from <robot>
  const Geometry& sphere = base.visuals[1];
  EXPECT_EQ(sphere.kind, Geometry::Kind::Sphere);
  EXPECT_DOUBLE_EQ(sphere.radius, 0.04);
  EXPECT_TRUE(test::isApprox(sphere.rgba, Eigen::Vector4d(0, 1, 0, 0.5)));
  const Geometry& cyl = base.collisions[0];
  EXPECT_EQ(cyl.kind, Geometry::Kind::Cylinder);
  EXPECT_DOUBLE_EQ(cyl.radius, 0.05);
  EXPECT_DOUBLE_EQ(cyl.length, 0.4);
  EXPECT_DOUBLE_EQ(r.link(r.linkIndex("l1")).mass, 0.0);
}

TEST(UrdfLoader, RelativeMeshPathsScaleAndOneLoadPerFile)
{
  TempDir dir;
  dir.write("robot/meshes/tetra.obj", kTetraObj);
  const std::string urdf = dir.write("robot/r.urdf", robot(R"(
  <link name="a">
    <visual><geometry><mesh filename="meshes/tetra.obj" scale="2 3 4"/></geometry></visual>
    <collision><geometry><mesh filename="meshes/tetra.obj" scale="2 3 4"/></geometry></collision>
    <collision><geometry><mesh filename="./meshes/../meshes/tetra.obj"/></geometry></collision>
  </link>)"));
  const RobotModel r = loadUrdf(urdf);
  const Link& a = r.link(0);
  ASSERT_EQ(a.visuals.size(), 1u);
  ASSERT_EQ(a.collisions.size(), 2u);
  const Geometry& v = a.visuals[0];
  EXPECT_EQ(v.kind, Geometry::Kind::Mesh);
  EXPECT_EQ(fs::path(v.meshFile), fs::path(dir.path("robot/meshes/tetra.obj")));
  ASSERT_TRUE(v.mesh);
  EXPECT_EQ(v.mesh->triangleCount(), 4u);
  EXPECT_TRUE(test::isApprox(v.mesh->bounds().max(), Eigen::Vector3d(2, 3, 4)));
  EXPECT_NEAR(computeMassProperties(*v.mesh).volume, 24.0 / 6.0, 1e-12); // det(scale) / 6
  // Same file and scale: the same mesh object; unscaled: another one, of the file's size.
  EXPECT_EQ(a.collisions[0].mesh.get(), v.mesh.get());
  EXPECT_NE(a.collisions[1].mesh.get(), v.mesh.get());
  EXPECT_TRUE(test::isApprox(a.collisions[1].mesh->bounds().max(), Eigen::Vector3d(1, 1, 1)));
}

TEST(UrdfLoader, NegativeScaleMirrorsAndKeepsOutwardWinding)
{
  TempDir dir;
  dir.write("tetra.obj", kTetraObj);
  const RobotModel r = loadUrdf(dir.write("r.urdf", robot(R"(
  <link name="a"><visual><geometry><mesh filename="tetra.obj" scale="-1 1 1"/></geometry></visual></link>)")));
  const Mesh& m = *r.link(0).visuals[0].mesh;
  EXPECT_TRUE(test::isApprox(m.bounds().min(), Eigen::Vector3d(-1, 0, 0)));
  // Signed volume (no sign fix): outward winding survives the mirror.
  double signedVolume = 0.0;
  for (const Eigen::Vector3i& t : m.triangles)
    signedVolume += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6.0;
  EXPECT_NEAR(signedVolume, 1.0 / 6.0, 1e-12);
}

TEST(UrdfLoader, PackageUrisResolveThroughOptionsAndRosPackagePath)
{
  TempDir dir;
  dir.write("ws/src/my_robot/meshes/tetra.obj", kTetraObj);
  const std::string body = robot(R"(
  <link name="a"><visual><geometry><mesh filename="package://my_robot/meshes/tetra.obj"/></geometry></visual></link>)");
  const std::string urdf = dir.write("elsewhere/r.urdf", body);
  const std::string expected = dir.path("ws/src/my_robot/meshes/tetra.obj");
  ScopedEnv clean("ROS_PACKAGE_PATH", "");

  UrdfLoadOptions viaParent;
  viaParent.packagePaths = { dir.path("nothing_here"), dir.path("ws/src") };
  EXPECT_EQ(loadUrdf(urdf, viaParent).link(0).visuals[0].meshFile, expected);

  UrdfLoadOptions viaPackageDir; // a folder that is the package itself
  viaPackageDir.packagePaths = { dir.path("ws/src/my_robot") };
  EXPECT_EQ(loadUrdf(urdf, viaPackageDir).link(0).visuals[0].meshFile, expected);

  {
    ScopedEnv env("ROS_PACKAGE_PATH", dir.path("nothing_here") + ":" + dir.path("ws/src"));
    EXPECT_EQ(loadUrdf(urdf).link(0).visuals[0].meshFile, expected);
    UrdfLoadOptions noEnv;
    noEnv.useRosPackagePath = false;
    expectLoadError(
      [&] { loadUrdf(urdf, noEnv); }, urdf, { "package 'my_robot'", "--package-path" });
  }
  expectLoadError([&] { loadUrdf(urdf); }, urdf, { "my_robot", "not found" });
}

TEST(UrdfLoader, FileUrisAndAbsolutePaths)
{
  TempDir dir;
  const std::string mesh = dir.write("with space/tetra.obj", kTetraObj);
  std::string uri = "file://" + mesh;
  uri.replace(uri.find(' '), 1, "%20");
  const RobotModel r = loadUrdf(dir.write("r.urdf",
    robot("<link name=\"a\"><visual><geometry><mesh filename=\"" + uri +
      "\"/></geometry></visual>"
      "<collision><geometry><mesh filename=\"" +
      mesh + "\"/></geometry></collision></link>")));
  EXPECT_EQ(r.link(0).visuals[0].meshFile, mesh);
  EXPECT_EQ(r.link(0).collisions[0].meshFile, mesh);
}

TEST(PackagePath, ResolutionRules)
{
  TempDir dir;
  fs::create_directories(dir.path("share/pkg_a"));
  const std::vector<std::string> sp{ dir.path("share") };
  EXPECT_EQ(
    resolveResourcePath("package://pkg_a/x/y.stl", "/base", sp), dir.path("share/pkg_a/x/y.stl"));
  EXPECT_EQ(resolveResourcePath("m/a.stl", "/base/dir", sp), "/base/dir/m/a.stl");
  EXPECT_EQ(resolveResourcePath("../a.stl", "/base/dir", sp), "/base/a.stl");
  EXPECT_EQ(resolveResourcePath("/abs/a.stl", "/base", sp), "/abs/a.stl");
  EXPECT_EQ(resolveResourcePath("file:///abs/b%2Bc.stl", "/base", sp), "/abs/b+c.stl");
  EXPECT_EQ(resolveResourcePath("file://rel/a.stl", "/base", sp), "/base/rel/a.stl");
  EXPECT_THROW(resolveResourcePath("package://pkg_b/a.stl", "/base", sp), InvalidArgument);
  EXPECT_THROW(resolveResourcePath("", "/base", sp), InvalidArgument);
}

TEST(PackagePath, SearchPathIsOptionsThenEnvironmentWithoutDuplicates)
{
  ScopedEnv env("ROS_PACKAGE_PATH", "/e1::/opt1:/e2");
  EXPECT_EQ(packageSearchPath({ "/opt1", "/opt2" }),
    (std::vector<std::string>{ "/opt1", "/opt2", "/e1", "/e2" }));
  EXPECT_EQ(packageSearchPath({ "/opt1" }, false), (std::vector<std::string>{ "/opt1" }));
}

TEST(UrdfLoader, MissingMeshNamesTheUrdfAndTheMesh)
{
  TempDir dir;
  const std::string urdf = dir.write("r.urdf", robot(R"(
  <link name="hand"><visual><geometry><mesh filename="meshes/absent_part.stl"/></geometry></visual></link>)"));
  expectLoadError([&] { loadUrdf(urdf); }, urdf, { "meshes/absent_part.stl", "not found", "hand" });
}

TEST(UrdfLoader, UnreadableMeshIsALoadErrorOfTheUrdf)
{
  TempDir dir;
  dir.write("bad.obj", "v 0 0 0\n");
  const std::string urdf = dir.write("r.urdf", robot(R"(
  <link name="a"><collision><geometry><mesh filename="bad.obj"/></geometry></collision></link>)"));
  expectLoadError([&] { loadUrdf(urdf); }, urdf, { "bad.obj" });
}

TEST(UrdfLoader, MalformedXmlReportsTheLine)
{
  TempDir dir;
  const std::string urdf = dir.write("bad.urdf",
    "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n  <link name=\"a\">\n  <link "
    "name=\"b\"/>\n</robot>\n");
  expectLoadError([&] { loadUrdf(urdf); }, urdf, { "malformed URDF", "line " });
  const std::string notRobot = dir.write("other.urdf", "<?xml version=\"1.0\"?>\n<sdf/>\n");
  expectLoadError([&] { loadUrdf(notRobot); }, notRobot, { "malformed URDF", "<robot>" });
  const std::string empty = dir.write("empty.urdf", "");
  expectLoadError([&] { loadUrdf(empty); }, empty, { "malformed URDF" });
}

TEST(UrdfLoader, SemanticErrorsFromUrdfdomAreCapturedNotPrinted)
{
  TempDir dir;
  // A joint naming a link that does not exist.
  const std::string urdf = dir.write("r.urdf", robot(R"(
  <link name="a"/>
  <joint name="j" type="fixed"><parent link="a"/><child link="ghost"/></joint>)"));
  testing::internal::CaptureStderr();
  expectLoadError([&] { loadUrdf(urdf); }, urdf, { "malformed URDF" });
  const std::string printed = testing::internal::GetCapturedStderr();
  EXPECT_EQ(printed.find("ghost"), std::string::npos) << printed;
}

TEST(UrdfLoader, FloatingAndPlanarJointsAreUnsupported)
{
  TempDir dir;
  for (const std::string type : { "floating", "planar" })
  {
    const std::string urdf = dir.write(type + ".urdf", robot(R"(
  <link name="a"/><link name="b"/>
  <joint name="free" type=")" + type + R"("><parent link="a"/><child link="b"/></joint>)"));
    expectLoadError([&] { loadUrdf(urdf); }, urdf, { "unsupported joint type", type, "free" });
  }
}

TEST(UrdfLoader, NonFiniteNumbersAreRejected)
{
  TempDir dir;
  const std::string nanOrigin = dir.write("nan.urdf", robot(R"(
  <link name="a"/><link name="b"/>
  <joint name="j" type="fixed"><parent link="a"/><child link="b"/><origin xyz="0 nan 0"/></joint>)"));
  expectLoadError(
    [&] { loadUrdf(nanOrigin); }, nanOrigin, { "non-finite", "nan", "joint 'j'", "xyz" });
  const std::string infLimit = dir.write("inf.urdf", robot(R"(
  <link name="a"/><link name="b"/>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/>
    <limit lower="-1" upper="inf" velocity="1" effort="1"/></joint>)"));
  expectLoadError([&] { loadUrdf(infLimit); }, infLimit, { "non-finite", "upper" });
  const std::string nanMass = dir.write("mass.urdf", robot(R"(
  <link name="a"><inertial><mass value="NaN"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>)"));
  expectLoadError([&] { loadUrdf(nanMass); }, nanMass, { "non-finite", "link 'a'" });
}

TEST(UrdfLoader, ZeroAxisAndInvertedLimitsAreRejected)
{
  TempDir dir;
  const std::string zero = dir.write("zero.urdf", robot(R"(
  <link name="a"/><link name="b"/>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 0"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/></joint>)"));
  expectLoadError([&] { loadUrdf(zero); }, zero, { "joint 'j'", "axis" });
  const std::string inverted = dir.write("inv.urdf", robot(R"(
  <link name="a"/><link name="b"/>
  <joint name="j" type="prismatic"><parent link="a"/><child link="b"/>
    <limit lower="1" upper="-1" velocity="1" effort="1"/></joint>)"));
  expectLoadError([&] { loadUrdf(inverted); }, inverted, { "joint 'j'", "lower limit" });
}

TEST(UrdfLoader, MimicOfUnknownJointAndMissingFile)
{
  TempDir dir;
  const std::string urdf = dir.write("m.urdf", robot(R"(
  <link name="a"/><link name="b"/>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/><mimic joint="nobody"/></joint>)"));
  expectLoadError([&] { loadUrdf(urdf); }, urdf, { "nobody" });
  const std::string absent = dir.path("absent.urdf");
  expectLoadError([&] { loadUrdf(absent); }, absent, { "no such file" });
}

TEST(UrdfLoader, AbsentTextureOnlyWarns)
{
  TempDir dir;
  LogCapture logs;
  const RobotModel r = loadUrdf(dir.write("t.urdf", robot(R"(
  <link name="a"><visual><geometry><box size="1 1 1"/></geometry>
    <material name="skin"><texture filename="textures/absent_skin.png"/></material></visual></link>)")));
  EXPECT_EQ(r.link(0).visuals.size(), 1u);
  EXPECT_TRUE(logs.contains("absent_skin.png"));
}
