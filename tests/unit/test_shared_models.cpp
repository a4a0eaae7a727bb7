// The public models in ../shared/models: robots load with all their joints, the YCB objects with
// their masses and a boundary-free surface whose volume agrees with the V-HACD collision mesh,
// and every broken STL fixture gives a clear error or a correct mesh.
#include "TestSupport.h"
#include "geometry/ObjectSplitter.h"
#include "io/MeshLoader.h"
#include "io/ObjectLoader.h"
#include "io/UrdfLoader.h"
#include "search/GraspSearch.h"
#include "util/Error.h"
#include "util/Log.h"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <map>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace graspbox;

namespace
{

// The YCB objects keep the loader's warnings (absent texture_map.jpg) out of the test output.
class QuietLog
{
public:
  QuietLog()
    : previous_(log::setSink([](log::Level, const std::string&) {}))
  {
  }
  ~QuietLog()
  {
    log::setSink(previous_);
  }

private:
  log::Sink previous_;
};

int countJoints(const RobotModel& r, JointType type)
{
  int n = 0;
  for (const Joint& j : r.joints())
    n += j.type == type;
  return n;
}

// Every mesh geometry has triangles and finite vertices; limits are ordered.
void expectSaneRobot(const RobotModel& r)
{
  for (const Link& l : r.links())
    for (const auto* list : { &l.visuals, &l.collisions })
      for (const Geometry& g : *list)
        if (g.kind == Geometry::Kind::Mesh)
        {
          ASSERT_TRUE(g.mesh) << l.name;
          EXPECT_FALSE(g.mesh->empty()) << g.meshFile;
          EXPECT_TRUE(g.mesh->allFinite()) << g.meshFile;
          EXPECT_TRUE(fs::is_regular_file(g.meshFile)) << g.meshFile;
        }
  for (const Joint& j : r.joints())
    if (j.movable())
    {
      EXPECT_LT(j.lower, j.upper) << j.name;
      EXPECT_NEAR(j.axis.norm(), 1.0, 1e-12) << j.name;
    }
}

} // namespace

TEST(SharedModels, Iiwa7HasSevenRevoluteJointsAndOneFixed)
{
  GRASPBOX_REQUIRE_SHARED(shared);
  QuietLog quiet;
  const RobotModel r = loadUrdf(shared + "/models/robots/dex-urdf/robots/arms/iiwa7/iiwa7.urdf");
  EXPECT_EQ(countJoints(r, JointType::Revolute), 7);
  EXPECT_EQ(countJoints(r, JointType::Fixed), 1);
  EXPECT_EQ(r.dof(), 7);
  EXPECT_EQ(r.link(r.rootLink()).name, "link_0");
  for (int k = 1; k <= 7; ++k)
    EXPECT_GE(r.jointIndex("A" + std::to_string(k)), 0) << k;
  // As written in the file.
  const Joint& a1 = r.joint(r.jointIndex("A1"));
  EXPECT_DOUBLE_EQ(a1.lower, -2.96705972839);
  EXPECT_DOUBLE_EQ(a1.upper, 2.96705972839);
  EXPECT_DOUBLE_EQ(a1.velocity, 1.71042266695);
  EXPECT_DOUBLE_EQ(a1.effort, 200.0);
  EXPECT_TRUE(test::isApprox(a1.origin.translation(), Eigen::Vector3d(0, 0, 0.1475)));
  const Joint& a2 = r.joint(r.jointIndex("A2"));
  EXPECT_TRUE(test::isApprox(a2.axis, Eigen::Vector3d::UnitY()));
  EXPECT_DOUBLE_EQ(r.link(r.linkIndex("link_0")).mass, 4.855658);
  expectSaneRobot(r);
}

TEST(SharedModels, AllegroHasSixteenRevoluteJoints)
{
  GRASPBOX_REQUIRE_SHARED(shared);
  QuietLog quiet;
  const RobotModel r =
    loadUrdf(shared + "/models/robots/dex-urdf/robots/hands/allegro_hand/allegro_hand_right.urdf");
  EXPECT_EQ(countJoints(r, JointType::Revolute), 16);
  EXPECT_EQ(r.dof(), 16);
  for (int k = 12; k <= 15; ++k) // the thumb
    EXPECT_GE(r.jointIndex("joint_" + std::to_string(k) + ".0"), 0) << k;
  expectSaneRobot(r);
}

TEST(SharedModels, BarrettHasEightRevoluteJoints)
{
  GRASPBOX_REQUIRE_SHARED(shared);
  QuietLog quiet;
  const RobotModel r =
    loadUrdf(shared + "/models/robots/dex-urdf/robots/hands/barrett_hand/bhand_model.urdf");
  EXPECT_EQ(countJoints(r, JointType::Revolute), 8);
  EXPECT_EQ(r.dof(), 8);
  EXPECT_EQ(r.independentVariables().size(), 8u); // no <mimic> in this URDF
  expectSaneRobot(r);
}

TEST(SharedModels, YcbObjectsLoadWithTheirMassesAndABoundaryFreeSurface)
{
  GRASPBOX_REQUIRE_SHARED(shared);
  QuietLog quiet;
  struct Ycb
  {
    const char* name;
    const char* folder;
    double mass;
    bool concave; // V-HACD fills the cavity, so its volume is larger
  };
  const std::vector<Ycb> objects{ { "mustard_bottle", "006_mustard_bottle", 0.603, false },
    { "cracker_box", "003_cracker_box", 0.411, false },
    { "sugar_box", "004_sugar_box", 0.514, false },
    { "gelatin_box", "009_gelatin_box", 0.097, false },
    { "tomato_soup_can", "005_tomato_soup_can", 0.349, false },
    { "banana", "011_banana", 0.066, false }, { "mug", "025_mug", 0.118, true },
    { "power_drill", "035_power_drill", 0.895, false },
    { "scissors", "037_scissors", 0.082, false }, { "bowl", "024_bowl", 0.147, true } };
  const std::string dir = shared + "/models/objects/ycb/ycb/";
  for (const Ycb& y : objects)
  {
    SCOPED_TRACE(y.name);
    const ObjectModel o = loadObject(dir + y.name + ".urdf");
    EXPECT_EQ(o.name, y.name);
    EXPECT_DOUBLE_EQ(o.mass, y.mass);
    // 16k triangles minus the few zero-area ones the scans contain.
    EXPECT_GE(o.mesh.triangleCount(), 16384u - 8u);
    EXPECT_LE(o.mesh.triangleCount(), 16384u);
    const EdgeReport edges = checkEdges(o.mesh);
    EXPECT_TRUE(edges.boundaryFree()) << edges.boundaryEdges << " open edges";
    EXPECT_LE(edges.nonManifoldEdges, 3u);
    EXPECT_EQ(isClosed(o.mesh), edges.nonManifoldEdges == 0);
    const MassProperties mp = computeMassProperties(o.mesh);
    ASSERT_TRUE(std::isfinite(mp.volume));
    EXPECT_GT(mp.volume, 0.0);
    EXPECT_LT(mp.volume, o.mesh.bounds().volume());
    // Second method: the V-HACD convex pieces (collision mesh) enclose about the same volume.
    const Mesh hull = loadMesh(dir + y.folder + "/google_16k/textured_vhacd.stl");
    const double hullVolume = computeMassProperties(hull).volume;
    if (y.concave)
      EXPECT_LT(mp.volume, hullVolume);
    else
      EXPECT_NEAR(mp.volume / hullVolume, 1.0, 0.1);
  }
}

TEST(SharedModels, GearwheelAsciiAndBinaryAgree)
{
  GRASPBOX_REQUIRE_SHARED(shared);
  const std::string dir = shared + "/models/meshes/stl-models/objects/";
  const Mesh a = loadMesh(dir + "gearwheel.ascii.stl");
  const Mesh b = loadMesh(dir + "gearwheel.bin.stl");
  EXPECT_EQ(a.triangleCount(), b.triangleCount());
  EXPECT_EQ(a.vertices.size(), b.vertices.size());
  const MassProperties ma = computeMassProperties(a), mb = computeMassProperties(b);
  EXPECT_TRUE(ma.closed);
  EXPECT_TRUE(mb.closed);
  EXPECT_GT(ma.volume, 0.0);
  EXPECT_NEAR(ma.volume, mb.volume, 1e-6 * ma.volume);
  EXPECT_NEAR(ma.area, mb.area, 1e-5 * ma.area);
}

TEST(SharedModels, BrokenStlFixturesGiveAClearErrorOrACorrectMesh)
{
  GRASPBOX_REQUIRE_SHARED(shared);
  QuietLog quiet;
  const std::string dir = shared + "/models/meshes/stl-models/broken/";
  // Read from the files: the fixtures are variants of the unit right tetrahedron (area
  // 1.5 + sqrt(3)/2, volume 1/6), one face of it, or a 100-unit cube; -1 where an error is right.
  const double tetraArea = 1.5 + std::sqrt(3.0) / 2.0;
  struct Expect
  {
    int triangles; // -1: must be a LoadError
    double area;
    double volume; // NaN: not a solid
  };
  const double open = std::nan("");
  const std::map<std::string, Expect> known{ { "empty.stl", { -1, 0, 0 } },
    { "fourVertices.ascii.stl", { -1, 0, 0 } }, { "quad.ascii.stl", { -1, 0, 0 } },
    { "twoVertices.ascii.stl", { -1, 0, 0 } }, { "missingNormal.ascii.stl", { -1, 0, 0 } },
    { "incorrectFaceCounter.bin.stl", { -1, 0, 0 } },
    { "missingEndsolid.ascii.stl", { 4, tetraArea, 1.0 / 6.0 } },
    { "notANumberNormal.ascii.stl", { 4, tetraArea, 1.0 / 6.0 } },
    { "solidNameMismatch.ascii.stl", { 4, tetraArea, 1.0 / 6.0 } },
    { "wrongNormal.ascii.stl", { 4, tetraArea, 1.0 / 6.0 } },
    { "wrongNormals.ascii.stl", { 4, tetraArea, 1.0 / 6.0 } },
    { "missingFace.ascii.stl", { 3, 1.5, open } }, { "singleFace.ascii.stl", { 1, 0.5, open } },
    { "wrongHeader.bin.stl", { 12, 60000.0, 1e6 } } };
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir))
  {
    const std::string file = entry.path().string();
    const std::string name = entry.path().filename().string();
    SCOPED_TRACE(name);
    ++files;
    const auto it = known.find(name);
    try
    {
      const Mesh m = loadMesh(file);
      // Whatever the file, a mesh that loads is finite.
      ASSERT_FALSE(m.empty());
      ASSERT_TRUE(m.allFinite());
      const double area = surfaceArea(m);
      ASSERT_TRUE(std::isfinite(area));
      EXPECT_GT(area, 0.0);
      ASSERT_NE(it, known.end()) << "new fixture: add its expectation";
      ASSERT_GE(it->second.triangles, 0) << "loaded, but should be an error";
      EXPECT_EQ(static_cast<int>(m.triangleCount()), it->second.triangles);
      EXPECT_NEAR(area, it->second.area, 1e-6 * it->second.area);
      if (std::isnan(it->second.volume))
        EXPECT_FALSE(checkEdges(m).boundaryFree());
      else
      {
        const MassProperties mp = computeMassProperties(m);
        EXPECT_TRUE(mp.closed);
        EXPECT_NEAR(mp.volume, it->second.volume, 1e-6 * it->second.volume);
      }
    }
    catch (const LoadError& e)
    {
      EXPECT_EQ(e.file(), file);
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
      if (it != known.end())
        EXPECT_EQ(it->second.triangles, -1) << "expected a mesh, got: " << e.what();
    }
  }
  EXPECT_EQ(files, static_cast<int>(known.size()));
}

TEST(SharedModels, TheAutomaticSplitNeverLeavesFewerApproachableFacesThanOneBox)
{
  // The banana's automatic split gives five boxes touching each other on 4-6 faces and the
  // scissors' three: fewer faces to approach than the single box of the whole object, so the
  // search takes that box (its six faces). Objects whose split adds faces keep it.
  GRASPBOX_REQUIRE_SHARED(shared);
  QuietLog quiet;
  const std::string dir = shared + "/models/objects/ycb/ycb/";
  for (const char* name : { "banana", "scissors", "power_drill", "mustard_bottle", "mug", "bowl",
         "cracker_box", "sugar_box", "gelatin_box", "tomato_soup_can" })
  {
    SCOPED_TRACE(name);
    const ObjectModel o = loadObject(dir + std::string(name) + ".urdf");
    const std::vector<ObjectConvexPolygon> used = objectOcps(o);
    EXPECT_GE(approachableFaces(used), 6);
    const std::string n = name;
    if (n == "banana" || n == "scissors")
    {
      // Measured: their splits leave 5 approachable faces; the whole object's box is used.
      ASSERT_EQ(used.size(), 1u);
      EXPECT_TRUE(used[0].e_o.isApprox(computeOcp(o.mesh).e_o, 1e-12));
    }
    if (n == "power_drill")
      EXPECT_EQ(used.size(), 5u); // its split has 10 approachable faces: kept
  }
  EXPECT_LT(approachableFaces(splitAutomatically(loadObject(dir + "banana.urdf").mesh)), 6);
}
