// `hand init` (hand/HandStarter.h, docs/hand-file.md "A first hand file"): what it finds in the
// kinematic trees of the Allegro hand and of the built-in arm/hand, checked against the URDFs'
// own numbers, the hand-written built-in hand file and forward kinematics; and the shipped
// iiwa7 + Allegro and iiwa7 + BarrettHand files against its output on their composed robots,
// equal in everything it decides but the edits docs/hand-file.md lists.
#include "../bench/MeshDistance.h"
#include "BoundedRequests.h"
#include "TestSupport.h"
#include "hand/HandStarter.h"
#include "io/HandFile.h"
#include "io/UrdfLoader.h"
#include "model/Kinematics.h"
#include "model/RobotComposition.h"
#include "planner/GraspPlanner.h"
#include "planner/Workspace.h"
#include "search/MissReport.h"
#include "util/Error.h"

#include <filesystem>
#include <gtest/gtest.h>

using namespace graspbox;

namespace
{
const std::string kAllegro =
  test::resources() + "/robots/iiwa7_allegro/allegro_hand/allegro_hand_right.urdf";
const std::string kBuiltIn = test::resources() + "/robots/graspbox_arm_hand/";
} // namespace

TEST(HandStarter, FindsTheAllegrosFingersThumbAndPalmSide)
{
  const RobotModel urdf = loadUrdf(kAllegro);
  HandStarterRequest req;
  req.palmLink = "base_link";
  const HandStarter s = startHand(urdf, req);
  const HandDescription& h = s.hand;
  EXPECT_TRUE(h.floating); // no joint above base_link
  // The fingers flex towards +x of base_link: at 0 the index tip is at z = 0.1454 m, x = 0; flexed
  // it moves to +x (the URDF's joint origins and axes, computed by hand).
  EXPECT_EQ(s.palmNormal, Eigen::Vector3d::UnitX());
  ASSERT_EQ(h.fingers.size(), 4u);
  EXPECT_EQ(h.fingers[0].name, "thumb");
  EXPECT_EQ(h.fingers[0].contactLinks, std::vector<std::string>{ "link_15.0_tip" });
  EXPECT_EQ(h.fingers[1].contactLinks, std::vector<std::string>{ "link_3.0_tip" }); // index
  EXPECT_EQ(h.fingers[2].contactLinks, std::vector<std::string>{ "link_7.0_tip" }); // middle
  EXPECT_EQ(h.fingers[3].contactLinks, std::vector<std::string>{ "link_11.0_tip" });
  EXPECT_EQ(h.fingers[1].joints,
    (std::vector<std::string>{ "joint_0.0", "joint_1.0", "joint_2.0", "joint_3.0" }));
  // Each finger's closing joint, turned by 0.1 rad its way, moves its contact link towards +x.
  const RobotModel robot = floatingRobot(urdf);
  const Eigen::VectorXd q0 = applyPosture(robot, robot.neutral(), h.openPosture);
  const int palm = robot.linkIndex("base_link");
  const auto tipAt = [&](const Eigen::VectorXd& q, const std::string& finger)
  {
    const int tip = robot.linkIndex(h.fingers[h.fingerIndex(finger)].contactLinks.front());
    return Eigen::Vector3d(
      (linkPose(robot, q, palm).inverse() * linkPose(robot, q, tip)).translation());
  };
  const auto turned = [&](Eigen::VectorXd q, const StyleFinger& sf)
  {
    q[robot.joint(robot.jointIndex(sf.closingJoint)).variable] += 0.1 * sf.closingSign;
    return q;
  };
  for (const GraspStyle& st : h.styles)
    for (std::size_t k = 1; k < st.fingers.size(); ++k)
    {
      const StyleFinger& sf = st.fingers[k];
      EXPECT_GT(tipAt(turned(q0, sf), sf.finger).x(), tipAt(q0, sf.finger).x() + 1e-3)
        << st.id << " " << sf.finger << " " << sf.closingJoint;
    }
  // The thumb is opposed to them: in each style's reference posture joint_12.0 (about -x) is
  // turned to its upper limit, 1.396 rad in the URDF (the shipped file's hand-written postures
  // have 1.3 to 1.396), the tip is in front of the palm's face, and the thumb's closing joint,
  // turned 0.1 rad, brings its tip more than 5 mm nearer to the other fingers' tips (their mean).
  // Every style closing it by joint_14.0, the finger takes that joint (in the open posture
  // joint_12.0 moves the tip fastest along +x).
  EXPECT_EQ(h.fingers[0].closingJoint, "joint_14.0");
  for (const GraspStyle& st : h.styles)
  {
    const Eigen::VectorXd q = applyPosture(robot, robot.neutral(), st.referencePosture);
    EXPECT_NEAR(st.referencePosture.at("joint_12.0"), 1.396, 1e-9) << st.id;
    EXPECT_EQ(st.fingers[0].closingJoint, "joint_14.0") << st.id;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (std::size_t k = 1; k < st.fingers.size(); ++k)
      mean += tipAt(q, st.fingers[k].finger) / double(st.fingers.size() - 1);
    EXPECT_GT(tipAt(q, "thumb").x(), 0.0117) << st.id;
    EXPECT_LT((tipAt(turned(q, st.fingers[0]), "thumb") - mean).norm(),
      (tipAt(q, "thumb") - mean).norm() - 5e-3)
      << st.id;
  }
  // The power GRC starts at the palm's inner face: base_link's collision boxes reach
  // x = -0.009 + 0.0414 / 2 = 0.0117 m; d_r = +x; the pinch takes soft fingers.
  ASSERT_EQ(h.styles.size(), 3u);
  const GraspRectangularConvex& g = h.styles[0].grc;
  EXPECT_EQ(h.styles[0].id, 229);
  EXPECT_NEAR(g.position.x() - 0.5 * g.edges.x(), 0.0117, 1e-9);
  EXPECT_EQ(g.approach, Eigen::Vector3d::UnitX());
  EXPECT_EQ(h.styles[1].contactModel, std::optional<ContactModel>(ContactModel::SoftFinger));
  // Across the thumb's opposition (palm y: the fingers' tips spread along z between thumb and
  // fingers), every GRC is three palm widths: the palm's widest collision box is 0.112 m along y
  // in the URDF, so 0.336 m.
  for (const GraspStyle& st : h.styles)
    EXPECT_NEAR(st.grc.edges.y(), 3 * 0.112, 1e-9) << st.id;
}

TEST(HandStarter, ItsOwnIiwaAllegroFileGraspsYcbObjectsPlacedOnTheTable)
{
  // hand init's output on the scene's composed iiwa7 + Allegro, unedited, saved and loaded in the
  // scene in place of the shipped file: the soup can, the mug and the gelatin box (16k-triangle
  // scans without a pose, put at rest on the table by core) are each grasped within 200 palm
  // samples, both tests passed, every contact within 2 mm of the mesh (brute force over its
  // triangles). Before the thumb's opposition and the GRCs' width it grasped none of them.
  WorkspaceRequest shippedRequest;
  shippedRequest.sceneFile = test::resources() + "/scenes/iiwa7_allegro.scene.yaml";
  shippedRequest.noEnvironment = true;
  shippedRequest.buildModels = false;
  HandStarterRequest req;
  req.palmLink = "base_link";
  HandStarter s = startHand(*loadWorkspace(shippedRequest).robot, req);
  s.hand.robotFile = kAllegro;
  const std::string file =
    (std::filesystem::temp_directory_path() / "graspbox-starter-iiwa7.hand.yaml").string();
  saveHandFile(s.hand, file);
  for (const char* name : { "tomato_soup_can", "mug", "gelatin_box" })
  {
    WorkspaceRequest wr;
    wr.sceneFile = shippedRequest.sceneFile;
    wr.handFile = file;
    wr.objectFile = test::sourceDir() + "/tests/data/ycb/ycb/" + name + ".urdf";
    const Workspace ws = loadWorkspace(wr);
    ASSERT_EQ(ws.robot->dof(), 7 + 16);
    const PlanResult r = test::planWithSamples(ws, 200);
    ASSERT_TRUE(r.search.found()) << name << ": " << whyNoGrasp(r.search);
    const Grasp& g = r.search.grasps.front();
    EXPECT_TRUE(g.closure.forceClosure && g.closure.holds) << name;
    for (const Contact& c : g.contacts)
      EXPECT_LT(bench::distanceToMesh(*ws.object, c.position), 2e-3)
        << name << ": contact on " << ws.robot->link(c.link).name;
  }
  std::filesystem::remove(file);
}

TEST(HandStarter, AgreesWithTheHandWrittenBuiltInHandFile)
{
  const RobotModel robot = loadUrdf(kBuiltIn + "arm_hand.urdf");
  const HandDescription written = loadHandFile(kBuiltIn + "hand.yaml", robot);
  HandStarterRequest req;
  req.palmLink = "palm";
  const HandStarter s = startHand(robot, req);
  EXPECT_FALSE(s.hand.floating);
  EXPECT_EQ(s.hand.arm.joints, written.arm.joints);
  EXPECT_EQ(s.hand.arm.wristJoints, written.arm.wristJoints);
  // The built-in styles approach with R_r d_r = palm +z (docs/hand-file.md).
  EXPECT_EQ(s.palmNormal, Eigen::Vector3d::UnitZ());
  ASSERT_EQ(s.hand.fingers.size(), written.fingers.size());
  for (std::size_t i = 0; i < written.fingers.size(); ++i)
  {
    EXPECT_EQ(s.hand.fingers[i].contactLinks, written.fingers[i].contactLinks) << i;
    EXPECT_EQ(s.hand.fingers[i].joints, written.fingers[i].joints) << i;
  }
  // The thumb, opposed, closes by thumb_abd, as the hand-written file has it.
  EXPECT_EQ(s.hand.fingers[0].closingJoint, written.fingers[0].closingJoint);
  // The lateral kind: the thumb tip against the side of the index's middle phalanx, the index
  // closing sideways, by its abduction towards the thumb: the hand-written style 214 (from the
  // paper's Table I) has the same fingers, contact links, closing joints and signs.
  req.styles = { "lateral" };
  const HandStarter lateral = startHand(robot, req);
  ASSERT_EQ(lateral.hand.styles.size(), 1u);
  const GraspStyle& mine = lateral.hand.styles[0];
  const GraspStyle* theirs = written.style(214);
  ASSERT_NE(theirs, nullptr);
  EXPECT_EQ(mine.id, 214);
  EXPECT_EQ(mine.type, GraspType::Fingertip);
  EXPECT_EQ(mine.contactModel, std::optional<ContactModel>(ContactModel::SoftFinger));
  ASSERT_EQ(mine.fingers.size(), theirs->fingers.size());
  for (std::size_t k = 0; k < mine.fingers.size(); ++k)
  {
    EXPECT_EQ(mine.fingers[k].finger, theirs->fingers[k].finger) << k;
    EXPECT_EQ(mine.fingers[k].contactLinks, theirs->fingers[k].contactLinks) << k;
    EXPECT_EQ(mine.fingers[k].closingJoint, theirs->fingers[k].closingJoint) << k;
    EXPECT_EQ(mine.fingers[k].closingSign, theirs->fingers[k].closingSign) << k;
  }
}

TEST(HandStarter, TheStarterFileLoadsBackAndBadInputIsRefused)
{
  const RobotModel urdf = loadUrdf(kAllegro);
  HandStarterRequest req;
  req.palmLink = "base_link";
  HandStarter s = startHand(urdf, req);
  const std::string file =
    (std::filesystem::temp_directory_path() / "graspbox-starter.hand.yaml").string();
  s.hand.robotFile = kAllegro;
  saveHandFile(s.hand, file);
  ASSERT_TRUE(handFileIsFloating(file));
  const HandDescription back = loadHandFile(file, floatingRobot(urdf));
  std::filesystem::remove(file);
  EXPECT_EQ(back.styles.size(), 3u);
  EXPECT_EQ(back.fingers.size(), 4u);

  req.palmLink = "no_such_link";
  EXPECT_THROW(startHand(urdf, req), InvalidArgument);
  req.palmLink = "link_15.0_tip"; // a fingertip: nothing below it
  EXPECT_THROW(startHand(urdf, req), InvalidArgument);
  req.palmLink = "base_link";
  req.styles = { "karate" };
  EXPECT_THROW(startHand(urdf, req), InvalidArgument);
}

namespace
{

/// The scene's composed robot, its shipped hand file, and hand init's output on that robot (on the
/// Allegro's URDF for the floating scene).
struct ShippedAndStarter
{
  Workspace ws;
  HandStarter starter;
};

ShippedAndStarter shippedAndStarter(const std::string& scene)
{
  WorkspaceRequest wr;
  wr.sceneFile = test::resources() + "/scenes/" + scene;
  wr.noEnvironment = true;
  wr.buildModels = false;
  ShippedAndStarter out{ loadWorkspace(wr), {} };
  HandStarterRequest req;
  req.palmLink = "base_link";
  // A floating hand's robot has the six virtual joints above its palm: hand init, like the CLI,
  // reads the hand's own URDF then.
  out.starter =
    out.ws.hand->floating ? startHand(loadUrdf(kAllegro), req) : startHand(*out.ws.robot, req);
  return out;
}

/// Every finger of `shipped` has its twin in `starter` (same joints and contact links; the names
/// may differ); the twin's index, by shipped finger.
std::vector<int> twins(const HandDescription& shipped, const HandDescription& starter)
{
  std::vector<int> out;
  for (const FingerDescription& f : shipped.fingers)
  {
    int twin = -1;
    for (std::size_t k = 0; k < starter.fingers.size(); ++k)
      if (starter.fingers[k].joints == f.joints &&
        starter.fingers[k].contactLinks == f.contactLinks)
        twin = static_cast<int>(k);
    EXPECT_GE(twin, 0) << f.name;
    out.push_back(twin);
  }
  return out;
}

void expectTheDocumentedAllegroEdits(const ShippedAndStarter& a);

} // namespace

TEST(HandStarter, TheShippedAllegroFileIsItsOutputWithTheDocumentedEdits)
{
  for (const char* scene : { "iiwa7_allegro.scene.yaml", "allegro_floating.scene.yaml" })
  {
    SCOPED_TRACE(scene);
    expectTheDocumentedAllegroEdits(shippedAndStarter(scene));
  }
}

namespace
{
void expectTheDocumentedAllegroEdits(const ShippedAndStarter& a)
{
  const HandDescription& shipped = *a.ws.hand;
  const HandDescription& starter = a.starter.hand;
  EXPECT_EQ(starter.palmLink, shipped.palmLink);
  EXPECT_EQ(starter.arm.joints, shipped.arm.joints);
  EXPECT_EQ(starter.floating, shipped.floating);
  if (!shipped.floating) // a floating hand's file has no arm, so no wrist joints to compare
    EXPECT_EQ(starter.arm.wristJoints, shipped.arm.wristJoints);
  EXPECT_EQ(starter.openPosture, shipped.openPosture);
  ASSERT_EQ(starter.fingers.size(), shipped.fingers.size());
  const std::vector<int> twin = twins(shipped, starter);
  // The edit: the fingers' closing joints one joint further out (from the proximal to the
  // middle flexion joint); the thumb's, joint_14.0, is hand init's (its opposition).
  const std::map<std::string, std::pair<std::string, std::string>> edited = {
    { "thumb", { "joint_14.0", "joint_14.0" } }, { "index", { "joint_1.0", "joint_2.0" } },
    { "middle", { "joint_5.0", "joint_6.0" } }, { "ring", { "joint_9.0", "joint_10.0" } }
  };
  for (std::size_t i = 0; i < shipped.fingers.size(); ++i)
  {
    const FingerDescription& f = shipped.fingers[i];
    ASSERT_GE(twin[i], 0);
    EXPECT_EQ(starter.fingers[twin[i]].name, f.name);
    EXPECT_EQ(starter.fingers[twin[i]].closingJoint, edited.at(f.name).first);
    EXPECT_EQ(f.closingJoint, edited.at(f.name).second);
  }
  // The styles keep hand init's ids and kinds; their postures, GRCs and m_max are the edits.
  std::vector<int> starterIds, shippedIds;
  for (const GraspStyle& s : starter.styles)
    starterIds.push_back(s.id);
  for (const GraspStyle& s : shipped.styles)
    shippedIds.push_back(s.id);
  std::sort(starterIds.begin(), starterIds.end());
  std::sort(shippedIds.begin(), shippedIds.end());
  EXPECT_EQ(starterIds, shippedIds);
  // So are their fingers, the power style's contact links (every link the closing joint moves:
  // the thumb's from link_14.0, the fingers' from their proximal links) and the pinch's contacts.
  for (const GraspStyle& s : shipped.styles)
  {
    const GraspStyle* mine = starter.style(s.id);
    ASSERT_NE(mine, nullptr) << s.id;
    EXPECT_EQ(mine->type, s.type) << s.id;
    EXPECT_EQ(mine->contactModel, s.contactModel) << s.id;
    ASSERT_EQ(mine->fingers.size(), s.fingers.size()) << s.id;
    for (std::size_t k = 0; k < s.fingers.size(); ++k)
    {
      EXPECT_EQ(mine->fingers[k].finger, s.fingers[k].finger) << s.id;
      EXPECT_EQ(mine->fingers[k].contactLinks, s.fingers[k].contactLinks) << s.id << " " << k;
    }
  }
}
} // namespace

TEST(HandStarter, ARobotWithMimicJointsGetsClosingJointsOfItsOwn)
{
  // The scene's iiwa7 + BarrettHand carries the hand file's couplings as mimic joints (each distal
  // joint follows its medial one, finger 2's spread follows finger 1's). hand init on it must not
  // take a mimic joint even as a placeholder (it threw "closing joint 'finger_2_prox_joint' is a
  // mimic joint"), and finds the shipped file's closing joints, as on the bare URDF
  // (BarrettHand.HandInitFindsTheShippedFilesFingersClosingJointsAndPalmSide).
  const ShippedAndStarter b = shippedAndStarter("iiwa7_barrett.scene.yaml");
  const RobotModel& robot = *b.ws.robot;
  ASSERT_TRUE(robot.joint(robot.jointIndex("finger_2_prox_joint")).isMimic());
  const std::vector<int> twin = twins(*b.ws.hand, b.starter.hand);
  for (std::size_t i = 0; i < b.ws.hand->fingers.size(); ++i)
  {
    ASSERT_GE(twin[i], 0);
    const FingerDescription& f = b.starter.hand.fingers[twin[i]];
    EXPECT_FALSE(robot.joint(robot.jointIndex(f.closingJoint)).isMimic()) << f.name;
    EXPECT_EQ(f.closingJoint, b.ws.hand->fingers[i].closingJoint) << f.name;
  }
}
