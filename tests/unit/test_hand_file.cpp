// Hand description files: loading, every validation error, exact round trips, atomic saving.
#include "TestSupport.h"
#include "hand/HandDescription.h"
#include "io/HandFile.h"
#include "io/UrdfLoader.h"
#include "util/Error.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <unistd.h>

using namespace graspbox;
namespace fs = std::filesystem;

namespace
{

// base -j1-> upper -j2-> palm; palm -f_abd-> fb -f_flex1-> fp -f_flex2 (mimic f_flex1)-> ft;
// palm -g_flex-> g_link.
RobotModel tinyRobot()
{
  std::vector<Link> links;
  for (const char* n : { "base", "upper", "palm", "fb", "fp", "ft", "g_link" })
  {
    Link l;
    l.name = n;
    links.push_back(l);
  }
  auto joint = [](const char* name, int parent, int child, double lo, double hi)
  {
    Joint j;
    j.name = name;
    j.type = JointType::Revolute;
    j.parentLink = parent;
    j.childLink = child;
    j.lower = lo;
    j.upper = hi;
    return j;
  };
  std::vector<Joint> joints{ joint("j1", 0, 1, -1, 1), joint("j2", 1, 2, -1, 1),
    joint("f_abd", 2, 3, -0.3, 0.3), joint("f_flex1", 3, 4, 0, 1.5), joint("f_flex2", 4, 5, 0, 1.5),
    joint("g_flex", 2, 6, 0, 1) };
  joints[4].mimicJoint = 3; // f_flex2 follows f_flex1
  return RobotModel("tiny", links, joints);
}

const char* kTinyHand = R"(graspbox_hand: 1
robot: tiny.urdf
palm_link: palm
arm: {base_link: base, joints: [j1, j2], wrist_joints: [j2]}
fingers:
  - {name: f, joints: [f_abd, f_flex1, f_flex2], contact_links: [ft], closing_joint: f_flex1}
  - {name: g, joints: [g_flex], contact_links: g_link, closing_joint: g_flex}
open_posture: {f_abd: 0, f_flex1: 0, f_flex2: 0, g_flex: 0}
styles:
  - id: 7
    name: pinch
    type: fingertip
    m_max: 0.5
    grc: {position: [0.1, 0, 0.05], rpy: [0, 0, 1.5707963267948966], edges: [0.1, 0.06, 0.03], approach: [0, 0, 1]}
    fingers: [f, g]
    contact_links: {f: fp}
    closing_signs: {g: -1}
    reference_posture: {f_abd: 0.1, f_flex1: 0.5, f_flex2: 0.5, g_flex: 0.2}
  - id: 8
    name: wrap
    type: enveloping
    m_max: 2
    grc: {position: [0.05, 0, 0.04], edges: [0.3, 0.07, 0.07], approach: [0, -1, 0]}
    fingers: [f]
    reference_posture: {f_abd: 0, f_flex1: 1.2, g_flex: 0.9}
    open_posture: {f_abd: 0.25, f_flex1: 0.2}
)";

class TempDir
{
public:
  TempDir()
  {
    std::string t = (fs::temp_directory_path() / "graspbox-hand-XXXXXX").string();
    if (!::mkdtemp(t.data()))
      throw std::runtime_error("mkdtemp failed");
    path_ = t;
  }
  ~TempDir()
  {
    std::error_code ec;
    fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const
  {
    return (path_ / name).string();
  }
  const fs::path& path() const
  {
    return path_;
  }

private:
  fs::path path_;
};

void writeText(const std::string& file, const std::string& text)
{
  std::ofstream out(file);
  out << text;
}

std::string readText(const std::string& file)
{
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string replaced(std::string text, const std::string& from, const std::string& to)
{
  const auto pos = text.find(from);
  if (pos == std::string::npos)
    throw std::runtime_error("test fixture: '" + from + "' not in the hand text");
  return text.replace(pos, from.size(), to);
}

int tempFilesIn(const fs::path& dir)
{
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos)
      ++n;
  return n;
}

} // namespace

TEST(HandFile, LoadsNamesIndicesAndDefaults)
{
  TempDir dir;
  const RobotModel robot = tinyRobot();
  writeText(dir.file("hand.yaml"), kTinyHand);
  const HandDescription hand = loadHandFile(dir.file("hand.yaml"), robot);

  EXPECT_EQ(hand.version, 1);
  EXPECT_EQ(hand.palmLinkIndex, robot.linkIndex("palm"));
  EXPECT_EQ(hand.arm.baseLinkIndex, robot.linkIndex("base"));
  ASSERT_EQ(hand.arm.variables.size(), 2u);
  EXPECT_EQ(hand.arm.variables[1], robot.joint(robot.jointIndex("j2")).variable);
  ASSERT_EQ(hand.arm.wristVariables.size(), 1u);
  EXPECT_EQ(hand.arm.wristVariables[0], hand.arm.variables[1]);
  ASSERT_EQ(hand.fingers.size(), 2u);
  EXPECT_EQ(hand.fingers[1].contactLinks, std::vector<std::string>{ "g_link" }); // scalar form
  EXPECT_EQ(hand.fingers[0].closingVariable, robot.joint(robot.jointIndex("f_flex1")).variable);
  EXPECT_EQ(hand.handVariables().size(), 4u);

  const GraspStyle* pinch = hand.style(7);
  ASSERT_NE(pinch, nullptr);
  EXPECT_EQ(pinch->type, GraspType::Fingertip);
  EXPECT_DOUBLE_EQ(pinch->m_max, 0.5);
  // overridden contact link, default closing joint, overridden sign
  EXPECT_EQ(pinch->finger("f")->contactLinks, std::vector<std::string>{ "fp" });
  EXPECT_EQ(pinch->finger("f")->contactLinkIndices, std::vector<int>{ robot.linkIndex("fp") });
  EXPECT_EQ(pinch->finger("f")->closingJoint, "f_flex1");
  EXPECT_EQ(pinch->finger("f")->closingSign, 1.0);
  EXPECT_EQ(pinch->finger("g")->closingSign, -1.0);
  EXPECT_EQ(pinch->finger("g")->contactLinks, std::vector<std::string>{ "g_link" });
  EXPECT_EQ(pinch->finger("g")->fingerIndex, 1);
  // GRC: R_r = Rz(pi/2): the GRC's x is the palm's y; d_r = +z stays +z in the palm
  EXPECT_TRUE(test::isApprox(
    pinch->grc.rotation() * Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE(test::isApprox(pinch->grc.approachInPalm(), Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_TRUE(test::isApprox(pinch->grc.approachFaceEdges(), Eigen::Vector2d(0.1, 0.06), 0.0));

  const GraspStyle* wrap = hand.style(8);
  ASSERT_NE(wrap, nullptr);
  EXPECT_EQ(wrap->grc.rpy, Eigen::Vector3d::Zero()); // rpy defaults to 0
  EXPECT_EQ(wrap->grc.approachAxis(), 1);
  EXPECT_EQ(wrap->grc.approachSign(), -1.0);
  // d_r = -y: the face's edges are x and z, sorted
  EXPECT_TRUE(test::isApprox(wrap->grc.approachFaceEdges(), Eigen::Vector2d(0.3, 0.07), 0.0));
  EXPECT_EQ(hand.style(9), nullptr);

  // Open postures: style 8 replaces two joints of the hand's open posture, style 7 has none.
  EXPECT_EQ(pinch->openPosture.size(), 0u);
  EXPECT_EQ(hand.openPostureOf(*pinch), hand.openPosture);
  // The hand's f_flex2: 0 is left out (it is f_flex1's mimic and follows it).
  const std::map<std::string, double> wrapOpen{ { "f_abd", 0.25 }, { "f_flex1", 0.2 },
    { "g_flex", 0.0 } };
  EXPECT_EQ(hand.openPostureOf(*wrap), wrapOpen);
  const Eigen::VectorXd q = applyPosture(robot, robot.neutral(), hand.openPostureOf(*wrap));
  EXPECT_DOUBLE_EQ(q[robot.joint(robot.jointIndex("f_flex2")).variable], 0.2);
}

TEST(HandFile, RobotPathIsResolvedAgainstTheHandFile)
{
  TempDir dir;
  fs::create_directories(dir.path() / "sub");
  writeText(
    dir.file("sub/hand.yaml"), replaced(kTinyHand, "robot: tiny.urdf", "robot: ../r/tiny.urdf"));
  EXPECT_EQ(handFileRobotPath(dir.file("sub/hand.yaml")), (dir.path() / "r/tiny.urdf").string());
  writeText(dir.file("abs.yaml"), replaced(kTinyHand, "robot: tiny.urdf", "robot: /opt/x.urdf"));
  EXPECT_EQ(handFileRobotPath(dir.file("abs.yaml")), "/opt/x.urdf");
  EXPECT_THROW(handFileRobotPath(dir.file("missing.yaml")), LoadError);
  writeText(dir.file("norobot.yaml"), replaced(kTinyHand, "robot: tiny.urdf\n", ""));
  EXPECT_THROW(handFileRobotPath(dir.file("norobot.yaml")), LoadError);
}

TEST(HandFile, ADraftReadOnceGivesWhatTheFileFunctionsGive)
{
  // What a workspace reads once (readHandFile) against the three calls it replaces.
  TempDir dir;
  fs::create_directories(dir.path() / "sub");
  writeText(
    dir.file("sub/hand.yaml"), replaced(kTinyHand, "robot: tiny.urdf", "robot: ../tiny.urdf"));
  const std::string file = dir.file("sub/hand.yaml");
  const HandFileDraft draft = readHandFile(file);
  EXPECT_EQ(draft.file, file);
  EXPECT_EQ(draft.robotPath, handFileRobotPath(file));
  EXPECT_EQ(draft.robotPath, (dir.path() / "tiny.urdf").string());
  EXPECT_EQ(draft.floating, handFileIsFloating(file));
  EXPECT_FALSE(draft.floating);
  const RobotModel robot = tinyRobot();
  EXPECT_TRUE(loadHandFile(draft, robot) == loadHandFile(file, robot));
  EXPECT_EQ(loadHandFile(draft, robot).sourceFile, file);
  // A fault of the file itself comes with the read, one of the robot's with the load.
  writeText(dir.file("sub/bad.yaml"), replaced(kTinyHand, "robot: tiny.urdf", "robot: [1, 2]"));
  EXPECT_THROW(readHandFile(dir.file("sub/bad.yaml")), LoadError);
  writeText(dir.file("sub/ghost.yaml"),
    replaced(replaced(kTinyHand, "robot: tiny.urdf", "robot: ../tiny.urdf"), "f_abd", "ghost"));
  const HandFileDraft ghost = readHandFile(dir.file("sub/ghost.yaml"));
  EXPECT_THROW(loadHandFile(ghost, robot), LoadError);
}

struct BadCase
{
  const char* from;
  const char* to;
  const char* fault; // expected in what()
};

TEST(HandFile, RejectsEveryInvalidInputWithAOneLineReason)
{
  const BadCase cases[] = {
    { "graspbox_hand: 1\n", "", "missing 'graspbox_hand'" },
    { "graspbox_hand: 1", "graspbox_hand: 2", "unsupported graspbox_hand version 2" },
    { "palm_link: palm", "palm_link: hand", "palm_link: unknown link 'hand'" },
    { "base_link: base", "base_link: nowhere", "arm: unknown link 'nowhere'" },
    { "joints: [j1, j2]", "joints: [j1, jx]", "arm: unknown joint 'jx'" },
    { "joints: [j1, j2]", "joints: [j1, g_flex]", "arm: joint 'g_flex' is not between" },
    { "wrist_joints: [j2]", "wrist_joints: [f_abd]", "wrist joint 'f_abd' is not an arm joint" },
    { "joints: [f_abd, f_flex1, f_flex2]", "joints: [f_abd, f_flex1, f_flex2, j2]",
      "finger 'f': joint 'j2' is an arm joint" },
    { "joints: [g_flex]", "joints: [g_flex, f_abd]",
      "finger 'g': joint 'f_abd' belongs to another finger" },
    { "contact_links: [ft]", "contact_links: [fz]", "finger 'f': unknown link 'fz'" },
    { "closing_joint: f_flex1", "closing_joint: f_flex2",
      "closing joint 'f_flex2' is a mimic joint" },
    { "closing_joint: f_flex1", "closing_joint: g_flex", "is not one of its joints" },
    { "name: g,", "name: f,", "finger 'f': defined twice" },
    { "open_posture: {f_abd: 0, f_flex1: 0, f_flex2: 0, g_flex: 0}",
      "open_posture: {f_abd: 0, f_flex1: 0, f_flex2: 0}", "open_posture: misses joint 'g_flex'" },
    { "reference_posture: {f_abd: 0.1,", "reference_posture: {x: 0.1, f_abd: 0.1,",
      "style 7: reference_posture: unknown joint 'x'" },
    { "reference_posture: {f_abd: 0.1,", "reference_posture: {j1: 0.1, f_abd: 0.1,",
      "style 7: reference_posture: joint 'j1' is not a finger joint" },
    { "f_flex1: 0.5, f_flex2: 0.5", "f_flex1: 0.5, f_flex2: 0.4", "mimic joint 'f_flex2'" },
    { "f_flex1: 0.5, f_flex2: 0.5", "f_flex1: 1.6, f_flex2: 1.6", "outside its limits" },
    { "f_abd: 0.1, f_flex1: 0.5", "f_abd: -0.31, f_flex1: 0.5", "joint 'f_abd' = -0.31" },
    { "{f_abd: 0, f_flex1: 1.2, g_flex: 0.9}", "{f_abd: 0, g_flex: 0.9}",
      "style 8: reference_posture: misses joint 'f_flex1'" },
    { "approach: [0, 0, 1]", "approach: [0.6, 0.8, 0]",
      "style 7: GRC approach must be an axis unit vector" },
    { "approach: [0, 0, 1]", "approach: [0, 0, 2]", "GRC approach must be an axis unit vector" },
    { "approach: [0, 0, 1]", "approach: [0, 0]", "grc approach must be a list of 3 numbers" },
    { "edges: [0.1, 0.06, 0.03]", "edges: [0.1, 0, 0.03]", "style 7: GRC edges must be > 0 m" },
    { "edges: [0.1, 0.06, 0.03]", "edges: [0.1, -0.06, 0.03]", "GRC edges must be > 0 m" },
    { "open_posture: {f_abd: 0.25,", "open_posture: {f_abd: 0.35,",
      "style 8: open_posture: joint 'f_abd' = 0.35" },
    { "open_posture: {f_abd: 0.25,", "open_posture: {q: 0, f_abd: 0.25,",
      "style 8: open_posture: unknown joint 'q'" },
    { "open_posture: {f_abd: 0.25,", "open_posture: {f_flex2: 0.3, f_abd: 0.25,",
      "style 8: open_posture: mimic joint 'f_flex2'" },
    { "open_posture: {f_abd: 0.25,", "open_posture: {f_abd: x,",
      "style 8: open_posture 'f_abd' must be a number" },
    { "m_max: 0.5", "m_max: 0", "style 7: m_max must be > 0 kg" },
    { "m_max: 0.5", "m_max: -1", "m_max must be > 0 kg" },
    { "m_max: 0.5", "m_max: heavy", "style 7: m_max must be a number" },
    { "m_max: 0.5", "m_max: .nan", "m_max must be finite" },
    { "id: 8", "id: 7", "style 7: duplicate style id" },
    { "type: fingertip", "type: pinchy", "type must be 'fingertip' or 'enveloping'" },
    { "fingers: [f]", "fingers: [h]", "style 8: unknown finger 'h'" },
    { "fingers: [f]", "fingers: [f, f]", "style 8: finger 'f' listed twice" },
    { "fingers: [f, g]", "fingers: [f]",
      "closing_signs: finger 'g' is not one of the style's fingers" },
    { "contact_links: {f: fp}", "contact_links: {f: nolink}", "style 7: unknown link 'nolink'" },
    { "contact_links: {f: fp}", "contact_links: {h: fp}",
      "finger 'h' is not one of the style's fingers" },
    { "closing_signs: {g: -1}", "closing_signs: {g: 2}",
      "closing sign of finger 'g' must be 1 or -1" },
    { "closing_signs: {g: -1}", "closing_joints: {g: f_abd}",
      "closing joint 'f_abd' is not a joint of finger 'g'" },
    { "    name: pinch\n", "", "style 7: missing 'name'" },
    { "    grc: {position: [0.05, 0, 0.04], ", "    grc: {", "style 8: grc: missing 'position'" },
    { "styles:", "stylez:", "missing 'styles'" },
    { "arm: {", "arm: [", "malformed YAML" },
  };
  TempDir dir;
  const RobotModel robot = tinyRobot();
  const std::string file = dir.file("hand.yaml");
  for (const auto& c : cases)
  {
    writeText(file, replaced(kTinyHand, c.from, c.to));
    try
    {
      loadHandFile(file, robot);
      ADD_FAILURE() << "accepted: '" << c.from << "' -> '" << c.to << "'";
    }
    catch (const LoadError& e)
    {
      const std::string what = e.what();
      EXPECT_NE(what.find(c.fault), std::string::npos) << "got: " << what;
      EXPECT_EQ(what.rfind(file + ": ", 0), 0u) << what; // "FILE: FAULT"
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
  EXPECT_THROW(loadHandFile(dir.file("absent.yaml"), robot), LoadError);
}

TEST(HandFile, UnknownKeysAreAcceptedForForwardCompatibility)
{
  TempDir dir;
  writeText(dir.file("hand.yaml"),
    replaced(kTinyHand, "palm_link: palm", "palm_link: palm\nfuture_key: {a: 1}"));
  EXPECT_NO_THROW(loadHandFile(dir.file("hand.yaml"), tinyRobot()));
}

TEST(HandFile, APalmWithoutCollisionGeometryIsWarnedAbout)
{
  // The tiny robot's links have no geometry at all.
  TempDir dir;
  writeText(dir.file("hand.yaml"), kTinyHand);
  {
    test::LogCapture log;
    loadHandFile(dir.file("hand.yaml"), tinyRobot());
    EXPECT_TRUE(log.contains("palm_link 'palm' has no collision geometry"))
      << log.messages().size();
  }
  // The built-in hand's palm has a collision box: no warning.
  const std::string folder = test::resources() + "/robots/graspbox_arm_hand/";
  const RobotModel robot = loadUrdf(folder + "arm_hand.urdf");
  ASSERT_FALSE(robot.link(robot.linkIndex("palm")).collisions.empty());
  test::LogCapture log;
  loadHandFile(folder + "hand.yaml", robot);
  EXPECT_FALSE(log.contains("has no collision geometry"));
}

TEST(HandFile, RoundTripsExactly)
{
  TempDir dir;
  const RobotModel robot = tinyRobot();
  writeText(dir.file("hand.yaml"), kTinyHand);
  HandDescription hand = loadHandFile(dir.file("hand.yaml"), robot);
  // numbers whose shortest decimal needs all 17 digits must survive
  hand.styles[0].m_max = 0.1 + 0.2;
  hand.styles[0].grc.position.x() = 1.0 / 3.0;
  hand.styles[0].grc.rpy.z() = M_PI / 2;
  hand.styles[1].name = "wrap: with a colon, 'quotes' and # hash";

  saveHandFile(hand, dir.file("saved.yaml"));
  const HandDescription back = loadHandFile(dir.file("saved.yaml"), robot);
  EXPECT_TRUE(back == hand);
  EXPECT_EQ(back.styles[0].m_max, 0.1 + 0.2);
  EXPECT_EQ(back.styles[0].grc.position.x(), 1.0 / 3.0);
  EXPECT_EQ(back.styles[1].name, hand.styles[1].name);
  EXPECT_EQ(back.styles[0].finger("g")->closingSign, -1.0);
  // resolved indices agree too
  EXPECT_EQ(
    back.styles[0].fingers[0].contactLinkIndices, hand.styles[0].fingers[0].contactLinkIndices);
  EXPECT_EQ(back.styles[1].fingers[0].closingVariable, hand.styles[1].fingers[0].closingVariable);

  // saving what was loaded gives the same text again
  saveHandFile(back, dir.file("saved2.yaml"));
  EXPECT_EQ(readText(dir.file("saved.yaml")), readText(dir.file("saved2.yaml")));

  // a changed value is a different description
  HandDescription other = back;
  other.styles[1].referencePosture["f_flex1"] = 1.1;
  EXPECT_FALSE(other == back);
}

TEST(HandFile, SavingElsewhereKeepsTheRobotPathPointingAtTheSameFile)
{
  TempDir dir;
  const RobotModel robot = tinyRobot();
  writeText(dir.file("hand.yaml"), kTinyHand);
  writeText(dir.file("tiny.urdf"), "<robot name='tiny'/>");
  const HandDescription hand = loadHandFile(dir.file("hand.yaml"), robot);
  fs::create_directories(dir.path() / "a" / "b");
  saveHandFile(hand, dir.file("a/b/copy.yaml"));
  EXPECT_EQ(loadHandFile(dir.file("a/b/copy.yaml"), robot).robotFile, "../../tiny.urdf");
  EXPECT_TRUE(fs::equivalent(handFileRobotPath(dir.file("a/b/copy.yaml")), dir.file("tiny.urdf")));
}

TEST(HandFile, SaveReplacesAtomicallyAndLeavesNoTemporaryFile)
{
  TempDir dir;
  const RobotModel robot = tinyRobot();
  writeText(dir.file("hand.yaml"), kTinyHand);
  HandDescription hand = loadHandFile(dir.file("hand.yaml"), robot);
  const std::string target = dir.file("target.yaml");
  writeText(target, "old contents\n");
  saveHandFile(hand, target);
  EXPECT_EQ(tempFilesIn(dir.path()), 0);
  EXPECT_TRUE(loadHandFile(target, robot) == hand);

  // a value that cannot be written: the old file stays as it was, nothing is left behind
  const std::string before = readText(target);
  HandDescription bad = hand;
  bad.styles[0].m_max = std::nan("");
  EXPECT_THROW(saveHandFile(bad, target), Error);
  EXPECT_EQ(readText(target), before);
  EXPECT_EQ(tempFilesIn(dir.path()), 0);
}

TEST(HandFile, SaveFailuresThrowAndKeepTheOldState)
{
  TempDir dir;
  const RobotModel robot = tinyRobot();
  writeText(dir.file("hand.yaml"), kTinyHand);
  const HandDescription hand = loadHandFile(dir.file("hand.yaml"), robot);

  // folder does not exist
  EXPECT_THROW(saveHandFile(hand, dir.file("no/such/dir/hand.yaml")), Error);
  EXPECT_FALSE(fs::exists(dir.path() / "no"));

  // the target is a non-empty directory: the final rename fails, the directory is untouched
  fs::create_directories(dir.path() / "taken");
  writeText(dir.file("taken/keep.txt"), "keep");
  try
  {
    saveHandFile(hand, dir.file("taken"));
    ADD_FAILURE() << "saved over a directory";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("cannot write"), std::string::npos) << e.what();
  }
  EXPECT_EQ(readText(dir.file("taken/keep.txt")), "keep");
  EXPECT_EQ(tempFilesIn(dir.path()), 0);

  // a folder without write permission (root ignores permissions, so only as a normal user)
  if (::geteuid() != 0)
  {
    fs::create_directories(dir.path() / "ro");
    writeText(dir.file("ro/hand.yaml"), "old\n");
    fs::permissions(dir.path() / "ro", fs::perms::owner_read | fs::perms::owner_exec);
    EXPECT_THROW(saveHandFile(hand, dir.file("ro/hand.yaml")), Error);
    EXPECT_EQ(readText(dir.file("ro/hand.yaml")), "old\n");
    fs::permissions(dir.path() / "ro", fs::perms::owner_all);
  }
}

TEST(HandDescription, ApplyPostureSetsNamedJointsAndDerivesMimics)
{
  const RobotModel robot = tinyRobot();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.dof());
  q[robot.joint(robot.jointIndex("j1")).variable] = 0.3;
  const Eigen::VectorXd out = applyPosture(robot, q, { { "f_flex1", 0.7 }, { "g_flex", 0.2 } });
  EXPECT_EQ(out[robot.joint(robot.jointIndex("j1")).variable], 0.3); // untouched
  EXPECT_EQ(out[robot.joint(robot.jointIndex("f_flex1")).variable], 0.7);
  EXPECT_EQ(out[robot.joint(robot.jointIndex("f_flex2")).variable], 0.7); // mimic follows
  EXPECT_EQ(out[robot.joint(robot.jointIndex("g_flex")).variable], 0.2);
  EXPECT_THROW(applyPosture(robot, q, { { "nope", 1.0 } }), InvalidArgument);
  EXPECT_THROW(applyPosture(robot, Eigen::VectorXd::Zero(2), {}), InvalidArgument);
}

TEST(GraspRectangularConvex, DistanceAndContainmentInThePalmFrame)
{
  GraspRectangularConvex grc;
  grc.position = Eigen::Vector3d(0.1, 0.0, 0.05);
  grc.rpy = Eigen::Vector3d(0, 0, M_PI / 2); // GRC x along palm y
  grc.edges = Eigen::Vector3d(0.2, 0.04, 0.02);
  // palm y extent is +-0.1 (GRC x), palm x extent +-0.02 (GRC y), z +-0.01
  EXPECT_NEAR(grc.distance(Eigen::Vector3d(0.1, 0.099, 0.05)), 0.0, 1e-12);
  EXPECT_NEAR(grc.distance(Eigen::Vector3d(0.1, 0.13, 0.05)), 0.03, 1e-12);
  EXPECT_NEAR(grc.distance(Eigen::Vector3d(0.15, 0.0, 0.05)), 0.03, 1e-12);
  EXPECT_NEAR(grc.distance(Eigen::Vector3d(0.15, 0.0, 0.1)), std::hypot(0.03, 0.04), 1e-12);
  EXPECT_TRUE(grc.contains(Eigen::Vector3d(0.15, 0.0, 0.05), 0.031));
  EXPECT_FALSE(grc.contains(Eigen::Vector3d(0.15, 0.0, 0.05), 0.029));
  EXPECT_TRUE(test::isApprox(grc.sortedEdges(), Eigen::Vector3d(0.2, 0.04, 0.02), 0.0));
  grc.approach = Eigen::Vector3d(-1, 0, 0);
  EXPECT_TRUE(test::isApprox(grc.approachInPalm(), Eigen::Vector3d(0, -1, 0), 1e-12));
  EXPECT_TRUE(test::isApprox(grc.approachFaceEdges(), Eigen::Vector2d(0.04, 0.02), 0.0));
  grc.approach = Eigen::Vector3d(0, 1e-12, 1.0 - 1e-12); // snapped by validateGrc
  validateGrc(grc, "g");
  EXPECT_EQ(grc.approach, Eigen::Vector3d(0, 0, 1));
  grc.approach = Eigen::Vector3d(0, 0.1, 1.0);
  EXPECT_THROW(validateGrc(grc, "g"), InvalidArgument);
}

TEST(HandFile, ContactModelsAreReadSavedAndStylesThatCanNeverCloseAreWarnedAbout)
{
  TempDir dir;
  const RobotModel robot = tinyRobot();
  // Point contacts: the pinch (two fingertips) and the wrap (one finger and the palm) can never
  // reach force closure.
  writeText(dir.file("point.yaml"), kTinyHand);
  {
    test::LogCapture log;
    loadHandFile(dir.file("point.yaml"), robot);
    EXPECT_TRUE(log.contains("style 7 (pinch) has 2 point contacts and can never reach force"));
    EXPECT_TRUE(log.contains("style 8 (wrap) has 2 point contacts"));
  }
  // Soft fingers for the whole hand, gamma set for the pinch only: no warning, values resolved.
  std::string text = replaced(kTinyHand, "palm_link: palm",
    "palm_link: palm\ncontact_model: soft_finger\ntorsional_friction: 0.004");
  text = replaced(text, "    name: pinch\n", "    name: pinch\n    torsional_friction: 0.008\n");
  text = replaced(text, "    name: wrap\n", "    name: wrap\n    contact_model: point\n");
  writeText(dir.file("soft.yaml"), text);
  test::LogCapture log;
  const HandDescription hand = loadHandFile(dir.file("soft.yaml"), robot);
  EXPECT_FALSE(log.contains("style 7 (pinch)"));
  EXPECT_TRUE(log.contains("style 8 (wrap) has 2 point contacts"));
  EXPECT_EQ(hand.contactModelOf(hand.styles[0], ContactModel::Point), ContactModel::SoftFinger);
  EXPECT_EQ(hand.torsionalFrictionOf(hand.styles[0], 1.0), 0.008);
  EXPECT_EQ(hand.contactModelOf(hand.styles[1], ContactModel::SoftFinger), ContactModel::Point);
  EXPECT_EQ(hand.torsionalFrictionOf(hand.styles[1], 1.0), 0.004);
  saveHandFile(hand, dir.file("saved.yaml"));
  EXPECT_TRUE(loadHandFile(dir.file("saved.yaml"), robot) == hand);
  // Closure defaults per hand and per style: read, merged, saved.
  writeText(dir.file("closure.yaml"),
    replaced(replaced(text, "    name: pinch\n", "    name: pinch\n    closure: {mu: 0.8, k: 6}\n"),
      "palm_link: palm\n", "palm_link: palm\nclosure: {f_max: 5, delta_f: 0.2}\n"));
  const HandDescription withClosure = loadHandFile(dir.file("closure.yaml"), robot);
  const ClosureDefaults merged = withClosure.closureOf(withClosure.styles[0]);
  EXPECT_EQ(merged.mu, std::optional<double>(0.8));
  EXPECT_EQ(merged.k, std::optional<int>(6));
  EXPECT_EQ(merged.fMax, std::optional<double>(5.0));
  EXPECT_EQ(merged.deltaF, std::optional<double>(0.2));
  EXPECT_FALSE(merged.alpha.has_value());
  EXPECT_EQ(withClosure.closureOf(withClosure.styles[1]).mu, std::nullopt);
  saveHandFile(withClosure, dir.file("closure2.yaml"));
  EXPECT_TRUE(loadHandFile(dir.file("closure2.yaml"), robot) == withClosure);
  writeText(dir.file("badk.yaml"),
    replaced(text, "    name: pinch\n", "    name: pinch\n    closure: {k: 2}\n"));
  EXPECT_THROW(loadHandFile(dir.file("badk.yaml"), robot), LoadError);
  // Bad values: one line naming the key.
  writeText(dir.file("bad.yaml"),
    replaced(kTinyHand, "    name: pinch\n", "    name: pinch\n    contact_model: sticky\n"));
  try
  {
    loadHandFile(dir.file("bad.yaml"), robot);
    ADD_FAILURE() << "an unknown contact model was accepted";
  }
  catch (const LoadError& e)
  {
    EXPECT_NE(std::string(e.what()).find("style 7: contact_model must be 'point' or 'soft_finger'"),
      std::string::npos)
      << e.what();
  }
  writeText(dir.file("bad2.yaml"),
    replaced(kTinyHand, "palm_link: palm", "palm_link: palm\ntorsional_friction: -1"));
  EXPECT_THROW(loadHandFile(dir.file("bad2.yaml"), robot), LoadError);
}
