// The plan document (io/PlanJson): what it says of a plan, checked against the plan itself, and its
// best grasp read back as the grasp that was planned; bad documents are one-line errors naming the
// file, never a crash.
#include "BoundedRequests.h"
#include "TestSupport.h"
#include "io/PlanJson.h"
#include "planner/GraspPlanner.h"
#include "util/Error.h"

#include <functional>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace graspbox;

namespace
{

struct Planned
{
  Workspace ws;
  PlanResult plan;
  std::string json;
};

const Planned& vasePlan()
{
  static const Planned p = []
  {
    Planned out{ test::defaultWorkspace(), {}, {} };
    PlanRequest req = test::testPlanRequest();
    req.search.maxSamples = 40;
    out.plan = test::planGraspBounded(out.ws, req);
    out.json = planResultToJson(out.ws, out.plan, false);
    return out;
  }();
  return p;
}

std::string errorOf(const std::function<void()>& f)
{
  try
  {
    f();
  }
  catch (const LoadError& e)
  {
    return e.what();
  }
  return "(no LoadError)";
}

} // namespace

TEST(PlanJson, TheContextIsTheWorkspaces)
{
  const Planned& p = vasePlan();
  const PlanContext c = planContextOf(p.ws);
  EXPECT_EQ(c.robot, p.ws.robot.get());
  EXPECT_EQ(c.hand, p.ws.hand.get());
  EXPECT_EQ(c.initialPosture, p.ws.initialPosture);
  ASSERT_TRUE(c.objectPose.has_value());
  EXPECT_TRUE(c.objectPose->isApprox(p.ws.object->pose, 0.0));
}

TEST(PlanJson, TheDocumentSaysWhatThePlanFound)
{
  const Planned& p = vasePlan();
  ASSERT_TRUE(p.plan.search.found());
  const Grasp& g = p.plan.search.grasps.front();
  const nlohmann::json j = nlohmann::json::parse(p.json);
  EXPECT_TRUE(j.at("found").get<bool>());
  EXPECT_EQ(j.at("selected_style").at("id").get<int>(), g.styleId);
  EXPECT_EQ(j.at("samples").get<int>(), p.plan.search.samples);
  EXPECT_EQ(j.at("grasps").size(), p.plan.search.grasps.size());
  EXPECT_EQ(j.at("epsilon").get<double>(), g.closure.epsilon);
  EXPECT_EQ(j.at("contacts").size(), g.contacts.size());
  // Each joint by its name in the robot, written with every digit.
  const RobotModel& robot = *p.ws.robot;
  ASSERT_EQ(j.at("joints").size(), static_cast<std::size_t>(robot.dof()));
  for (int v = 0; v < robot.dof(); ++v)
    EXPECT_EQ(j.at("joints").at(robot.joint(robot.variableJoint(v)).name).get<double>(), g.q[v]);
  // The OCPs in the world: the object frame's centre moved by the object's pose.
  const Eigen::Isometry3d& T = p.ws.object->pose;
  ASSERT_EQ(j.at("ocps").size(), p.plan.search.ocps.size());
  const auto& c0 = j.at("ocps").at(0).at("center");
  const Eigen::Vector3d expected = T * p.plan.search.ocps[0].p_o;
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(c0.at(i).get<double>(), expected[i], 1e-15);
  EXPECT_FALSE(j.contains("timing_ms"));
  EXPECT_TRUE(nlohmann::json::parse(planResultToJson(p.ws, p.plan, true)).contains("timing_ms"));
}

TEST(PlanJson, TheBestGraspReadsBackAsPlanned)
{
  const Planned& p = vasePlan();
  const Grasp& g = p.plan.search.grasps.front();
  const test::TempDir dir;
  const Grasp back = loadPlanGrasp(dir.write("plan.json", p.json), planContextOf(p.ws));
  EXPECT_EQ(back.styleId, g.styleId);
  EXPECT_EQ(back.q, g.q); // every digit written, every digit read
  EXPECT_LT((back.palmPose.matrix() - g.palmPose.matrix()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((back.touchPalmPose.matrix() - g.touchPalmPose.matrix()).cwiseAbs().maxCoeff(), 1e-12);
  ASSERT_EQ(back.contacts.size(), g.contacts.size());
  for (std::size_t i = 0; i < g.contacts.size(); ++i)
  {
    EXPECT_EQ(back.contacts[i].link, g.contacts[i].link);
    EXPECT_EQ(back.contacts[i].position, g.contacts[i].position);
    EXPECT_EQ(back.contacts[i].normal, g.contacts[i].normal);
  }
}

TEST(PlanJson, AJointTheDocumentLeavesOutKeepsTheInitialPosture)
{
  const Planned& p = vasePlan();
  nlohmann::json j = nlohmann::json::parse(p.json);
  const RobotModel& robot = *p.ws.robot;
  const std::string name = robot.joint(robot.variableJoint(0)).name;
  j["joints"].erase(name);
  const Grasp back = graspFromPlanJson(j.dump(), "edited.json", planContextOf(p.ws));
  EXPECT_EQ(back.q[0], p.ws.initialPosture[0]);
  EXPECT_EQ(back.q[1], p.plan.search.grasps.front().q[1]);
}

TEST(PlanJson, BadDocumentsAreOneLineErrorsNamingTheFile)
{
  const Planned& p = vasePlan();
  const PlanContext c = planContextOf(p.ws);
  auto read = [&](const std::string& text)
  { return errorOf([&] { graspFromPlanJson(text, "doc.json", c); }); };
  EXPECT_EQ(read("{").rfind("doc.json: malformed JSON", 0), 0u) << read("{");
  EXPECT_EQ(read(R"({"found": false})"), "doc.json: the plan found no grasp");
  EXPECT_NE(read(R"({"found": true})").find("doc.json: not a plan document"), std::string::npos);
  nlohmann::json j = nlohmann::json::parse(p.json);
  j["joints"]["no_such_joint"] = 0.0;
  EXPECT_EQ(read(j.dump()), "doc.json: joint 'no_such_joint' is not a movable joint of the robot");
  // Nested deeper than InputLimits::maxJsonDepth (64): refused before it is parsed.
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const std::string e = read(deep);
  EXPECT_EQ(e.rfind("doc.json: ", 0), 0u) << e;
  EXPECT_NE(e.find("maxJsonDepth"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos);
  // Files: missing, and larger than InputLimits::maxJsonBytes (16 MiB).
  const test::TempDir dir;
  EXPECT_NE(errorOf([&] { loadPlanGrasp(dir.path("missing.json"), c); }).find("no such file"),
    std::string::npos);
  const std::string big = dir.write("big.json", p.json + std::string((16u << 20) + 1, ' '));
  const std::string b = errorOf([&] { loadPlanGrasp(big, c); });
  EXPECT_EQ(b.rfind(big + ": ", 0), 0u) << b;
  EXPECT_NE(b.find("maxJsonBytes"), std::string::npos) << b;
}
