// moveit_msgs/Grasp export, read back with a YAML parser and checked against the plan it came from
// and the hand file read here directly: 13 non-mimic finger joints of the built-in hand (17 minus
// its 4 mimic joints), the style's open posture as the hand file writes it, the final joints, the
// palm pose (in the world, and composed back from the object frame), d_r from the intermediate
// palm pose, epsilon, f_max; the ROS 1 and ROS 2 layouts; batch files; refusals.
#include "BoundedRequests.h"
#include "io/BatchFile.h"
#include "io/MoveItExport.h"
#include "planner/GraspPlanner.h"
#include "util/Error.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

using namespace graspbox;
namespace fs = std::filesystem;

namespace
{

Eigen::Vector3d vec(const nlohmann::json& a)
{
  return { a.at(0).get<double>(), a.at(1).get<double>(), a.at(2).get<double>() };
}

Eigen::Vector3d xyz(const YAML::Node& n)
{
  return { n["x"].as<double>(), n["y"].as<double>(), n["z"].as<double>() };
}

Eigen::Quaterniond quat(const YAML::Node& n)
{
  return { n["w"].as<double>(), n["x"].as<double>(), n["y"].as<double>(), n["z"].as<double>() };
}

struct Planned
{
  Workspace ws = test::defaultWorkspace();
  std::string json;
  nlohmann::json plan;
  Planned()
  {
    PlanRequest r = test::testPlanRequest();
    r.search.maxSamples = 40;
    r.search.count = 2;
    json = planResultToJson(ws, test::planGraspBounded(ws, r), false);
    plan = nlohmann::json::parse(json);
  }
};

const Planned& planned()
{
  static const Planned p;
  return p;
}

} // namespace

TEST(MoveItExport, WorldFrameGraspsMatchThePlanAndTheHandFile)
{
  const Planned& p = planned();
  ASSERT_TRUE(p.plan.at("found").get<bool>());
  const YAML::Node doc = YAML::Load(moveItGraspsToYaml(
    moveItGraspsOfPlan(p.json, "plan.json", planContextOf(p.ws), {}), RosVersion::Ros2));
  ASSERT_TRUE(doc.IsSequence());
  ASSERT_EQ(doc.size(), p.plan.at("grasps").size());
  const YAML::Node handFile =
    YAML::LoadFile(test::resources() + "/robots/graspbox_arm_hand/hand.yaml");
  for (std::size_t i = 0; i < doc.size(); ++i)
  {
    const YAML::Node m = doc[i];
    const nlohmann::json& g = p.plan.at("grasps").at(i);
    EXPECT_EQ(m["id"].as<std::string>(), "grasp-" + std::to_string(i));
    // Postures: the 13 non-mimic finger joints; open = the style's open_posture in the hand file.
    std::map<std::string, double> open;
    for (const YAML::Node& s : handFile["styles"])
      if (s["id"].as<int>() == g.at("style").get<int>())
        open = s["open_posture"].as<std::map<std::string, double>>();
    ASSERT_FALSE(open.empty()) << "style " << g.at("style");
    const auto names = m["grasp_posture"]["joint_names"].as<std::vector<std::string>>();
    EXPECT_EQ(names.size(), 13u);
    EXPECT_EQ(m["pre_grasp_posture"]["joint_names"].as<std::vector<std::string>>(), names);
    const auto pre = m["pre_grasp_posture"]["points"][0]["positions"].as<std::vector<double>>();
    const auto fin = m["grasp_posture"]["points"][0]["positions"].as<std::vector<double>>();
    for (std::size_t j = 0; j < names.size(); ++j)
    {
      EXPECT_EQ(names[j].find("flex3"), std::string::npos) << "mimic joint " << names[j];
      EXPECT_DOUBLE_EQ(pre[j], open.at(names[j])) << names[j];
      EXPECT_DOUBLE_EQ(fin[j], g.at("joints").at(names[j]).get<double>()) << names[j];
    }
    EXPECT_EQ(m["grasp_posture"]["points"][0]["time_from_start"]["nanosec"].as<long>(), 500000000);
    // The palm pose in the world.
    EXPECT_EQ(m["grasp_pose"]["header"]["frame_id"].as<std::string>(), "world");
    const nlohmann::json& palm = g.at("palm_pose");
    EXPECT_LT((xyz(m["grasp_pose"]["pose"]["position"]) - vec(palm.at("position"))).norm(), 1e-12);
    const auto& qw = palm.at("quaternion_wxyz");
    const Eigen::Quaterniond q(qw.at(0).get<double>(), qw.at(1).get<double>(),
      qw.at(2).get<double>(), qw.at(3).get<double>());
    EXPECT_NEAR(std::abs(quat(m["grasp_pose"]["pose"]["orientation"]).dot(q)), 1.0, 1e-12);
    // d_r: the unit vector from the intermediate palm position to the palm position.
    const Eigen::Vector3d d =
      vec(palm.at("position")) - vec(g.at("intermediate_palm_pose").at("position"));
    const YAML::Node a = m["pre_grasp_approach"];
    EXPECT_LT((xyz(a["direction"]["vector"]) - d.normalized()).norm(), 1e-12);
    EXPECT_NEAR(a["desired_distance"].as<double>(), d.norm(), 1e-15);
    EXPECT_NEAR(a["min_distance"].as<double>(), 0.5 * d.norm(), 1e-15);
    EXPECT_EQ(xyz(m["post_grasp_retreat"]["direction"]["vector"]), Eigen::Vector3d::UnitZ());
    EXPECT_DOUBLE_EQ(m["post_grasp_retreat"]["desired_distance"].as<double>(), 0.1);
    EXPECT_DOUBLE_EQ(m["grasp_quality"].as<double>(), g.at("epsilon").get<double>());
    EXPECT_DOUBLE_EQ(
      m["max_contact_force"].as<double>(), g.at("closure").at("f_max").get<double>());
    EXPECT_EQ(m["allowed_touch_objects"][0].as<std::string>(), "object");
  }
}

TEST(MoveItExport, ObjectFrameComposesBackToTheWorldPose)
{
  const Planned& p = planned();
  MoveItExportRequest r;
  r.frame = MoveItExportRequest::Frame::Object;
  r.objectFrame = "vase";
  const YAML::Node m = YAML::Load(moveItGraspsToYaml(
    moveItGraspsOfPlan(p.json, "plan.json", planContextOf(p.ws), r), RosVersion::Ros2))[0];
  EXPECT_EQ(m["grasp_pose"]["header"]["frame_id"].as<std::string>(), "vase");
  // object_pose * (pose in the object frame) = the palm pose in the world.
  const nlohmann::json& op = p.plan.at("object_pose");
  Eigen::Isometry3d object = Eigen::Isometry3d::Identity();
  object.translation() = vec(op.at("position"));
  for (int row = 0; row < 3; ++row)
    object.linear().row(row) = vec(op.at("rotation").at(row)).transpose();
  Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
  local.translation() = xyz(m["grasp_pose"]["pose"]["position"]);
  local.linear() = quat(m["grasp_pose"]["pose"]["orientation"]).toRotationMatrix();
  const Eigen::Vector3d world = (object * local).translation();
  EXPECT_LT((world - vec(p.plan.at("grasps").at(0).at("palm_pose").at("position"))).norm(), 1e-9);
  // Upwards in the world, expressed in the object frame.
  EXPECT_LT((object.linear() * xyz(m["post_grasp_retreat"]["direction"]["vector"]) -
              Eigen::Vector3d::UnitZ())
              .norm(),
    1e-12);
  EXPECT_EQ(m["post_grasp_retreat"]["direction"]["header"]["frame_id"].as<std::string>(), "vase");
}

TEST(MoveItExport, Ros1LayoutHasSeqAndSecsNsecs)
{
  const Planned& p = planned();
  const YAML::Node m = YAML::Load(moveItGraspsToYaml(
    moveItGraspsOfPlan(p.json, "plan.json", planContextOf(p.ws), {}), RosVersion::Ros1))[0];
  EXPECT_EQ(m["grasp_pose"]["header"]["seq"].as<int>(), 0);
  EXPECT_TRUE(m["grasp_pose"]["header"]["stamp"]["secs"]);
  EXPECT_FALSE(m["grasp_pose"]["header"]["stamp"]["sec"]);
  EXPECT_EQ(m["grasp_posture"]["points"][0]["time_from_start"]["nsecs"].as<long>(), 500000000);
}

TEST(MoveItExport, BatchFilesGiveEveryFoundGraspWithItsObject)
{
  const Planned& p = planned();
  const fs::path file = fs::temp_directory_path() / ("graspbox_moveit_" + std::to_string(getpid()));
  fs::remove(file);
  {
    BatchFile f(file.string());
    f.appendPlan("/x/vase.object.yaml", 3, p.json);
    f.appendError("/x/missing.stl", 3, "/x/missing.stl: no such file");
    f.appendPlan("/x/vase.object.yaml", 4, p.json);
  }
  const std::vector<MoveItGrasp> g = moveItGraspsOfBatch(file.string(), planContextOf(p.ws), {});
  ASSERT_EQ(g.size(), 2 * p.plan.at("grasps").size());
  EXPECT_EQ(g.front().id, "vase/seed-3/grasp-0");
  EXPECT_EQ(g.back().id, "vase/seed-4/grasp-" + std::to_string(p.plan.at("grasps").size() - 1));
  EXPECT_EQ(g.front().allowedTouchObjects, std::vector<std::string>{ "vase" });
  std::ofstream(file, std::ios::app) << "not json\n";
  try
  {
    moveItGraspsOfBatch(file.string(), planContextOf(p.ws), {});
    FAIL() << "accepted";
  }
  catch (const LoadError& e)
  {
    EXPECT_NE(std::string(e.what()).find("line 4 is not a batch line"), std::string::npos)
      << e.what();
  }
  fs::remove(file);
}

TEST(MoveItExport, RefusesPlansWithoutGraspsAndWorkspacesWithoutHand)
{
  const Planned& p = planned();
  nlohmann::json none = p.plan;
  none["found"] = false;
  EXPECT_THROW(moveItGraspsOfPlan(none.dump(), "none.json", planContextOf(p.ws), {}), LoadError);
  EXPECT_THROW(moveItGraspsOfPlan("{", "bad.json", planContextOf(p.ws), {}), LoadError);
  Workspace noHand = p.ws;
  noHand.hand.reset();
  EXPECT_THROW(moveItGraspsOfPlan(p.json, "plan.json", planContextOf(noHand), {}), InvalidArgument);
}
