// The approach path of Sec. V on the built-in scenes: collision freedom re-checked independently at
// a finer resolution, the ends, the translation along the approach, the table-edge detour (Fig.
// 12), error statuses, velocity limits, mimic joints, determinism, outputs.
#include "io/PathJson.h"
#include "test_path_support.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

using namespace graspbox;
using graspbox::test::firstTrajectoryCollision;
using graspbox::test::indexOf;
using graspbox::test::makePathScene;
using graspbox::test::testPathRequest;

namespace
{

// Every test that plans re-checks the trajectory at a quarter of the planner's resolution.
void expectCollisionFreeTrajectory(test::PathScene& s, const PathResult& r, double resolution)
{
  ASSERT_TRUE(r.found()) << r.reason;
  ASSERT_EQ(r.segments.size(), 3u);
  const std::size_t closeFrom = indexOf(r.trajectory, r.segments[2].waypoints.front());
  ASSERT_LT(closeFrom, r.trajectory.size());
  EXPECT_EQ(
    firstTrajectoryCollision(*s.world, r.trajectory, closeFrom, s.contactLinks, resolution / 4),
    "");
}

} // namespace

TEST(ApproachPath, DefaultSceneIsCollisionFreeAtAFinerResolution)
{
  auto s = makePathScene("default.scene.yaml");
  PathRequest req = testPathRequest();
  const PathResult r = test::planApproachBounded(s->problem, req);
  expectCollisionFreeTrajectory(*s, r, req.resolution);
  ASSERT_EQ(r.segments.size(), 3u) << r.reason;
  EXPECT_EQ(r.segments[0].name, "approach");
  EXPECT_EQ(r.segments[1].name, "translate");
  EXPECT_EQ(r.segments[2].name, "close");
}

TEST(ApproachPath, StartsAtTheStartAndEndsAtTheFinalGrasp)
{
  auto s = makePathScene("default.scene.yaml");
  const PathResult r = test::planApproachBounded(s->problem, testPathRequest());
  ASSERT_TRUE(r.found()) << r.reason;
  EXPECT_TRUE(test::isApprox(r.trajectory.front().q, s->problem.start, 0.0));
  EXPECT_TRUE(test::isApprox(r.trajectory.back().q, s->problem.finalPosture, 1e-12));
  EXPECT_EQ(r.trajectory.front().t, 0.0);
  // The hand is in the style's open posture at the intermediate goal: for the built-in style 229,
  // its reference posture with every flexion joint straightened (the thumb kept in opposition).
  const RobotModel& robot = *s->ws.robot;
  const GraspStyle* style = s->ws.hand->style(s->grasp.styleId);
  ASSERT_NE(style, nullptr);
  EXPECT_EQ(style->id, 229);
  for (const auto& [joint, reference] : style->referencePosture)
  {
    const double expected = joint.find("flex") != std::string::npos ? 0.0 : reference;
    EXPECT_NEAR(r.intermediateGoal[robot.joint(robot.jointIndex(joint)).variable], expected, 1e-12)
      << joint;
  }
}

TEST(ApproachPath, TranslationMovesThePalmAlongTheApproach)
{
  auto s = makePathScene("default.scene.yaml");
  const PathResult r = test::planApproachBounded(s->problem, testPathRequest());
  ASSERT_TRUE(r.found()) << r.reason;
  const auto& wp = r.segments[1].waypoints;
  const RobotModel& robot = *s->ws.robot;
  const int palm = s->ws.hand->palmLinkIndex;
  const Eigen::Vector3d p0 = s->problem.touchPalmPose.translation();
  const Eigen::Vector3d p1 = s->finalPalm.translation();
  // The grasp's approach length in steps of at most 2 mm.
  ASSERT_GT(s->approachLength, 0.01);
  ASSERT_EQ(wp.size(), static_cast<std::size_t>(std::ceil(s->approachLength / 0.002)) + 1);
  double previous = -1.0;
  for (const auto& q : wp)
  {
    const Eigen::Isometry3d T = linkPose(robot, q, palm);
    const Eigen::Vector3d d = T.translation() - p0;
    const double along = d.dot(s->approach);
    EXPECT_LT((d - along * s->approach).norm(), 2e-4); // on the line (IK tolerance 0.1 mm)
    EXPECT_GT(along, previous);                        // moving forward along d_r
    previous = along;
    EXPECT_LT(Eigen::AngleAxisd(T.linear().transpose() * s->finalPalm.linear()).angle(), 2e-3);
  }
  EXPECT_LT((linkPose(robot, wp.front(), palm).translation() - p0).norm(), 2e-4);
  EXPECT_LT((linkPose(robot, wp.back(), palm).translation() - p1).norm(), 1e-9);
  EXPECT_NEAR(previous, s->approachLength, 2e-4);
}

TEST(ApproachPath, TableEdgeSceneGoesAroundTheTable)
{
  auto s = makePathScene("table_edge.scene.yaml");
  PathRequest req = testPathRequest();
  const PathResult r = test::planApproachBounded(s->problem, req);
  expectCollisionFreeTrajectory(*s, r, req.resolution);
  EXPECT_FALSE(r.stats.straightLine);
  EXPECT_EQ(r.planner, "PRM");
  EXPECT_GT(r.stats.roadmapVertices, 2);
  EXPECT_EQ(r.roadmap.palmPositions.size(), r.roadmap.vertices.size());
  // Independently: the straight joint-space line from the start to the intermediate goal hits the
  // table.
  bool tableHit = false;
  const Eigen::VectorXd a = s->problem.start, b = r.intermediateGoal;
  for (int i = 0; i <= 400 && !tableHit; ++i)
  {
    s->world->setJointValues(a + (b - a) * (i / 400.0));
    for (const auto& [link, other] : s->world->checkRobot({}).pairs)
      tableHit = tableHit || other.find("table") != std::string::npos;
  }
  EXPECT_TRUE(tableHit);
  bool blocked = false;
  for (const auto& e : r.trace)
    blocked = blocked || (e.kind == "blocked" && e.segment == "approach");
  EXPECT_TRUE(blocked);
}

TEST(ApproachPath, OtherPlannersFindTheTableEdgePathToo)
{
  for (auto planner : { PathRequest::Planner::LazyPRM, PathRequest::Planner::RRTConnect })
  {
    auto s = makePathScene("table_edge.scene.yaml");
    PathRequest req = testPathRequest();
    req.planner = planner;
    const PathResult r = test::planApproachBounded(s->problem, req);
    expectCollisionFreeTrajectory(*s, r, req.resolution);
    EXPECT_EQ(r.planner, plannerName(planner));
  }
}

TEST(ApproachPath, StartInCollisionIsReported)
{
  auto s = makePathScene("default.scene.yaml");
  const RobotModel& robot = *s->ws.robot;
  // Arm raised 30 degrees forward from hanging with the elbow bent down into the table top:
  // checked independently to be in collision with the table first.
  Eigen::VectorXd q = robot.neutral();
  q[robot.joint(robot.jointIndex("r_shoulder_pitch")).variable] = -0.9;
  s->world->setJointValues(q);
  const CollisionReport report = s->world->checkRobot({});
  ASSERT_TRUE(report.inCollision);
  s->problem.start = q;
  const PathResult r = test::planApproachBounded(s->problem, testPathRequest());
  EXPECT_EQ(r.status, PathStatus::InvalidStart);
  EXPECT_NE(r.reason.find("in collision"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find(report.pairs.front().first), std::string::npos) << r.reason;
  EXPECT_TRUE(r.trajectory.empty());
}

TEST(ApproachPath, StartOutsideTheLimitsIsReported)
{
  auto s = makePathScene("default.scene.yaml");
  s->problem.start[0] = 5.0; // r_shoulder_pitch: limits -3 .. 1
  const PathResult r = test::planApproachBounded(s->problem, testPathRequest());
  EXPECT_EQ(r.status, PathStatus::InvalidStart);
  EXPECT_NE(r.reason.find("outside"), std::string::npos) << r.reason;
}

TEST(ApproachPath, UnreachableIntermediateGoalIsReported)
{
  auto s = makePathScene("default.scene.yaml");
  // 2 m behind the final palm pose along the approach: far beyond the arm's 0.61 m reach.
  s->problem.touchPalmPose.translation() = s->finalPalm.translation() - 2.0 * s->approach;
  const PathResult r = test::planApproachBounded(s->problem, testPathRequest());
  EXPECT_EQ(r.status, PathStatus::InvalidGoal);
  EXPECT_NE(r.reason.find("IK"), std::string::npos) << r.reason;
}

TEST(ApproachPath, GoalBlockedByTheObjectIsReported)
{
  auto s = makePathScene("default.scene.yaml");
  // A touch pose 3 cm beyond the final palm pose, where the palm rests on the vase: the palm
  // would start inside it.
  PathProblem p = s->problem;
  p.touchPalmPose.translation() += (s->approachLength + 0.03) * s->approach;
  const PathResult r = test::planApproachBounded(p, testPathRequest());
  EXPECT_EQ(r.status, PathStatus::InvalidGoal);
  EXPECT_NE(r.reason.find("object"), std::string::npos) << r.reason;
}

TEST(ApproachPath, TimeLimitBoundsAHopelessSearch)
{
  auto s = makePathScene("table_edge.scene.yaml");
  PathRequest req = testPathRequest();
  req.planner = PathRequest::Planner::RRTConnect;
  req.timeLimit = 0.05;
  req.rrtRange = 1e-3; // steps of 1 mrad: no path can be built in 50 ms
  const PathResult r = test::planApproachBounded(s->problem, req);
  EXPECT_EQ(r.status, PathStatus::Timeout);
  EXPECT_NE(r.reason.find("0.05 s"), std::string::npos) << r.reason;
}

TEST(ApproachPath, CancelStopsThePlannerWithAReason)
{
  // The table-edge scene needs the planner (its straight line is blocked, so start and goal are
  // not connected at once). A cancel flag that is set from the start stops each planner at its
  // first poll, long before its time limit.
  for (auto planner :
    { PathRequest::Planner::PRM, PathRequest::Planner::LazyPRM, PathRequest::Planner::RRTConnect })
  {
    auto s = makePathScene("table_edge.scene.yaml");
    PathRequest req = testPathRequest();
    req.planner = planner;
    req.timeLimit = 600.0;
    int polls = 0;
    req.cancelled = [&polls]
    {
      ++polls;
      return true;
    };
    const PathResult r = test::planApproachBounded(s->problem, req);
    EXPECT_EQ(r.status, PathStatus::Timeout) << plannerName(planner) << ": " << r.reason;
    EXPECT_EQ(r.reason, "cancelled") << plannerName(planner);
    EXPECT_GE(polls, 1);
    EXPECT_TRUE(r.trajectory.empty());
  }
}

TEST(ApproachPath, RoadmapBoundEndsTheSearchWithAReason)
{
  auto s = makePathScene("table_edge.scene.yaml");
  PathRequest req = testPathRequest();
  req.maxRoadmapVertices = 2; // start and goal only: they are not connected
  const PathResult r = test::planApproachBounded(s->problem, req);
  EXPECT_EQ(r.status, PathStatus::Failed);
  EXPECT_NE(r.reason.find("bound of 2 vertices"), std::string::npos) << r.reason;
}

TEST(ApproachPath, TrajectoryRespectsTheVelocityLimits)
{
  auto s = makePathScene("table_edge.scene.yaml");
  PathRequest req = testPathRequest();
  req.timing.velocityScale = 0.5;
  const PathResult r = test::planApproachBounded(s->problem, req);
  ASSERT_TRUE(r.found()) << r.reason;
  const RobotModel& robot = *s->ws.robot;
  double fastest = 0.0; // the largest fraction of a limit reached
  for (std::size_t k = 1; k < r.trajectory.size(); ++k)
  {
    const double dt = r.trajectory[k].t - r.trajectory[k - 1].t;
    ASSERT_GT(dt, 0.0);
    for (int v = 0; v < robot.dof(); ++v)
    {
      const double limit = 0.5 * robot.joint(robot.variableJoint(v)).velocity;
      const double speed = std::abs(r.trajectory[k].q[v] - r.trajectory[k - 1].q[v]) / dt;
      EXPECT_LE(speed, limit * (1 + 1e-9))
        << robot.joint(robot.variableJoint(v)).name << " at " << k;
      fastest = std::max(fastest, speed / limit);
    }
  }
  EXPECT_GT(fastest, 0.9); // and it is not needlessly slow: some joint runs near its limit
}

TEST(ApproachPath, MimicJointsFollowTheirLeadersAlongThePath)
{
  auto s = makePathScene("table_edge.scene.yaml");
  const PathResult r = test::planApproachBounded(s->problem, testPathRequest());
  ASSERT_TRUE(r.found()) << r.reason;
  const RobotModel& robot = *s->ws.robot;
  int mimics = 0;
  bool moved = false;
  for (const auto& j : robot.joints())
  {
    if (!j.isMimic())
      continue;
    ++mimics;
    const Joint& leader = robot.joint(j.mimicJoint);
    for (const auto& p : r.trajectory)
    {
      EXPECT_NEAR(p.q[j.variable], j.mimicMultiplier * p.q[leader.variable] + j.mimicOffset, 1e-12);
      moved = moved || std::abs(p.q[j.variable]) > 0.1;
    }
    for (const auto& v : r.roadmap.vertices)
      EXPECT_NEAR(v[j.variable], j.mimicMultiplier * v[leader.variable] + j.mimicOffset, 1e-12);
  }
  EXPECT_EQ(mimics, 4);
  EXPECT_TRUE(moved); // the roadmap's random hand postures move the mimic joints
}

TEST(ApproachPath, SameSeedGivesTheSameResult)
{
  for (auto planner : { PathRequest::Planner::PRM, PathRequest::Planner::RRTConnect })
  {
    PathRequest req = testPathRequest();
    req.planner = planner;
    req.seed = 7;
    auto s1 = makePathScene("table_edge.scene.yaml");
    const std::string a =
      pathResultToJson(*s1->ws.robot, test::planApproachBounded(s1->problem, req), false);
    auto s2 = makePathScene("table_edge.scene.yaml");
    const std::string b =
      pathResultToJson(*s2->ws.robot, test::planApproachBounded(s2->problem, req), false);
    EXPECT_TRUE(a == b) << plannerName(planner);
    EXPECT_NE(a.find("\"found\": true"), std::string::npos);
  }
}

TEST(ApproachPath, ObjectBoundsOnlySpeedUpTheChecks)
{
  // With and without the object's bounds the checks give the same verdicts, so the whole
  // (deterministic) result is the same. (RRTConnect, with few checks: without the bounds every
  // check tests every link against the exact mesh, too slow for a roadmap.)
  auto s1 = makePathScene("default.scene.yaml");
  auto s2 = makePathScene("default.scene.yaml");
  s2->problem.object = nullptr;
  PathRequest req = testPathRequest();
  req.planner = PathRequest::Planner::RRTConnect;
  const PathResult r1 = test::planApproachBounded(s1->problem, req);
  ASSERT_TRUE(r1.found()) << r1.reason;
  const std::string a = pathResultToJson(*s1->ws.robot, r1, false);
  const std::string b =
    pathResultToJson(*s2->ws.robot, test::planApproachBounded(s2->problem, req), false);
  EXPECT_TRUE(a == b);
}

TEST(ApproachPath, JsonAndCsvDescribeTheResult)
{
  auto s = makePathScene("table_edge.scene.yaml");
  const PathResult r = test::planApproachBounded(s->problem, testPathRequest());
  ASSERT_TRUE(r.found()) << r.reason;
  const RobotModel& robot = *s->ws.robot;
  const auto j = nlohmann::json::parse(pathResultToJson(robot, r, true));
  EXPECT_TRUE(j["found"].get<bool>());
  EXPECT_EQ(j["planner"], "PRM");
  ASSERT_EQ(j["segments"].size(), 3u);
  for (std::size_t i = 0; i < 3; ++i)
  {
    EXPECT_EQ(j["segments"][i]["name"], r.segments[i].name);
    EXPECT_EQ(j["segments"][i]["waypoints"], r.segments[i].waypoints.size());
  }
  ASSERT_EQ(j["trajectory"].size(), r.trajectory.size());
  EXPECT_EQ(j["trajectory"].back()["q"].size(), 24u);
  EXPECT_NEAR(j["trajectory"].back()["q"]["r_elbow_pitch"].get<double>(),
    r.trajectory.back().q[robot.joint(robot.jointIndex("r_elbow_pitch")).variable], 1e-11);
  EXPECT_EQ(j["roadmap"]["vertices"].size(), r.roadmap.vertices.size());
  EXPECT_EQ(j["roadmap"]["edges"].size(), r.roadmap.edges.size());
  EXPECT_GT(j["timing_ms"]["total"].get<double>(), 0.0);
  EXPECT_FALSE(nlohmann::json::parse(pathResultToJson(robot, r, false)).contains("timing_ms"));

  const std::string csv = trajectoryToCsv(robot, r.trajectory);
  std::istringstream in(csv);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("t,r_shoulder_pitch,", 0), 0u) << header;
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), 24);
  std::size_t lines = 0;
  while (std::getline(in, line))
    ++lines;
  EXPECT_EQ(lines, r.trajectory.size());
}

TEST(ApproachPath, RejectsBadInput)
{
  auto s = makePathScene("default.scene.yaml");
  PathProblem p = s->problem;
  p.start = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(test::planApproachBounded(p, testPathRequest()), InvalidArgument);
  PathRequest req = testPathRequest();
  req.resolution = 0.0;
  EXPECT_THROW(test::planApproachBounded(s->problem, req), InvalidArgument);
  p = s->problem;
  p.finalPalmPose->translation() += Eigen::Vector3d(0.01, 0, 0);
  EXPECT_THROW(test::planApproachBounded(p, testPathRequest()), InvalidArgument);
  EXPECT_THROW(parsePlanner("dijkstra"), InvalidArgument);
  EXPECT_EQ(parsePlanner("rrtconnect"), PathRequest::Planner::RRTConnect);
}

TEST(GraspWithPath, ABlockedApproachMovesOnToAnotherGrasp)
{
  // The iiwa7 + Allegro scene, seed 2: the best grasp's approach runs the wrist into the table
  // (planned directly here: InvalidGoal). With three grasp tries the search goes on and the path
  // reaches another grasp, whose final posture ends the trajectory.
  setenv("GRASPBOX_DATA_DIR", test::resources().c_str(), 1);
  WorkspaceRequest wr;
  wr.sceneFile = test::resources() + "/scenes/iiwa7_allegro.scene.yaml";
  const Workspace ws = loadWorkspace(wr);
  PlanRequest plan = test::testPlanRequest();
  plan.search.seed = 2;
  PathRequest path = testPathRequest();
  path.seed = 2;
  const PlanResult best = test::planGraspBounded(ws, plan);
  ASSERT_TRUE(best.search.found());
  const PathResult direct =
    test::planApproachBounded(pathProblemFor(ws, best.search.grasps[0], ws.initialPosture), path);
  ASSERT_EQ(direct.status, PathStatus::InvalidGoal) << direct.reason;

  const GraspPathResult one = planGraspWithPath(ws, plan, ws.initialPosture, path, 1);
  EXPECT_EQ(one.path.status, PathStatus::InvalidGoal);
  EXPECT_EQ(one.approachesTried, 1);
  EXPECT_EQ(one.path.reason, direct.reason);

  const GraspPathResult r = planGraspWithPath(ws, plan, ws.initialPosture, path, 3);
  ASSERT_EQ(r.path.status, PathStatus::Found) << r.path.reason;
  EXPECT_GE(r.approachesTried, 2);
  ASSERT_GE(r.grasp, 0);
  ASSERT_LT(r.grasp, static_cast<int>(r.plan.search.grasps.size()));
  const Grasp& reached = r.plan.search.grasps[r.grasp];
  EXPECT_FALSE(reached.q.isApprox(best.search.grasps[0].q, 1e-12));
  EXPECT_TRUE(r.path.trajectory.back().q.isApprox(reached.q, 1e-9));
  EXPECT_TRUE(r.path.trajectory.front().q.isApprox(ws.initialPosture, 1e-9));
}
