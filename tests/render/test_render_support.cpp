// Tests of what the golden-image tests stand on: the scenario format (core/io/ScenarioFile), the
// image comparison (ui/scene/ImageCompare) and the headless mode's behaviour at its edges (exit
// codes and messages for bad input, baselines missing or different, no X server). The tests that
// render need an X server: the caller's DISPLAY, else the headless mode's own Xvfb.
#include "io/ScenarioFile.h"
#include "scene/ImageCompare.h"
#include "util/Error.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace fs = std::filesystem;
using graspbox::LoadError;
using graspbox::parseScenario;
using graspbox::Scenario;
using graspbox::ScenarioAction;
using graspbox::ui::compareImages;
using graspbox::ui::ImageCompareOptions;
using graspbox::ui::RgbImage;

namespace
{

const std::string kSource = GRASPBOX_SOURCE_DIR;
const std::string kExe = GRASPBOX_EXE;

std::string scenarioDir()
{
  return kSource + "/resources/scenarios";
}

/// A fresh folder under the test's temporary directory.
fs::path tempDir(const std::string& name)
{
  const fs::path p =
    fs::temp_directory_path() / ("graspbox_render_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

/// The error message of parsing `text`, "" when it parses.
std::string parseError(const std::string& text)
{
  try
  {
    parseScenario(text, "t.yaml", scenarioDir());
  }
  catch (const LoadError& e)
  {
    return e.what();
  }
  return "";
}

struct Outcome
{
  int code = -1;
  std::string output; ///< stdout and stderr
};

/// Runs `graspbox --headless ARGS` through the shell with `env` prefixed (e.g. "env -u DISPLAY").
Outcome headless(const std::string& args, const std::string& env = "")
{
  const std::string cmd =
    (env.empty() ? "" : env + " ") + "'" + kExe + "' --headless " + args + " 2>&1";
  Outcome r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe)
    return r;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe))
    r.output += buf;
  const int status = ::pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

bool inCi()
{
  const char* ci = std::getenv("CI");
  return ci && std::string(ci) == "true";
}

bool haveXvfb()
{
  return std::system("command -v Xvfb >/dev/null 2>&1") == 0;
}

/// Rendering is possible: a DISPLAY, or Xvfb on PATH for the headless mode's own server. Outside CI
/// a machine without either skips the rendering tests; with CI=true they run (and fail).
bool canRender()
{
  const char* display = std::getenv("DISPLAY");
  return (display && *display) || inCi() || haveXvfb();
}

void writeText(const fs::path& file, const std::string& text)
{
  std::ofstream(file) << text;
}

RgbImage checker(int w, int h)
{
  RgbImage img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
    {
      std::uint8_t* p = img.pixel(x, y);
      p[0] = static_cast<std::uint8_t>((x * 255) / std::max(w - 1, 1));
      p[1] = static_cast<std::uint8_t>((y * 255) / std::max(h - 1, 1));
      p[2] = ((x / 4 + y / 4) % 2) ? 200 : 40;
    }
  return img;
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Scenario format

TEST(ScenarioFile, DefaultsWithoutStepsWriteOneImageNamedAfterTheFile)
{
  const Scenario sc =
    parseScenario("graspbox_scenario: 1\n", "/x/my_view.scenario.yaml", scenarioDir());
  EXPECT_EQ(sc.name, "my_view");
  EXPECT_TRUE(sc.sceneFile.empty());
  EXPECT_TRUE(sc.robotFile.empty());
  EXPECT_EQ(sc.width, 400);
  EXPECT_EQ(sc.height, 300);
  EXPECT_EQ(sc.camera.preset, "iso");
  EXPECT_FALSE(sc.layersGiven);
  ASSERT_EQ(sc.screenshots().size(), 1u);
  EXPECT_EQ(sc.screenshots()[0], "my_view.png");
}

TEST(ScenarioFile, ReadsStepsInOrderWithDegreesAndOverrides)
{
  const Scenario sc = parseScenario(R"(graspbox_scenario: 1
scene: ../scenes/default.scene.yaml
object_pose: {position: [0.4, -0.2, 0.75], rpy: [0, 0, 90]}
image: {width: 320, height: 240}
camera: {focal_point: object, offset: [0.5, -0.4, 0.3], view_angle: 25, zoom: 1.5}
layers: [object, ocps]
steps:
  - plan: {seed: 7, style: 229, max_samples: 50, require_grasp: false}
    screenshot: a.png
  - search_event: -1
    camera: top
  - style: full palmar prehension
    layers: [robot, grcs]
    screenshot: b.png
  - joints: {thumb_abd: 30}
    screenshot: c.png
)",
    "t.yaml", scenarioDir());
  EXPECT_EQ(fs::path(sc.sceneFile),
    fs::path(kSource + "/resources/scenes/default.scene.yaml").lexically_normal());
  ASSERT_TRUE(sc.objectPose.has_value());
  EXPECT_NEAR(sc.objectPose->translation().x(), 0.4, 1e-12);
  // rpy (0, 0, 90 deg): the object's x axis points along world y.
  EXPECT_NEAR(
    (sc.objectPose->linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 0.0,
    1e-12);
  EXPECT_EQ(sc.width, 320);
  EXPECT_EQ(sc.height, 240);
  EXPECT_EQ(sc.camera.focalTarget, "object");
  ASSERT_TRUE(sc.camera.offset.has_value());
  EXPECT_DOUBLE_EQ(sc.camera.offset->z(), 0.3);
  EXPECT_DOUBLE_EQ(sc.camera.viewAngleDeg, 25.0);
  EXPECT_DOUBLE_EQ(sc.camera.zoom, 1.5);
  ASSERT_EQ(sc.steps.size(), 4u);
  EXPECT_EQ(sc.steps[0].action, ScenarioAction::Plan);
  EXPECT_EQ(sc.steps[0].seed, 7u);
  EXPECT_EQ(sc.steps[0].planStyle, 229);
  EXPECT_EQ(sc.steps[0].maxSamples, 50);
  EXPECT_FALSE(sc.steps[0].requireGrasp);
  EXPECT_EQ(sc.steps[0].line, 8);
  EXPECT_EQ(sc.steps[1].action, ScenarioAction::SearchEvent);
  EXPECT_EQ(sc.steps[1].event, -1);
  ASSERT_TRUE(sc.steps[1].camera.has_value());
  EXPECT_EQ(sc.steps[1].camera->preset, "top");
  EXPECT_EQ(sc.steps[2].action, ScenarioAction::Style);
  EXPECT_EQ(sc.steps[2].style, "full palmar prehension");
  ASSERT_TRUE(sc.steps[2].layers.has_value());
  EXPECT_EQ(sc.steps[2].layers->size(), 2u);
  EXPECT_EQ(sc.steps[3].action, ScenarioAction::Joints);
  EXPECT_DOUBLE_EQ(sc.steps[3].joints.at("thumb_abd"), 30.0); // kept as written, in degrees
  EXPECT_EQ(sc.screenshots(), (std::vector<std::string>{ "a.png", "b.png", "c.png" }));
}

TEST(ScenarioFile, RejectsBadInputWithTheLine)
{
  EXPECT_NE(parseError("camera: iso\n").find("graspbox_scenario"), std::string::npos);
  EXPECT_NE(parseError("graspbox_scenario: 2\n").find("unsupported"), std::string::npos);
  const std::string typo = parseError("graspbox_scenario: 1\ncamra: iso\n");
  EXPECT_NE(typo.find("line 2"), std::string::npos) << typo;
  EXPECT_NE(typo.find("camra"), std::string::npos) << typo;
  const std::string missing = parseError("graspbox_scenario: 1\nobject: nowhere.object.yaml\n");
  EXPECT_NE(missing.find("missing file"), std::string::npos) << missing;
  EXPECT_NE(
    parseError("graspbox_scenario: 1\nimage: {width: 8}\n").find("between 16"), std::string::npos);
  EXPECT_NE(
    parseError("graspbox_scenario: 1\nsteps:\n  - plan: {seed: 1}\n").find("no step writes"),
    std::string::npos);
  const std::string two =
    parseError("graspbox_scenario: 1\nsteps:\n  - screenshot: a.png\n  - screenshot: a.png\n");
  EXPECT_NE(two.find("line 4"), std::string::npos) << two;
  EXPECT_NE(two.find("twice"), std::string::npos) << two;
  EXPECT_NE(parseError("graspbox_scenario: 1\nscreenshot: ../up.png\n").find("plain file name"),
    std::string::npos);
  EXPECT_NE(
    parseError("graspbox_scenario: 1\nsteps:\n  - {plan: {}, style: 229, screenshot: a.png}\n")
      .find("one thing"),
    std::string::npos);
  EXPECT_NE(parseError("graspbox_scenario: 1\ncamera: {preset: iso, position: [1, 0, 0]}\n")
              .find("not both"),
    std::string::npos);
  EXPECT_NE(parseError("graspbox_scenario: 1\ncamera: {position: [1, 0, 0]}\n").find("focal_point"),
    std::string::npos);
  EXPECT_NE(
    parseError("graspbox_scenario: 1\nsteps:\n  - joints: {a: ten}\n    screenshot: a.png\n")
      .find("number"),
    std::string::npos);
  EXPECT_NE(parseError("graspbox_scenario: 1\nsteps: [\n").find("malformed"), std::string::npos);
}

TEST(ScenarioFile, EveryShippedScenarioParses)
{
  int count = 0;
  for (const auto& entry : fs::directory_iterator(scenarioDir()))
  {
    if (entry.path().extension() != ".yaml")
      continue;
    ++count;
    EXPECT_NO_THROW(graspbox::loadScenarioFile(entry.path().string())) << entry.path();
  }
  EXPECT_GE(count, 3);
}

// ---------------------------------------------------------------------------------------------
// Image comparison

TEST(ImageCompare, PngRoundTripKeepsEveryPixelAndTheOrientation)
{
  const fs::path dir = tempDir("roundtrip");
  const RgbImage img = checker(37, 21);
  std::string error;
  ASSERT_TRUE(graspbox::ui::writePng((dir / "a.png").string(), img, &error)) << error;
  RgbImage back;
  ASSERT_TRUE(graspbox::ui::readPng((dir / "a.png").string(), &back, &error)) << error;
  ASSERT_EQ(back.width, 37);
  ASSERT_EQ(back.height, 21);
  EXPECT_EQ(back.rgb, img.rgb);
  // Top-left stays top-left: red 0, green 0 there; bottom-right is (255, 255).
  EXPECT_EQ(back.pixel(0, 0)[0], 0);
  EXPECT_EQ(back.pixel(0, 0)[1], 0);
  EXPECT_EQ(back.pixel(36, 20)[0], 255);
  EXPECT_EQ(back.pixel(36, 20)[1], 255);
  fs::remove_all(dir);
}

TEST(ImageCompare, ReadPngReportsMissingAndNonPngFiles)
{
  const fs::path dir = tempDir("badpng");
  RgbImage img;
  std::string error;
  EXPECT_FALSE(graspbox::ui::readPng((dir / "none.png").string(), &img, &error));
  EXPECT_NE(error.find("no such file"), std::string::npos);
  writeText(dir / "text.png", "not an image");
  EXPECT_FALSE(graspbox::ui::readPng((dir / "text.png").string(), &img, &error));
  EXPECT_NE(error.find("not a PNG"), std::string::npos);
  fs::remove_all(dir);
}

TEST(ImageCompare, CountsPixelsAboveTheThresholdAgainstTheAllowedFraction)
{
  const RgbImage base = checker(100, 50); // 5000 pixels
  EXPECT_TRUE(compareImages(base, base, {}).match);
  EXPECT_EQ(compareImages(base, base, {}).differingPixels, 0);

  // 20 pixels off by exactly the threshold (8): not different. 20 more off by 9: different.
  RgbImage other = base;
  for (int i = 0; i < 20; ++i)
  {
    std::uint8_t* p = other.pixel(i, 10);
    p[2] = static_cast<std::uint8_t>(p[2] > 100 ? p[2] - 8 : p[2] + 8);
    std::uint8_t* q = other.pixel(i, 20);
    q[2] = static_cast<std::uint8_t>(q[2] > 100 ? q[2] - 9 : q[2] + 9);
  }
  ImageCompareOptions opt;
  opt.threshold = 8;
  opt.maxFraction = 0.005; // 25 of 5000 pixels
  auto r = compareImages(other, base, opt);
  EXPECT_EQ(r.differingPixels, 20);
  EXPECT_DOUBLE_EQ(r.fraction, 20.0 / 5000.0);
  EXPECT_EQ(r.maxDifference, 9);
  EXPECT_TRUE(r.match);

  // 10 more pixels 128 off: 30 > 25 allowed.
  for (int i = 0; i < 10; ++i)
    other.pixel(50 + i, 30)[0] =
      static_cast<std::uint8_t>((other.pixel(50 + i, 30)[0] + 128) % 256);
  RgbImage diff;
  r = compareImages(other, base, opt, &diff);
  EXPECT_EQ(r.differingPixels, 30);
  EXPECT_FALSE(r.match);
  EXPECT_NE(r.summary.find("0.600%"), std::string::npos) << r.summary;
  // The diff image marks exactly the differing pixels in pure red.
  ASSERT_EQ(diff.width, 100);
  int red = 0;
  for (int y = 0; y < 50; ++y)
    for (int x = 0; x < 100; ++x)
    {
      const std::uint8_t* p = diff.pixel(x, y);
      red += (p[0] == 255 && p[1] == 0 && p[2] == 0) ? 1 : 0;
    }
  EXPECT_EQ(red, 30);
  EXPECT_EQ(diff.pixel(55, 30)[1], 0);
  EXPECT_GT(diff.pixel(55, 31)[1], 100); // unchanged pixels stay grey
}

TEST(ImageCompare, DifferentSizesNeverMatch)
{
  const auto r = compareImages(checker(10, 10), checker(10, 11), {});
  EXPECT_FALSE(r.match);
  EXPECT_TRUE(r.sizeMismatch);
  EXPECT_NE(r.summary.find("10x10"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// The headless mode, end to end

TEST(Headless, BadScenarioFailsWithOneLineNamingFileAndLine)
{
  const fs::path dir = tempDir("bad");
  writeText(
    dir / "bad.yaml", "graspbox_scenario: 1\nlayers: [robot]\nimage: {width: 300, hieght: 200}\n");
  const Outcome r =
    headless("'" + (dir / "bad.yaml").string() + "' --output '" + dir.string() + "'");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("bad.yaml: line 3: unknown key 'hieght'"), std::string::npos) << r.output;
  const Outcome missing = headless("'" + (dir / "none.yaml").string() + "'");
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.output.find("none.yaml: no such file"), std::string::npos) << missing.output;
  const Outcome usage = headless("--threshold 300 '" + (dir / "bad.yaml").string() + "'");
  EXPECT_EQ(usage.code, 2);
  EXPECT_NE(usage.output.find("300 not in range 0 to 255"), std::string::npos) << usage.output;
  // The other usage errors: no scenario, an unknown option, both baseline options; --help is 0.
  EXPECT_EQ(headless("--output '" + dir.string() + "'").code, 2);
  EXPECT_EQ(headless("--bogus '" + (dir / "bad.yaml").string() + "'").code, 2);
  EXPECT_EQ(
    headless("'" + (dir / "bad.yaml").string() + "' --baseline-dir a --update-baselines b").code,
    2);
  const Outcome help = headless("--help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.output.find("--max-fraction"), std::string::npos) << help.output;
  fs::remove_all(dir);
}

TEST(Headless, WithoutDisplayOrXvfbFailsClearlyOrSkipsOutsideCi)
{
  const std::string scenario = scenarioDir() + "/default_scene.yaml";
  // An empty PATH hides Xvfb; DISPLAY unset.
  const Outcome fail = headless("'" + scenario + "'", "env -u DISPLAY -u CI PATH=/nonexistent");
  EXPECT_EQ(fail.code, 1) << fail.output;
  EXPECT_NE(fail.output.find("Xvfb is not installed"), std::string::npos) << fail.output;
  const Outcome skip =
    headless("'" + scenario + "' --skip-without-display", "env -u DISPLAY -u CI PATH=/nonexistent");
  EXPECT_EQ(skip.code, 77) << skip.output;
  const Outcome ci = headless(
    "'" + scenario + "' --skip-without-display", "env -u DISPLAY CI=true PATH=/nonexistent");
  EXPECT_EQ(ci.code, 1) << ci.output;
  EXPECT_NE(ci.output.find("must not skip"), std::string::npos) << ci.output;
  // A DISPLAY that names no server is reported, not an abort.
  const Outcome dead = headless("'" + scenario + "'", "env DISPLAY=:4711");
  EXPECT_EQ(dead.code, 1) << dead.output;
  EXPECT_NE(dead.output.find("cannot open the X display ':4711'"), std::string::npos)
    << dead.output;
}

TEST(Headless, RunsWithItsOwnXvfbWhenDisplayIsUnset)
{
  if (!haveXvfb() && !inCi())
    GTEST_SKIP() << "Xvfb is not installed";
  const fs::path dir = tempDir("ownxvfb");
  const Outcome r = headless(
    "'" + scenarioDir() + "/default_scene.yaml' --output '" + dir.string() + "'", "env -u DISPLAY");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("started Xvfb on display :"), std::string::npos) << r.output;
  RgbImage img;
  std::string error;
  ASSERT_TRUE(graspbox::ui::readPng((dir / "default_scene.png").string(), &img, &error)) << error;
  EXPECT_EQ(img.width, 400);
  EXPECT_EQ(img.height, 300);
  fs::remove_all(dir);
}

TEST(Headless, RenderingTwiceGivesTheSameImageAndBaselineFailuresLeaveActualAndDiff)
{
  if (!canRender())
    GTEST_SKIP() << "no DISPLAY and no Xvfb";
  const fs::path dir = tempDir("twice");
  const std::string scenario = scenarioDir() + "/vase_ocps.yaml";
  const Outcome a = headless("'" + scenario + "' --output '" + (dir / "a").string() + "'");
  const Outcome b = headless("'" + scenario + "' --output '" + (dir / "b").string() + "'");
  ASSERT_EQ(a.code, 0) << a.output;
  ASSERT_EQ(b.code, 0) << b.output;
  RgbImage ia, ib;
  std::string error;
  ASSERT_TRUE(graspbox::ui::readPng((dir / "a/vase_ocps.png").string(), &ia, &error)) << error;
  ASSERT_TRUE(graspbox::ui::readPng((dir / "b/vase_ocps.png").string(), &ib, &error)) << error;
  ImageCompareOptions exact;
  exact.threshold = 0;
  exact.maxFraction = 0.0;
  const auto same = compareImages(ia, ib, exact);
  EXPECT_TRUE(same.match) << "llvmpipe is not deterministic here: " << same.summary;
  // The image is not a blank frame: the vase and its boxes cover a good part of it.
  const auto blank = compareImages(ia,
    RgbImage(ia.width, ia.height, ia.pixel(0, ia.height - 1)[0], ia.pixel(0, ia.height - 1)[1],
      ia.pixel(0, ia.height - 1)[2]),
    ImageCompareOptions{});
  EXPECT_GT(blank.fraction, 0.2);

  // No baseline: fails, says where the actual image is.
  fs::create_directories(dir / "baselines");
  const Outcome none = headless("'" + scenario + "' --output '" + (dir / "c").string() +
    "' --baseline-dir '" + (dir / "baselines").string() + "'");
  EXPECT_EQ(none.code, 1) << none.output;
  EXPECT_NE(none.output.find("no baseline"), std::string::npos) << none.output;
  EXPECT_TRUE(fs::exists(dir / "c/vase_ocps.png"));

  // A baseline with a 40x40 block changed (1600 of 120000 pixels = 1.3%): fails, writes the diff.
  RgbImage changed = ia;
  for (int y = 100; y < 140; ++y)
    for (int x = 100; x < 140; ++x)
      changed.pixel(x, y)[1] = static_cast<std::uint8_t>(255 - changed.pixel(x, y)[1] / 2);
  ASSERT_TRUE(graspbox::ui::writePng((dir / "baselines/vase_ocps.png").string(), changed, &error));
  const Outcome differs = headless("'" + scenario + "' --output '" + (dir / "d").string() +
    "' --baseline-dir '" + (dir / "baselines").string() + "'");
  EXPECT_EQ(differs.code, 1) << differs.output;
  EXPECT_NE(differs.output.find("FAIL vase_ocps.png"), std::string::npos) << differs.output;
  EXPECT_TRUE(fs::exists(dir / "d/vase_ocps.diff.png"));
  // ...and passes when the tolerance allows 2% of the pixels to differ.
  const Outcome loose = headless("'" + scenario + "' --output '" + (dir / "e").string() +
    "' --baseline-dir '" + (dir / "baselines").string() + "' --max-fraction 0.02");
  EXPECT_EQ(loose.code, 0) << loose.output;

  // --update-baselines copies the actual image over the baseline; then it matches exactly.
  const Outcome update = headless("'" + scenario + "' --output '" + (dir / "f").string() +
    "' --update-baselines '" + (dir / "baselines").string() + "'");
  EXPECT_EQ(update.code, 0) << update.output;
  const Outcome again = headless("'" + scenario + "' --output '" + (dir / "g").string() +
    "' --baseline-dir '" + (dir / "baselines").string() + "' --threshold 0 --max-fraction 0");
  EXPECT_EQ(again.code, 0) << again.output;
  fs::remove_all(dir);
}

TEST(Headless, StepErrorsNameTheStepLine)
{
  if (!canRender())
    GTEST_SKIP() << "no DISPLAY and no Xvfb";
  const fs::path dir = tempDir("steps");
  writeText(dir / "s.yaml",
    "graspbox_scenario: 1\nsteps:\n  - screenshot: a.png\n  - style: 999\n    screenshot: b.png\n");
  Outcome r = headless("'" + (dir / "s.yaml").string() + "' --output '" + dir.string() + "'");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("line 4: style '999' is not a style of the hand"), std::string::npos)
    << r.output;
  writeText(dir / "j.yaml",
    "graspbox_scenario: 1\nsteps:\n  - joints: {thumb_abd: 720}\n    screenshot: a.png\n");
  r = headless("'" + (dir / "j.yaml").string() + "' --output '" + dir.string() + "'");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(
    r.output.find("line 3: joints: thumb_abd = 720 deg is outside its limits"), std::string::npos)
    << r.output;
  writeText(dir / "l.yaml", "graspbox_scenario: 1\nlayers: [robot, tabel]\n");
  r = headless("'" + (dir / "l.yaml").string() + "' --output '" + dir.string() + "'");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("unknown layer 'tabel'"), std::string::npos) << r.output;
  writeText(
    dir / "e.yaml", "graspbox_scenario: 1\nsteps:\n  - search_event: 3\n    screenshot: a.png\n");
  r = headless("'" + (dir / "e.yaml").string() + "' --output '" + dir.string() + "'");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("line 3: search_event"), std::string::npos) << r.output;
  fs::remove_all(dir);
}
