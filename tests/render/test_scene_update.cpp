// GraspScene updates the overlays that only moved in place (the contacts of the next stepper event,
// a GRC following the palm): the same actors at new poses instead of new ones. Checked against a
// second way of getting there: a scene that showed other contacts or boxes first and was then
// given the final ones draws exactly the image of a scene built with the final ones only. Needs an
// X display (Xvfb in CI). Also: a robot shown in batches of actors (RobotReveal's steps) against
// one shown at once, and the polydata cache shared by the wizard's preview and the main view.
#include "io/UrdfLoader.h"
#include "model/Kinematics.h"
#include "scene/GraspScene.h"
#include "scene/ImageCompare.h"
#include "scene/PolyDataCache.h"
#include "scene/VtkMesh.h"

#include <vtkPolyData.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <gtest/gtest.h>
#include <string>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace graspbox::ui;

namespace
{

/// Skips without a display (fails in CI, where ctest runs under Xvfb).
bool haveDisplay()
{
  const char* d = std::getenv("DISPLAY");
  if (d && *d)
    return true;
  const char* ci = std::getenv("CI");
  if (ci && std::string(ci) == "true")
    ADD_FAILURE() << "no DISPLAY in CI: run under xvfb-run";
  return false;
}

/// The same camera on every scene: looking at the origin from the front right, above.
void frame(GraspScene& scene)
{
  scene.setCamera(
    Eigen::Vector3d(0.35, -0.45, 0.3), Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 30.0);
}

RgbImage render(const GraspScene& scene, const std::string& name)
{
  const fs::path file = fs::temp_directory_path() /
    ("graspbox_scene_update_" + name + std::to_string(::getpid()) + ".png");
  std::string error;
  EXPECT_TRUE(scene.renderToPng(file.string(), 240, 200, &error)) << error;
  RgbImage image;
  EXPECT_TRUE(readPng(file.string(), &image, &error)) << error;
  fs::remove(file);
  return image;
}

/// Pixels that differ at all between two images of the same size (-1 when the sizes differ).
long differingPixels(const RgbImage& a, const RgbImage& b)
{
  ImageCompareOptions exact;
  exact.threshold = 0;
  exact.maxFraction = 0.0;
  const ImageCompareResult r = compareImages(a, b, exact);
  return a.width == b.width && a.height == b.height ? static_cast<long>(r.differingPixels) : -1;
}

/// Pixels of `image` close to colour (r, g, b) (each channel within 40/255).
long pixelsNear(const RgbImage& image, int r, int g, int b)
{
  long n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
    {
      const std::uint8_t* p = image.pixel(x, y);
      if (std::abs(p[0] - r) < 40 && std::abs(p[1] - g) < 40 && std::abs(p[2] - b) < 40)
        ++n;
    }
  return n;
}

std::vector<SceneContact> contacts(double shift, double tilt)
{
  std::vector<SceneContact> list;
  for (int i = 0; i < 3; ++i)
  {
    SceneContact c;
    c.position = Eigen::Vector3d(0.04 * (i - 1) + shift, shift, 0.02 * i);
    c.normal = Eigen::Vector3d(tilt, 0.3 * (i - 1), -1.0).normalized();
    list.push_back(c);
  }
  return list;
}

std::vector<SceneBox> boxes(double yaw, const Eigen::Vector3d& at, const std::string& label = "")
{
  SceneBox b;
  b.pose = Eigen::Translation3d(at) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  b.edges = Eigen::Vector3d(0.12, 0.06, 0.05);
  b.color = Eigen::Vector3d(0.95, 0.55, 0.05);
  b.label = label;
  b.arrow = b.pose.linear() * Eigen::Vector3d(0, 0, 0.06);
  b.markedFaces = { 0, 5 };
  return { b };
}

} // namespace

TEST(SceneUpdate, ContactsMovedInPlaceDrawLikeContactsShownFresh)
{
  if (!haveDisplay())
    GTEST_SKIP() << "no DISPLAY";
  GraspScene fresh, moved;
  for (GraspScene* s : { &fresh, &moved })
  {
    s->setLayerVisible(Layer::Ellipsoids, true);
    frame(*s);
  }
  fresh.setContacts(contacts(0.0, 0.2));
  moved.setContacts(contacts(0.03, -0.4)); // other positions and normals, the same count
  const RgbImage before = render(moved, "before");
  moved.setContacts(contacts(0.0, 0.2));
  const RgbImage a = render(fresh, "fresh");
  const RgbImage b = render(moved, "moved");
  EXPECT_GT(pixelsNear(a, 230, 25, 25), 20);  // the red contact dots are in the picture
  EXPECT_GT(differingPixels(a, before), 100); // the first contacts were elsewhere
  EXPECT_EQ(differingPixels(a, b), 0);
  // Fewer contacts, then none: rebuilt, and nothing left over.
  moved.setContacts({ contacts(0.0, 0.2)[0] });
  fresh.setContacts({ contacts(0.0, 0.2)[0] });
  EXPECT_EQ(differingPixels(render(fresh, "one"), render(moved, "one_moved")), 0);
  moved.setContacts({});
  GraspScene empty;
  frame(empty);
  EXPECT_EQ(differingPixels(render(empty, "empty"), render(moved, "none")), 0);
}

TEST(SceneUpdate, BoxesMovedInPlaceDrawLikeBoxesShownFresh)
{
  if (!haveDisplay())
    GTEST_SKIP() << "no DISPLAY";
  const Eigen::Vector3d at(0.01, 0.0, 0.0);
  for (const std::string label : { "", "229" })
  {
    SCOPED_TRACE("label '" + label + "'");
    GraspScene fresh, moved;
    frame(fresh);
    frame(moved);
    fresh.setGrcs(boxes(0.3, at, label));
    fresh.setOcps(boxes(-0.2, -at, label));
    moved.setGrcs(boxes(1.1, Eigen::Vector3d(0.05, 0.05, 0.02), label));
    moved.setOcps(boxes(0.7, Eigen::Vector3d(-0.04, 0.02, 0.0), label));
    const RgbImage before = render(moved, "boxes_before");
    moved.setGrcs(boxes(0.3, at, label));
    moved.setOcps(boxes(-0.2, -at, label));
    const RgbImage a = render(fresh, "boxes_fresh");
    EXPECT_GT(differingPixels(a, before), 100);
    // Without labels the images are the same to the bit. A billboard label's bounds come from its
    // last frame, so the camera's clipping range (reset from the visible bounds before each frame)
    // differs a little after a move, and so does the depth test where box edges lie on faces: a
    // few pixels of edges (14 of 48,000 when this was written).
    const long allowed = label.empty() ? 0 : 48; // 0.1 %
    EXPECT_LE(differingPixels(a, render(moved, "boxes_moved")), allowed);
    // Another shape (longer edges): new actors, and still the fresh picture.
    std::vector<SceneBox> longer = boxes(0.3, at, label);
    longer[0].edges.x() = 0.16;
    fresh.setGrcs(longer);
    moved.setGrcs(longer);
    EXPECT_LE(differingPixels(render(fresh, "long"), render(moved, "long_moved")), allowed);
  }
}

namespace
{
/// The built-in arm and hand (its visual meshes shared by its links' geometries).
std::shared_ptr<const graspbox::RobotModel> builtInRobot()
{
  return std::make_shared<const graspbox::RobotModel>(
    graspbox::loadUrdf(GRASPBOX_SOURCE_DIR "/resources/robots/graspbox_arm_hand/arm_hand.urdf"));
}

void showRobot(GraspScene& scene, const std::shared_ptr<const graspbox::RobotModel>& robot)
{
  scene.setRobot(robot);
  scene.setRobotPose(graspbox::forwardKinematics(*robot, robot->neutral()));
  scene.setCamera(
    Eigen::Vector3d(1.6, -1.4, 1.3), Eigen::Vector3d(0.3, 0, 0.4), Eigen::Vector3d::UnitZ(), 30.0);
}
} // namespace

TEST(SceneUpdate, ARobotShownInBatchesDrawsLikeOneShownAtOnce)
{
  // RobotReveal's steps: the first actors only, then all; the last picture is the one of a scene
  // that showed the robot at once. The actors' triangles, counted from the robot's own meshes.
  if (!haveDisplay())
    GTEST_SKIP() << "no DISPLAY";
  const auto robot = builtInRobot();
  GraspScene fresh, batched;
  showRobot(fresh, robot);
  showRobot(batched, robot);
  std::vector<std::size_t> expected;
  for (const graspbox::Link& l : robot->links())
    for (const graspbox::Geometry& g : l.visuals)
      expected.push_back(g.kind == graspbox::Geometry::Kind::Mesh && g.mesh
          ? g.mesh->triangles.size()
          : g.toMesh().triangles.size());
  ASSERT_EQ(batched.robotActorTriangles(), expected);
  ASSERT_GT(expected.size(), 4u);
  const RgbImage all = render(fresh, "robot_all");
  batched.setRobotActorsShown(0);
  const RgbImage none = render(batched, "robot_none");
  batched.setRobotActorsShown(3);
  const RgbImage some = render(batched, "robot_some");
  // Hiding the robot layer and showing it again keeps the batch: still the first three.
  batched.setLayerVisible(Layer::Robot, false);
  batched.setLayerVisible(Layer::Robot, true);
  EXPECT_EQ(differingPixels(render(batched, "robot_some_again"), some), 0);
  batched.setRobotActorsShown(-1);
  const RgbImage last = render(batched, "robot_last");
  EXPECT_GT(differingPixels(all, none), 1000); // the robot is in the picture
  EXPECT_GT(differingPixels(some, none), 10);  // the first actors are drawn
  EXPECT_GT(differingPixels(all, some), 100);  // not yet the others
  EXPECT_EQ(differingPixels(all, last), 0);
}

TEST(PolyDataCache, OneConversionPerMeshWhileItLivesFromAnyThread)
{
  // Four threads prepare the same robot (the Allegro hand: mesh visuals) at once: each mesh is
  // converted into one polydata that every later request gets; a copy of a mesh (another object,
  // equal contents) gets its own, with the points and triangles of toPolyData; a mesh that is
  // gone no longer counts.
  const auto robot = std::make_shared<const graspbox::RobotModel>(graspbox::loadUrdf(
    GRASPBOX_SOURCE_DIR "/resources/robots/iiwa7_allegro/allegro_hand/allegro_hand_right.urdf"));
  std::vector<std::shared_ptr<const graspbox::Mesh>> meshes;
  for (const graspbox::Link& l : robot->links())
    for (const graspbox::Geometry& g : l.visuals)
      if (g.kind == graspbox::Geometry::Kind::Mesh && g.mesh &&
        std::find(meshes.begin(), meshes.end(), g.mesh) == meshes.end())
        meshes.push_back(g.mesh);
  ASSERT_GT(meshes.size(), 3u);
  const std::size_t before = polyDataCacheSize();
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&] { preparePolyData(*robot); });
  for (std::thread& t : threads)
    t.join();
  EXPECT_EQ(polyDataCacheSize(), before + meshes.size());
  for (const auto& m : meshes)
  {
    vtkSmartPointer<vtkPolyData> p = sharedPolyData(m);
    EXPECT_EQ(p.Get(), sharedPolyData(m).Get());
    const auto copy = std::make_shared<const graspbox::Mesh>(*m);
    vtkSmartPointer<vtkPolyData> q = sharedPolyData(copy);
    EXPECT_NE(p.Get(), q.Get());
    const vtkSmartPointer<vtkPolyData> direct = toPolyData(*m);
    EXPECT_EQ(p->GetNumberOfPoints(), direct->GetNumberOfPoints());
    EXPECT_EQ(p->GetNumberOfPolys(), static_cast<vtkIdType>(m->triangles.size()));
    EXPECT_EQ(q->GetNumberOfPolys(), p->GetNumberOfPolys());
  }
  // The copies are gone: only the robot's meshes count.
  EXPECT_EQ(polyDataCacheSize(), before + meshes.size());
}
