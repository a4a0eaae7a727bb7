// Robots made of parts (model/RobotComposition.h, docs/scenes.md): an arm and a hand URDF
// composed by a mount, a base pose, a hand cut from a combined URDF, and free-floating hands,
// checked against forward kinematics of the parts computed on their own.
#include "../bench/MeshDistance.h"
#include "BoundedRequests.h"
#include "TestSupport.h"
#include "collision/CollisionWorld.h"
#include "io/HandFile.h"
#include "io/SceneFile.h"
#include "io/UrdfLoader.h"
#include "model/Kinematics.h"
#include "model/RobotComposition.h"
#include "planner/GraspPlanner.h"
#include "search/MissReport.h"
#include "planner/MotionPlanner.h"
#include "planner/Workspace.h"
#include "search/PalmIk.h"
#include "util/Error.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

using namespace graspbox;

namespace
{

const std::string kArm = test::resources() + "/robots/iiwa7_allegro/iiwa7/iiwa7.urdf";
const std::string kHand =
  test::resources() + "/robots/iiwa7_allegro/allegro_hand/allegro_hand_right.urdf";

Eigen::Isometry3d pose(double x, double y, double z, double roll, double pitch, double yaw)
{
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  T.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
    Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
    Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                 .toRotationMatrix();
  return T;
}

/// Within 2 mm of the project's cylinder (r 0.03 m, h 0.15 m, standing at (0.45, -0.25) on the
/// table top z = 0.75): on its side or its top.
bool onProjectCylinder(const Eigen::Vector3d& p)
{
  const double radial = (p.head<2>() - Eigen::Vector2d(0.45, -0.25)).norm();
  const bool onSide = std::abs(radial - 0.03) < 2e-3 && p.z() > 0.75 - 1e-3 && p.z() < 0.90 + 1e-3;
  const bool onTop = std::abs(p.z() - 0.90) < 2e-3 && radial < 0.03 + 1e-3;
  return onSide || onTop;
}

/// q of `model` with each named joint of `from` (same names) at its value there.
Eigen::VectorXd byName(const RobotModel& model, const RobotModel& from, const Eigen::VectorXd& q)
{
  Eigen::VectorXd out = model.neutral();
  for (int v = 0; v < from.dof(); ++v)
    out[model.joint(model.jointIndex(from.joint(from.variableJoint(v)).name)).variable] = q[v];
  return out;
}

} // namespace

TEST(RobotComposition, TheHandSitsOnTheMountLinkAtTheMountTransform)
{
  const RobotModel arm = loadUrdf(kArm), hand = loadUrdf(kHand);
  RobotMount mount{ "ee_link", pose(0.01, -0.02, 0.03, 0.1, M_PI / 2, -0.2) };
  const Eigen::Isometry3d base = pose(0.1, -0.15, 0.752, 0.0, 0.0, 0.3);
  const RobotModel both = composeRobots(arm, kArm, hand, kHand, mount, base);
  EXPECT_EQ(both.dof(), arm.dof() + hand.dof());
  EXPECT_EQ(both.links().size(), arm.links().size() + hand.links().size() + 1); // + world
  Random rng(7);
  for (int trial = 0; trial < 5; ++trial)
  {
    Eigen::VectorXd qa = arm.neutral(), qh = hand.neutral();
    for (int v = 0; v < arm.dof(); ++v)
      qa[v] = rng.uniform(-1.0, 1.0);
    for (int v = 0; v < hand.dof(); ++v)
      qh[v] = rng.uniform(0.0, 0.4);
    Eigen::VectorXd q = byName(both, arm, qa);
    q += byName(both, hand, qh) - both.neutral();
    // Independently: the arm's FK of the mount link, then the hand's own FK of each link.
    const Eigen::Isometry3d flange = base * linkPose(arm, qa, arm.linkIndex("ee_link"));
    const std::vector<Eigen::Isometry3d> handPoses = forwardKinematics(hand, qh);
    const std::vector<Eigen::Isometry3d> poses = forwardKinematics(both, q);
    for (int l = 0; l < static_cast<int>(hand.links().size()); ++l)
    {
      const Eigen::Isometry3d expected = flange * mount.transform * handPoses[l];
      const Eigen::Isometry3d got = poses[both.linkIndex(hand.link(l).name)];
      EXPECT_LT((got.matrix() - expected.matrix()).norm(), 1e-12) << hand.link(l).name;
    }
    EXPECT_LT((poses[both.linkIndex("link_3")].matrix() -
                (base * linkPose(arm, qa, arm.linkIndex("link_3"))).matrix())
                .norm(),
      1e-12);
  }
}

TEST(RobotComposition, NameClashesAndUnknownMountLinksAreOneLineErrors)
{
  const RobotModel arm = loadUrdf(kArm);
  try
  {
    composeRobots(arm, "a.urdf", arm, "b.urdf", { "ee_link", Eigen::Isometry3d::Identity() });
    ADD_FAILURE() << "a clash was accepted";
  }
  catch (const InvalidArgument& e)
  {
    EXPECT_NE(std::string(e.what()).find("link name 'link_0' is in both a.urdf and b.urdf"),
      std::string::npos)
      << e.what();
  }
  const RobotModel hand = loadUrdf(kHand);
  try
  {
    composeRobots(arm, "a.urdf", hand, "b.urdf", { "flange", Eigen::Isometry3d::Identity() });
    ADD_FAILURE() << "an unknown mount link was accepted";
  }
  catch (const InvalidArgument& e)
  {
    EXPECT_NE(
      std::string(e.what()).find("mount link 'flange' is not a link of a.urdf"), std::string::npos)
      << e.what();
  }
}

TEST(RobotComposition, TheShippedSceneComposesTheIiwaAndTheAllegroAndSavesBackTheSame)
{
  const std::string file = test::resources() + "/scenes/iiwa7_allegro.scene.yaml";
  WorkspaceRequest wr;
  wr.sceneFile = file;
  const Workspace ws = loadWorkspace(wr);
  EXPECT_EQ(ws.armFile, std::filesystem::path(kArm).lexically_normal().string());
  EXPECT_GE(ws.robot->linkIndex("link_15.0_tip"), 0);
  EXPECT_GE(ws.robot->linkIndex("link_7"), 0);
  EXPECT_EQ(ws.robot->dof(), 7 + 16);
  // The arm's base is where the scene says: link_0 at (0.1, -0.15, 0.752).
  const Eigen::Vector3d p0 =
    linkPose(*ws.robot, ws.initialPosture, ws.robot->linkIndex("link_0")).translation();
  EXPECT_LT((p0 - Eigen::Vector3d(0.1, -0.15, 0.752)).norm(), 1e-12);

  const SceneDescription scene = loadSceneFile(file);
  const std::string copy =
    (std::filesystem::temp_directory_path() / "graspbox-composed.scene.yaml").string();
  saveSceneFile(scene, copy);
  const SceneDescription back = loadSceneFile(copy);
  std::filesystem::remove(copy);
  EXPECT_EQ(back.armFile, scene.armFile);
  EXPECT_EQ(back.robotFile, scene.robotFile);
  EXPECT_EQ(back.mount.link, "ee_link");
  EXPECT_LT((back.mount.transform.matrix() - scene.mount.transform.matrix()).norm(), 1e-12);
  ASSERT_TRUE(back.basePose.has_value());
  EXPECT_LT((back.basePose->matrix() - scene.basePose->matrix()).norm(), 1e-12);
}

TEST(RobotComposition, AHandFileOfTheScenesHandKeepsTheComposition)
{
  // --hand with a scene that composes the same hand URDF: the arm, its base and the scene's
  // initial posture stay (a user trying an edited copy of the hand file).
  const std::string dir = test::resources() + "/robots/iiwa7_allegro";
  const std::string copy = dir + "/graspbox-test-copy.hand.yaml";
  std::filesystem::copy_file(
    dir + "/iiwa7_allegro.hand.yaml", copy, std::filesystem::copy_options::overwrite_existing);
  WorkspaceRequest wr;
  wr.sceneFile = test::resources() + "/scenes/iiwa7_allegro.scene.yaml";
  wr.handFile = copy;
  const Workspace ws = loadWorkspace(wr);
  std::filesystem::remove(copy);
  EXPECT_EQ(ws.armFile, std::filesystem::path(kArm).lexically_normal().string());
  EXPECT_EQ(ws.robot->dof(), 7 + 16);
  EXPECT_NEAR(ws.initialPosture[ws.robot->joint(ws.robot->jointIndex("A2")).variable], 0.5, 1e-12);
  const Eigen::Vector3d p0 =
    linkPose(*ws.robot, ws.initialPosture, ws.robot->linkIndex("link_0")).translation();
  EXPECT_LT((p0 - Eigen::Vector3d(0.1, -0.15, 0.752)).norm(), 1e-12);
}

TEST(RobotComposition, ASubtreeKeepsItsLinksJointsAndMimics)
{
  const RobotModel builtIn =
    loadUrdf(test::resources() + "/robots/graspbox_arm_hand/arm_hand.urdf");
  const RobotModel hand = subtreeRobot(builtIn, "palm");
  EXPECT_EQ(hand.link(hand.rootLink()).name, "palm");
  EXPECT_EQ(hand.dof(), 17); // the hand's 17 joints, 4 of them mimic (docs/builtin-model.md)
  EXPECT_EQ(static_cast<int>(hand.independentVariables().size()), 13);
  EXPECT_LT(hand.linkIndex("torso"), 0);
  EXPECT_THROW(subtreeRobot(builtIn, "no_such_link"), InvalidArgument);
}

TEST(FloatingHand, ThePalmIsPutExactlyOnAnyTarget)
{
  // The floating base's closed form, checked by forward kinematics of the result.
  const RobotModel robot = floatingRobot(loadUrdf(kHand));
  HandDescription hand;
  hand.floating = true;
  hand.palmLinkIndex = robot.linkIndex("palm");
  for (const std::string& n : floatingJointNames())
  {
    hand.arm.jointIndices.push_back(robot.jointIndex(n));
    hand.arm.variables.push_back(robot.joint(robot.jointIndex(n)).variable);
  }
  Random rng(3);
  for (int trial = 0; trial < 50; ++trial)
  {
    const Eigen::Isometry3d target = pose(rng.uniform(-1, 1), rng.uniform(-1, 1),
      rng.uniform(0, 1.5), rng.uniform(-3, 3), rng.uniform(-1.5, 1.5), rng.uniform(-3, 3));
    IkRequest req = palmIkRequest(hand, hand.arm.variables, target, { 1, 0 });
    Eigen::VectorXd seed = robot.neutral();
    for (int v = 0; v < robot.dof(); ++v)
      seed[v] = 0.5 *
        (robot.joint(robot.variableJoint(v)).lower + robot.joint(robot.variableJoint(v)).upper);
    const IkResult r = solvePalmIk(robot, hand, seed, req, rng);
    ASSERT_TRUE(r.success);
    const Eigen::Isometry3d got = linkPose(robot, r.q, hand.palmLinkIndex);
    EXPECT_LT((got.matrix() - target.matrix()).norm(), 1e-9);
  }
}

TEST(FloatingHand, TheBuiltInHandWithoutItsArmGraspsTheVaseAndThePhone)
{
  // The built-in hand cut from its arm, its hand file without `arm`: the palm pose is free, so
  // every nominal palm pose the GRC can take is reachable, and the grasps found pass both tests.
  namespace fs = std::filesystem;
  const std::string folder = test::resources() + "/robots/graspbox_arm_hand/";
  std::ifstream in(folder + "hand.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto armLine = text.find("\narm:");
  ASSERT_NE(armLine, std::string::npos);
  text.erase(armLine + 1, text.find('\n', armLine + 1) - armLine);
  const fs::path file = fs::temp_directory_path() / "graspbox-floating-hand.yaml";
  std::ofstream(file) << text;
  ASSERT_TRUE(handFileIsFloating(file.string()));
  const RobotModel hand = subtreeRobot(loadUrdf(folder + "arm_hand.urdf"), "palm");
  for (const char* object : { "vase.object.yaml", "cellular_phone.object.yaml" })
  {
    setenv("GRASPBOX_DATA_DIR", test::resources().c_str(), 1);
    WorkspaceRequest wr;
    wr.objectFile = test::resources() + "/objects/" + object;
    Workspace ws = loadWorkspace(wr);
    ws.robot = std::make_shared<const RobotModel>(floatingRobot(hand));
    ws.hand = std::make_shared<const HandDescription>(loadHandFile(file.string(), *ws.robot));
    ws.initialPosture = ws.robot->neutral();
    ws.models.reset();
    ASSERT_TRUE(ws.hand->floating);
    PlanRequest req = test::testPlanRequest();
    const PlanResult r = test::planGraspBounded(ws, req);
    ASSERT_TRUE(r.search.found()) << object << ": " << statusName(r.search.status);
    for (const PalmCandidate& c : r.search.palmCandidates)
      EXPECT_NE(c.rejection, PalmCandidate::Rejection::ArmIk) << object << ": " << c.reason;
    const Grasp& g = r.search.grasps.front();
    EXPECT_TRUE(g.closure.forceClosure && g.closure.holds) << object;
    // The palm is where the grasp says.
    EXPECT_LT(
      (linkPose(*ws.robot, g.q, ws.hand->palmLinkIndex).matrix() - g.palmPose.matrix()).norm(),
      1e-6)
      << object;
  }
  fs::remove(file);
}

TEST(FloatingHand, TheShippedFloatingAllegroWrapsTheCylinder)
{
  // resources/scenes/allegro_floating.scene.yaml: the Allegro hand file without an arm, its power
  // style on the project's cylinder (r 0.03 m, h 0.15 m, standing at (0.45, -0.25) on the table
  // top z = 0.75). Every contact must lie on that cylinder, found analytically.
  WorkspaceRequest wr;
  wr.sceneFile = test::resources() + "/scenes/allegro_floating.scene.yaml";
  const Workspace ws = loadWorkspace(wr);
  ASSERT_TRUE(ws.hand->floating);
  const PlanResult r = test::planWithSamples(ws, 100);
  ASSERT_TRUE(r.search.found()) << whyNoGrasp(r.search);
  const Grasp& g = r.search.grasps.front();
  EXPECT_EQ(g.styleId, 229);
  EXPECT_TRUE(g.closure.forceClosure && g.closure.holds);
  ASSERT_GE(g.contacts.size(), 4u);
  for (const Contact& c : g.contacts)
  {
    EXPECT_TRUE(onProjectCylinder(c.position)) << "contact at " << c.position.transpose();
  }
}

TEST(RobotComposition, TheShippedIiwaWithTheAllegroGraspsTheCylinder)
{
  // The composed robot plans like a single URDF: arm IK over the iiwa's seven joints, the
  // Allegro's best-fitting style (the tripod), both tests; its contacts on the analytic cylinder.
  WorkspaceRequest wr;
  wr.sceneFile = test::resources() + "/scenes/iiwa7_allegro.scene.yaml";
  const Workspace ws = loadWorkspace(wr);
  const PlanResult r = test::planWithSamples(ws, 100);
  ASSERT_TRUE(r.search.found()) << whyNoGrasp(r.search);
  const Grasp& g = r.search.grasps.front();
  EXPECT_TRUE(g.closure.forceClosure && g.closure.holds);
  for (const Contact& c : g.contacts)
  {
    EXPECT_TRUE(onProjectCylinder(c.position)) << "contact at " << c.position.transpose();
  }
  // The arm moved, the pedestal stayed: link_0 where the scene put it.
  EXPECT_LT((linkPose(*ws.robot, g.q, ws.robot->linkIndex("link_0")).translation() -
              Eigen::Vector3d(0.1, -0.15, 0.752))
              .norm(),
    1e-12);
}

TEST(RobotComposition, TheShippedIiwaWithTheAllegroGraspsYcbObjectsPlacedOnTheTable)
{
  // Two YCB scans without a pose, put at rest on the table by core: each grasped within 100 palm
  // samples, both tests passed, every contact on the 16k-triangle mesh (within 2 mm, by brute force
  // over its triangles), the palm's style one of the hand file's three.
  GRASPBOX_REQUIRE_SHARED(shared);
  for (const char* name : { "tomato_soup_can", "mustard_bottle" })
  {
    WorkspaceRequest wr;
    wr.sceneFile = test::resources() + "/scenes/iiwa7_allegro.scene.yaml";
    wr.objectFile = shared + "/models/objects/ycb/ycb/" + name + ".urdf";
    const Workspace ws = loadWorkspace(wr);
    const PlanResult r = test::planWithSamples(ws, 100);
    ASSERT_TRUE(r.search.found()) << name << ": " << whyNoGrasp(r.search);
    const Grasp& g = r.search.grasps.front();
    EXPECT_TRUE(g.closure.forceClosure && g.closure.holds) << name;
    EXPECT_TRUE(g.styleId == 229 || g.styleId == 221 || g.styleId == 213) << g.styleId;
    EXPECT_GE(g.contacts.size(), 2u);
    for (const Contact& c : g.contacts)
      EXPECT_LT(bench::distanceToMesh(*ws.object, c.position), 2e-3)
        << name << ": contact on " << ws.robot->link(c.link).name;
  }
}

TEST(FloatingHand, TheFloatingAllegroHasAnApproachPathToItsGrasp)
{
  // The path planner treats the virtual joints as an arm: roadmap to the touch pose, the straight
  // approach along d_r, the closing.
  WorkspaceRequest wr;
  wr.sceneFile = test::resources() + "/scenes/allegro_floating.scene.yaml";
  const Workspace ws = loadWorkspace(wr);
  const PlanResult plan = test::planWithSamples(ws, 100);
  ASSERT_TRUE(plan.search.found());
  const Grasp& g = plan.search.grasps.front();
  const PathResult path =
    test::planApproachBounded(pathProblemFor(ws, g, ws.initialPosture), test::testPathRequest());
  ASSERT_TRUE(path.found()) << path.reason;
  ASSERT_FALSE(path.trajectory.empty());
  // It ends in the grasp's posture, the palm where the grasp put it.
  const Eigen::VectorXd& last = path.trajectory.back().q;
  EXPECT_LT((last - g.q).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(RobotComposition, TheIiwaScenesHaveAnApproachPathToTheirGrasp)
{
  // Both composed iiwa7 robots (Allegro, BarrettHand with its couplings): a roadmap around the
  // table and the pedestal from the scene's initial posture to the touch pose, the approach along
  // d_r, the closing; from the start to the grasp's posture, every point within the joint limits
  // and keeping the mimic relations.
  for (const char* scene : { "iiwa7_allegro", "iiwa7_barrett" })
  {
    SCOPED_TRACE(scene);
    WorkspaceRequest wr;
    wr.sceneFile = test::resources() + "/scenes/" + scene + ".scene.yaml";
    const Workspace ws = loadWorkspace(wr);
    const PlanResult plan = test::planWithSamples(ws, 100);
    ASSERT_TRUE(plan.search.found()) << whyNoGrasp(plan.search);
    const Grasp& g = plan.search.grasps.front();
    const PathResult path =
      test::planApproachBounded(pathProblemFor(ws, g, ws.initialPosture), test::testPathRequest());
    ASSERT_TRUE(path.found()) << path.reason;
    ASSERT_FALSE(path.trajectory.empty());
    EXPECT_LT((path.trajectory.front().q - ws.initialPosture).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_LT((path.trajectory.back().q - g.q).cwiseAbs().maxCoeff(), 1e-6);
    for (const auto& point : path.trajectory)
    {
      EXPECT_TRUE(ws.robot->withinLimits(point.q));
      Eigen::VectorXd coupled = point.q;
      ws.robot->applyMimic(coupled);
      EXPECT_LT((coupled - point.q).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
}

TEST(FloatingHand, AFingerMustBeAChainBelowThePalm)
{
  // The floating Allegro hand file, broken two ways: a finger's contact link on another finger,
  // and the palm put on the index finger so that the other fingers leave it.
  namespace fs = std::filesystem;
  const std::string src = test::resources() + "/robots/allegro/allegro_floating.hand.yaml";
  std::ifstream in(src);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const RobotModel robot = floatingRobot(loadUrdf(kHand));
  auto expectError = [&](const std::string& from, const std::string& to, const std::string& what)
  {
    std::string t = text;
    const auto at = t.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    t.replace(at, from.size(), to);
    const auto robotLine = t.find("robot: ../iiwa7_allegro/allegro_hand/allegro_hand_right.urdf");
    ASSERT_NE(robotLine, std::string::npos);
    t.replace(robotLine,
      std::string("robot: ../iiwa7_allegro/allegro_hand/allegro_hand_right.urdf").size(),
      "robot: " + kHand);
    const fs::path file = fs::temp_directory_path() / "graspbox-broken.hand.yaml";
    std::ofstream(file) << t;
    try
    {
      loadHandFile(file.string(), robot);
      ADD_FAILURE() << "accepted: " << what;
    }
    catch (const LoadError& e)
    {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
    fs::remove(file);
  };
  expectError("contact_links: [link_3.0_tip], closing_joint: joint_2.0",
    "contact_links: [link_7.0_tip], closing_joint: joint_2.0",
    "finger 'index': contact link 'link_7.0_tip' is not moved by any of the finger's joints");
  expectError("palm_link: base_link", "palm_link: link_1.0",
    "finger 'thumb': joint 'joint_12.0' is not below the palm link 'link_1.0'");
}
