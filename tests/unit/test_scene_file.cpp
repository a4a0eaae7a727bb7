// Scene files: saving writes what loading reads (every field, paths relative to the new file), and
// a save that cannot be written throws and leaves nothing behind.
#include "TestSupport.h"
#include "io/SceneFile.h"
#include "util/Error.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

using namespace graspbox;
namespace fs = std::filesystem;

namespace
{

std::string readText(const std::string& file)
{
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void expectSameScene(const SceneDescription& a, const SceneDescription& b)
{
  EXPECT_EQ(a.robotFile, b.robotFile);
  EXPECT_EQ(a.handFile, b.handFile);
  EXPECT_EQ(a.environmentFiles, b.environmentFiles);
  EXPECT_EQ(a.objectFile, b.objectFile);
  EXPECT_EQ(a.initialPosture, b.initialPosture);
  EXPECT_EQ(a.supportLink, b.supportLink);
  ASSERT_EQ(a.supportSpot.has_value(), b.supportSpot.has_value());
  if (a.supportSpot)
    EXPECT_EQ(*a.supportSpot, *b.supportSpot);
}

} // namespace

TEST(SceneFile, SaveThenLoadGivesEveryFieldBack)
{
  test::TempDir dir;
  SceneDescription scene;
  scene.robotFile = dir.write("models/arm hand.urdf", "<robot name='r'/>");
  scene.handFile = dir.write("models/hand.yaml", "graspbox_hand: 1\n");
  scene.environmentFiles = { dir.write("env/table.urdf", "<robot name='t'/>"),
    dir.write("env/shelf #2.urdf", "<robot name='s'/>") };
  scene.objectFile = dir.write("objects/mug.object.yaml", "mesh: mug.stl\n");
  // numbers whose shortest decimal needs all 17 digits, a negative one, and zero
  scene.initialPosture = { { "r_elbow", 0.1 + 0.2 }, { "r_shoulder", -1.0 / 3.0 },
    { "r_wrist", M_PI / 2 }, { "zero", 0.0 } };
  scene.supportLink = "shelf: top";
  scene.supportSpot = Eigen::Vector2d(0.1 + 0.7, -1.0 / 7.0);

  const std::string file = dir.path("scenes/my.scene.yaml");
  fs::create_directories(dir.path("scenes"));
  saveSceneFile(scene, file);
  const std::string text = readText(file);
  // paths relative to the scene file's folder
  EXPECT_NE(text.find("robot: ../models/arm hand.urdf\n"), std::string::npos) << text;
  EXPECT_NE(text.find("hand: ../models/hand.yaml\n"), std::string::npos) << text;
  EXPECT_NE(text.find("object: ../objects/mug.object.yaml\n"), std::string::npos) << text;
  EXPECT_EQ(text.find(dir.path()), std::string::npos) << "an absolute path was written:\n" << text;

  const SceneDescription back = loadSceneFile(file);
  expectSameScene(back, scene);
  EXPECT_EQ(back.sourceFile, file);
  EXPECT_EQ(back.initialPosture.at("r_elbow"), 0.1 + 0.2);
  EXPECT_EQ(back.initialPosture.at("r_shoulder"), -1.0 / 3.0);

  // saving what was loaded gives the same text again
  saveSceneFile(back, dir.path("scenes/again.scene.yaml"));
  EXPECT_EQ(readText(dir.path("scenes/again.scene.yaml")), text);
}

TEST(SceneFile, OptionalKeysAreLeftOutWhenEmpty)
{
  test::TempDir dir;
  SceneDescription scene;
  scene.robotFile = dir.write("robot.urdf", "<robot name='r'/>");
  saveSceneFile(scene, dir.path("bare.scene.yaml"));
  const std::string text = readText(dir.path("bare.scene.yaml"));
  EXPECT_NE(text.find("\ngraspbox_scene: 1\nrobot: robot.urdf\n"), std::string::npos) << text;
  for (const char* key : { "hand:", "environment:", "object:", "initial_posture:", "support:" })
    EXPECT_EQ(text.find(key), std::string::npos) << key << " in\n" << text;
  const SceneDescription back = loadSceneFile(dir.path("bare.scene.yaml"));
  expectSameScene(back, scene);
}

TEST(SceneFile, TheBuiltInScenesSurviveASaveElsewhere)
{
  test::TempDir dir;
  for (const char* name : { "default.scene.yaml", "table_edge.scene.yaml" })
  {
    const SceneDescription original = loadSceneFile(test::resources() + "/scenes/" + name);
    const std::string file = dir.path(std::string("deep/er/") + name);
    fs::create_directories(fs::path(file).parent_path());
    saveSceneFile(original, file);
    expectSameScene(loadSceneFile(file), original);
  }
}

TEST(SceneFile, SaveRefusesWhatCannotBeReadBackAndLeavesNothingBehind)
{
  test::TempDir dir;
  SceneDescription scene;
  EXPECT_THROW(saveSceneFile(scene, dir.path("a.scene.yaml")), InvalidArgument); // no robot
  scene.robotFile = dir.write("robot.urdf", "<robot name='r'/>");
  scene.initialPosture["j"] = std::nan("");
  EXPECT_THROW(saveSceneFile(scene, dir.path("a.scene.yaml")), InvalidArgument);
  scene.initialPosture.clear();
  scene.supportSpot = Eigen::Vector2d(0.5, INFINITY);
  EXPECT_THROW(saveSceneFile(scene, dir.path("a.scene.yaml")), InvalidArgument);
  scene.supportSpot.reset();
  EXPECT_FALSE(fs::exists(dir.path("a.scene.yaml")));

  try
  {
    saveSceneFile(scene, dir.path("no/such/folder/a.scene.yaml"));
    ADD_FAILURE() << "saved into a missing folder";
  }
  catch (const Error& e)
  {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(dir.path("no/such/folder/a.scene.yaml") + ": cannot write: ", 0), 0u)
      << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path()))
    ++entries;
  EXPECT_EQ(entries, 1u) << "only robot.urdf";
}

TEST(SceneFile, TheObjectsPoseMassAndUnitsSurviveASave)
{
  test::TempDir dir;
  SceneDescription scene;
  scene.robotFile = dir.write("robot.urdf", "<robot name='r'/>");
  scene.objectFile = dir.write("objects/mug.object.yaml", "mesh: mug.stl\n");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(0.1 + 0.2, -1.0 / 3.0, 0.75);
  scene.objectPose = pose;
  scene.objectMass = 0.37;
  scene.objectUnitScale = 0.001;
  saveSceneFile(scene, dir.path("a.scene.yaml"));
  const std::string text = readText(dir.path("a.scene.yaml"));
  EXPECT_NE(text.find("object:\n  file: objects/mug.object.yaml\n  pose: {xyz: [0.30000000000000004"),
    std::string::npos)
    << text;
  const SceneDescription back = loadSceneFile(dir.path("a.scene.yaml"));
  expectSameScene(back, scene);
  ASSERT_TRUE(back.objectPose.has_value());
  EXPECT_EQ(back.objectPose->translation(), pose.translation()); // shortest exact decimals
  EXPECT_TRUE(back.objectPose->linear().isApprox(pose.linear(), 1e-15));
  EXPECT_EQ(back.objectMass, 0.37);
  EXPECT_EQ(back.objectUnitScale, 0.001);

  // Only a pose: the map, without mass and units.
  scene.objectMass.reset();
  scene.objectUnitScale.reset();
  saveSceneFile(scene, dir.path("b.scene.yaml"));
  const SceneDescription b = loadSceneFile(dir.path("b.scene.yaml"));
  EXPECT_TRUE(b.objectPose.has_value());
  EXPECT_FALSE(b.objectMass || b.objectUnitScale);
  scene.objectMass = -1.0;
  EXPECT_THROW(saveSceneFile(scene, dir.path("c.scene.yaml")), InvalidArgument);
  EXPECT_FALSE(fs::exists(dir.path("c.scene.yaml")));
}

TEST(SceneFile, BadObjectKeysAreClearErrors)
{
  test::TempDir dir;
  dir.write("robot.urdf", "<robot name='r'/>");
  dir.write("mug.object.yaml", "mesh: mug.stl\n");
  const std::pair<const char*, const char*> cases[] = {
    { "object: {pose: {xyz: [0, 0, 0]}}", "'object' must be an object file or a map" },
    { "object: {file: mug.object.yaml, mass: 0}", "'object.mass' must be a number > 0" },
    { "object: {file: mug.object.yaml, unit_scale: -2}", "'object.unit_scale' must be a number > 0" },
    { "object: {file: mug.object.yaml, mass: .nan}", "'object.mass' must be a number > 0" },
    { "object: {file: mug.object.yaml, pose: {xyz: [0, 0]}}", "'object.pose.xyz' must be 3 numbers" },
    { "object: {file: nope.object.yaml}", "'object.file' names a missing file" },
  };
  for (const auto& [line, fault] : cases)
  {
    const std::string file = dir.write("s.scene.yaml", std::string("graspbox_scene: 1\nrobot: robot.urdf\n") + line + "\n");
    try
    {
      loadSceneFile(file);
      ADD_FAILURE() << line << ": no error";
    }
    catch (const LoadError& e)
    {
      EXPECT_NE(std::string(e.what()).find(fault), std::string::npos) << line << ": " << e.what();
      EXPECT_EQ(std::string(e.what()).rfind(file, 0), 0u) << e.what();
    }
  }
}
