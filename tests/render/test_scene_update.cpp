// GraspScene updates the overlays that only moved in place (the contacts of the next stepper event,
// a GRC following the palm): the same actors at new poses instead of new ones. Checked against a
// second way of getting there: a scene that showed other contacts or boxes first and was then
// given the final ones draws exactly the image of a scene built with the final ones only. Needs an
// X display (Xvfb in CI).
#include "scene/GraspScene.h"
#include "scene/ImageCompare.h"

#include <cstdlib>
#include <filesystem>
#include <gtest/gtest.h>
#include <string>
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
