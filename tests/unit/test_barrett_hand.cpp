// Couplings a URDF lacks, declared in the hand file (`mimic`, model/RobotComposition.h's
// withMimics), on the shipped BarrettHand BH8-280 + iiwa7
// (resources/scenes/iiwa7_barrett.scene.yaml): the joints they couple, the postures they produce,
// their errors, and grasps whose final posture keeps them, checked against the numbers of the hand
// file and the URDF.
#include "../bench/MeshDistance.h"
#include "BoundedRequests.h"
#include "TestSupport.h"
#include "hand/HandStarter.h"
#include "io/HandFile.h"
#include "io/UrdfLoader.h"
#include "model/Kinematics.h"
#include "model/RobotComposition.h"
#include "planner/GraspPlanner.h"
#include "search/MissReport.h"
#include "search/SearchTrace.h"
#include "planner/Workspace.h"
#include "util/Error.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

using namespace graspbox;

namespace
{

const std::string kScene = test::resources() + "/scenes/iiwa7_barrett.scene.yaml";
const std::string kHandFile = test::resources() + "/robots/iiwa7_barrett/iiwa7_barrett.hand.yaml";
const std::string kHandUrdf =
  test::resources() + "/robots/iiwa7_barrett/barrett_hand/bhand_model.urdf";

Workspace barrett()
{
  WorkspaceRequest wr;
  wr.sceneFile = kScene;
  return loadWorkspace(wr);
}

double value(const RobotModel& r, const Eigen::VectorXd& q, const std::string& joint)
{
  return q[r.joint(r.jointIndex(joint)).variable];
}

/// Whether q keeps the real hand's couplings: finger 2's spread mirrors finger 1's, each distal
/// joint is 0.3217 of its medial one (the hand file's numbers).
void expectCoupled(const RobotModel& r, const Eigen::VectorXd& q)
{
  EXPECT_NEAR(value(r, q, "finger_2_prox_joint"), -value(r, q, "finger_1_prox_joint"), 1e-12);
  for (const char* f : { "finger_1", "finger_2", "finger_3" })
    EXPECT_NEAR(value(r, q, std::string(f) + "_dist_joint"),
      0.3217 * value(r, q, std::string(f) + "_med_joint"), 1e-12)
      << f;
}

} // namespace

TEST(BarrettHand, TheHandFilesCouplingsAreTheRobotsMimicJoints)
{
  const Workspace ws = barrett();
  const RobotModel& r = *ws.robot;
  // The URDF has none: 7 arm joints + 8 hand joints, of which 4 follow others.
  EXPECT_TRUE(
    loadUrdf(kHandUrdf).joint(loadUrdf(kHandUrdf).jointIndex("finger_1_dist_joint")).mimicJoint <
    0);
  EXPECT_EQ(r.dof(), 15);
  EXPECT_EQ(static_cast<int>(r.independentVariables().size()), 11);
  const Joint& spread = r.joint(r.jointIndex("finger_2_prox_joint"));
  EXPECT_EQ(spread.mimicJoint, r.jointIndex("finger_1_prox_joint"));
  EXPECT_EQ(spread.mimicMultiplier, -1.0);
  const Joint& dist = r.joint(r.jointIndex("finger_3_dist_joint"));
  EXPECT_EQ(dist.mimicJoint, r.jointIndex("finger_3_med_joint"));
  EXPECT_EQ(dist.mimicMultiplier, 0.3217);
  EXPECT_EQ(ws.hand->mimicJoints.size(), 4u);
  // A posture naming the leaders only: the followers are derived.
  Eigen::VectorXd q = applyPosture(r, ws.initialPosture,
    { { "finger_1_prox_joint", -0.5 }, { "finger_1_med_joint", -1.0 },
      { "finger_2_med_joint", -2.0 }, { "finger_3_med_joint", -0.3 } });
  r.applyMimic(q);
  EXPECT_NEAR(value(r, q, "finger_2_prox_joint"), 0.5, 1e-12);
  EXPECT_NEAR(value(r, q, "finger_2_dist_joint"), -0.6434, 1e-12);
  expectCoupled(r, q);
  // Every style's reference posture keeps them.
  for (const GraspStyle& s : ws.hand->styles)
  {
    SCOPED_TRACE(s.id);
    Eigen::VectorXd p = applyPosture(r, ws.initialPosture, s.referencePosture);
    r.applyMimic(p);
    expectCoupled(r, p);
  }
}

TEST(BarrettHand, BadCouplingsAreOneLineErrorsNamingTheFileAndTheJoint)
{
  namespace fs = std::filesystem;
  std::ifstream in(kHandFile);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string from = "  finger_3_dist_joint: {joint: finger_3_med_joint, multiplier: 0.3217}";
  ASSERT_NE(text.find(from), std::string::npos);
  const fs::path file = fs::path(kHandFile).parent_path() / "graspbox-test-broken.hand.yaml";
  auto expectError = [&](const std::string& to, const std::string& what)
  {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    std::ofstream(file) << t;
    WorkspaceRequest wr;
    wr.sceneFile = kScene;
    wr.handFile = file.string();
    try
    {
      loadWorkspace(wr);
      ADD_FAILURE() << "accepted: " << to;
    }
    catch (const LoadError& e)
    {
      const std::string m = e.what();
      EXPECT_NE(m.find(file.string()), std::string::npos) << m;
      EXPECT_NE(m.find(what), std::string::npos) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
  };
  expectError("  finger_3_dist_joint: {joint: no_such_joint}", "unknown leader");
  expectError("  no_such_joint: finger_3_med_joint", "unknown joint 'no_such_joint'");
  expectError("  finger_3_dist_joint: finger_3_dist_joint", "cannot follow itself");
  expectError("  finger_3_dist_joint: {joint: finger_3_med_joint}\n"
              "  finger_3_med_joint: finger_3_dist_joint",
    "cycle");
  expectError("  finger_3_dist_joint: {joint: finger_3_med_joint, multiplier: .nan}", "finite");
  expectError("  finger_3_dist_joint: [1, 2]", "mimic: finger_3_dist_joint");
  fs::remove(file);

  // A robot loaded without the couplings does not take the hand file.
  const RobotModel uncoupled =
    composeRobots(loadUrdf(test::resources() + "/robots/iiwa7_allegro/iiwa7/iiwa7.urdf"), "arm",
      loadUrdf(kHandUrdf), "hand", RobotMount{ "ee_link", Eigen::Isometry3d::Identity() });
  try
  {
    loadHandFile(kHandFile, uncoupled);
    ADD_FAILURE() << "a robot without the couplings took the hand file";
  }
  catch (const LoadError& e)
  {
    EXPECT_NE(std::string(e.what()).find("mimic: joint 'finger_2_prox_joint' does not follow"),
      std::string::npos)
      << e.what();
  }
}

TEST(BarrettHand, SavingKeepsTheCouplings)
{
  const Workspace ws = barrett();
  const std::string copy =
    std::filesystem::path(kHandFile).parent_path().string() + "/graspbox-test-saved.hand.yaml";
  saveHandFile(*ws.hand, copy);
  const HandFileDraft back = readHandFile(copy);
  std::filesystem::remove(copy);
  ASSERT_EQ(back.hand.mimics.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i)
  {
    EXPECT_EQ(back.hand.mimics[i].joint, ws.hand->mimics[i].joint);
    EXPECT_EQ(back.hand.mimics[i].leader, ws.hand->mimics[i].leader);
    EXPECT_EQ(back.hand.mimics[i].multiplier, ws.hand->mimics[i].multiplier);
    EXPECT_EQ(back.hand.mimics[i].offset, ws.hand->mimics[i].offset);
  }
}

TEST(BarrettHand, TheIiwaWithTheBarrettGraspsTheCylinderKeepingTheCouplings)
{
  // The project's cylinder (r 0.03 m, h 0.15 m, standing at (0.45, -0.25) on the table): a grasp
  // within 100 palm samples, both tests, every contact on the analytic cylinder, and the final
  // posture (closed by the medial joints) with every follower where its leader puts it.
  const Workspace ws = barrett();
  const PlanResult r = test::planWithSamples(ws, 100);
  ASSERT_TRUE(r.search.found()) << whyNoGrasp(r.search);
  const Grasp& g = r.search.grasps.front();
  EXPECT_TRUE(g.closure.forceClosure && g.closure.holds);
  ASSERT_GE(g.contacts.size(), 3u);
  for (const Contact& c : g.contacts)
  {
    const double radial = (c.position.head<2>() - Eigen::Vector2d(0.45, -0.25)).norm();
    const bool onSide =
      std::abs(radial - 0.03) < 2e-3 && c.position.z() > 0.749 && c.position.z() < 0.901;
    const bool onTop = std::abs(c.position.z() - 0.90) < 2e-3 && radial < 0.031;
    EXPECT_TRUE(onSide || onTop) << c.position.transpose();
  }
  expectCoupled(*ws.robot, g.q);
  EXPECT_LT(value(*ws.robot, g.q, "finger_3_med_joint"), 0.0); // closed: negative
}

TEST(BarrettHand, TheIiwaWithTheBarrettGraspsYcbObjectsPlacedOnTheTable)
{
  // The flat gelatin box (from above) and the soup can, put at rest on the scene's spot by core:
  // each grasped within 100 palm samples, both tests, every contact within 2 mm of the 16k-triangle
  // mesh (brute force over its triangles), the couplings kept.
  GRASPBOX_REQUIRE_SHARED(shared);
  for (const char* name : { "gelatin_box", "tomato_soup_can" })
  {
    WorkspaceRequest wr;
    wr.sceneFile = kScene;
    wr.objectFile = shared + "/models/objects/ycb/ycb/" + name + ".urdf";
    const Workspace ws = loadWorkspace(wr);
    EXPECT_NEAR((ws.object->pose * ws.placement->centerOfMass).x(), 0.55, 1e-9) << name;
    const PlanResult r = test::planWithSamples(ws, 100);
    ASSERT_TRUE(r.search.found()) << name << ": " << whyNoGrasp(r.search);
    const Grasp& g = r.search.grasps.front();
    EXPECT_TRUE(g.closure.forceClosure && g.closure.holds) << name;
    EXPECT_GE(g.contacts.size(), 3u) << name;
    for (const Contact& c : g.contacts)
      EXPECT_LT(bench::distanceToMesh(*ws.object, c.position), 2e-3)
        << name << ": contact on " << ws.robot->link(c.link).name;
    expectCoupled(*ws.robot, g.q);
  }
}

TEST(BarrettHand, HandInitFindsTheShippedFilesFingersClosingJointsAndPalmSide)
{
  // `hand init` on the composed iiwa7 + BarrettHand (no couplings: it reads the URDF's tree):
  // the shipped file keeps what it finds - each finger's joints, contact link, closing joint and
  // sign, the arm, and the palm normal +z (d_r of both styles) - and renames the fingers.
  const RobotModel robot =
    composeRobots(loadUrdf(test::resources() + "/robots/iiwa7_allegro/iiwa7/iiwa7.urdf"), "arm",
      loadUrdf(kHandUrdf), "hand",
      RobotMount{
        "ee_link", Eigen::Isometry3d(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY())) });
  HandStarterRequest req;
  req.palmLink = "base_link";
  req.styles = { "power" };
  const HandStarter s = startHand(robot, req);
  const Workspace ws = barrett();
  EXPECT_EQ(s.palmNormal, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(s.hand.arm.joints, ws.hand->arm.joints);
  ASSERT_EQ(s.hand.fingers.size(), 3u);
  for (const FingerDescription& found : s.hand.fingers)
  {
    const auto shipped = std::find_if(ws.hand->fingers.begin(), ws.hand->fingers.end(),
      [&](const FingerDescription& f) { return f.contactLinks == found.contactLinks; });
    ASSERT_NE(shipped, ws.hand->fingers.end()) << found.name;
    EXPECT_EQ(shipped->joints, found.joints) << found.name;
    EXPECT_EQ(shipped->closingJoint, found.closingJoint) << found.name;
  }
  for (const GraspStyle& st : ws.hand->styles)
  {
    EXPECT_EQ(st.grc.approachAxis(), 2) << st.id;
    EXPECT_EQ(st.grc.approachSign(), 1.0) << st.id;
    for (const StyleFinger& f : st.fingers)
      EXPECT_EQ(f.closingSign, s.hand.styles.front().fingers.front().closingSign) << st.id;
  }
}

TEST(BarrettHand, EachFingersOffsetIsDrawnWhereItsTipCanMove)
{
  // Finger 3 has one independent joint (its distal follows the medial), fingers 1 and 2 two (the
  // spread, shared, and the medial): a tip target drawn in a 1 cm cube around the nominal tip is
  // off the curve or surface they reach, and the finger IK fails on most draws. So Δp_i is drawn
  // within the tip's directions of motion. Checked against the tip's velocities by central finite
  // differences of forward kinematics (mimic joints following), at the posture each draw starts
  // from (the palm sample's, then each placed finger's), on a soup-can search's trace.
  WorkspaceRequest wr;
  wr.sceneFile = kScene;
  wr.objectFile = test::sourceDir() + "/tests/data/ycb/ycb/tomato_soup_can.urdf";
  const Workspace ws = loadWorkspace(wr);
  const RobotModel& robot = *ws.robot;
  PlanRequest request = test::testPlanRequest();
  request.search.maxSamples = 40;
  request.search.count = 40;
  request.trace = true;
  const PlanResult r = test::planGraspBounded(ws, request);
  const SearchTrace& trace = r.trace;
  const GraspStyle& style = *ws.hand->style(r.search.styleId);
  auto tipVelocity = [&](const Eigen::VectorXd& q, int tip, int variable)
  {
    const double h = 1e-6;
    Eigen::VectorXd a = q, b = q;
    a[variable] += h;
    b[variable] -= h;
    robot.applyMimic(a);
    robot.applyMimic(b);
    const Eigen::Vector3d pa = forwardKinematics(robot, a)[tip].translation();
    const Eigen::Vector3d pb = forwardKinematics(robot, b)[tip].translation();
    return Eigen::Vector3d((pa - pb) / (2 * h));
  };
  Eigen::VectorXd start;
  int draws = 0, failedIk = 0;
  for (const SearchEvent& e : trace)
  {
    if (e.style != style.id)
      continue;
    if (e.stage == SearchStage::PalmSample && e.ok)
      start = e.q;
    if (e.stage != SearchStage::Finger || start.size() == 0)
      continue;
    const StyleFinger& sf = style.fingers[e.finger];
    const FingerDescription& fd = ws.hand->fingers[sf.fingerIndex];
    std::vector<int> leaders; // the finger's independent variables
    for (int v : fd.variables)
      if (const int l = resolveMimic(robot, v).leader;
          std::find(leaders.begin(), leaders.end(), l) == leaders.end())
        leaders.push_back(l);
    std::vector<Eigen::Vector3d> moves;
    for (int l : leaders)
      moves.push_back(tipVelocity(start, sf.contactLinkIndices.front(), l));
    const Eigen::Matrix3d palm = forwardKinematics(robot, start)[ws.hand->palmLinkIndex].linear();
    const Eigen::Vector3d d = palm * e.delta;
    ++draws;
    failedIk += e.reason == "finger IK failed" ? 1 : 0;
    if (moves.size() == 1) // along the one direction
      EXPECT_LT(d.cross(moves[0].normalized()).norm(), 1e-6 * std::max(d.norm(), 1e-3));
    else if (moves.size() == 2) // in the plane of the two
      EXPECT_LT(std::abs(d.dot(moves[0].cross(moves[1]).normalized())), 1e-6);
    if (e.ok)
      start = e.q;
  }
  EXPECT_GT(draws, 60);
  // Without the projection most draws failed their IK (here 123 of about 147; on the power drill,
  // seed 2, 1,262 of 1,548); now few do.
  EXPECT_LT(failedIk, draws / 5);
}
