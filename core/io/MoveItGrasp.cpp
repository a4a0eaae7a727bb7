#include "io/MoveItGrasp.h"

#include "util/Error.h"
#include "util/Format.h"

#include <cmath>
#include <yaml-cpp/yaml.h>

namespace graspbox
{

namespace
{

std::string num(double v)
{
  if (!std::isfinite(v))
    throw InvalidArgument("moveit export: non-finite number");
  return formatExact(v);
}

struct Writer
{
  YAML::Emitter out;
  RosVersion ros;

  void header(const std::string& frameId)
  {
    out << YAML::Key << "header" << YAML::Value << YAML::BeginMap;
    if (ros == RosVersion::Ros1)
      out << YAML::Key << "seq" << YAML::Value << 0;
    out << YAML::Key << "stamp" << YAML::Value;
    duration(0.0);
    out << YAML::Key << "frame_id" << YAML::Value << YAML::DoubleQuoted << frameId;
    out << YAML::EndMap;
  }

  void duration(double seconds)
  {
    const long whole = static_cast<long>(std::floor(seconds));
    const long nanos = static_cast<long>(std::llround((seconds - whole) * 1e9));
    const bool one = ros == RosVersion::Ros1;
    out << YAML::BeginMap << YAML::Key << (one ? "secs" : "sec") << YAML::Value << whole
        << YAML::Key << (one ? "nsecs" : "nanosec") << YAML::Value << nanos << YAML::EndMap;
  }

  void numbers(const std::vector<double>& v)
  {
    out << YAML::Flow << YAML::BeginSeq;
    for (double x : v)
      out << num(x);
    out << YAML::EndSeq;
  }

  void vector3(const char* key, const Eigen::Vector3d& v)
  {
    out << YAML::Key << key << YAML::Value << YAML::BeginMap << YAML::Key << "x" << YAML::Value
        << num(v.x()) << YAML::Key << "y" << YAML::Value << num(v.y()) << YAML::Key << "z"
        << YAML::Value << num(v.z()) << YAML::EndMap;
  }

  void posture(const char* key, const MoveItGrasp& g, const std::vector<double>& positions)
  {
    if (positions.size() != g.handJoints.size())
      throw InvalidArgument("moveit export: a posture has " + std::to_string(positions.size()) +
        " positions for " + std::to_string(g.handJoints.size()) + " joints");
    out << YAML::Key << key << YAML::Value << YAML::BeginMap;
    header("");
    out << YAML::Key << "joint_names" << YAML::Value << YAML::Flow << g.handJoints;
    out << YAML::Key << "points" << YAML::Value << YAML::BeginSeq << YAML::BeginMap;
    out << YAML::Key << "positions" << YAML::Value;
    numbers(positions);
    for (const char* empty : { "velocities", "accelerations", "effort" })
      out << YAML::Key << empty << YAML::Value << YAML::Flow << YAML::BeginSeq << YAML::EndSeq;
    out << YAML::Key << "time_from_start" << YAML::Value;
    duration(g.postureTime);
    out << YAML::EndMap << YAML::EndSeq << YAML::EndMap;
  }

  void pose(const MoveItGrasp& g)
  {
    const Eigen::Quaterniond q(g.pose.rotation());
    out << YAML::Key << "grasp_pose" << YAML::Value << YAML::BeginMap;
    header(g.poseFrameId);
    out << YAML::Key << "pose" << YAML::Value << YAML::BeginMap;
    vector3("position", g.pose.translation());
    out << YAML::Key << "orientation" << YAML::Value << YAML::BeginMap << YAML::Key << "x"
        << YAML::Value << num(q.x()) << YAML::Key << "y" << YAML::Value << num(q.y()) << YAML::Key
        << "z" << YAML::Value << num(q.z()) << YAML::Key << "w" << YAML::Value << num(q.w())
        << YAML::EndMap;
    out << YAML::EndMap << YAML::EndMap;
  }

  void translation(const char* key, const MoveItTranslation& t)
  {
    out << YAML::Key << key << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "direction" << YAML::Value << YAML::BeginMap;
    header(t.frameId);
    vector3("vector", t.direction);
    out << YAML::EndMap;
    out << YAML::Key << "desired_distance" << YAML::Value << num(t.desiredDistance);
    out << YAML::Key << "min_distance" << YAML::Value << num(t.minDistance);
    out << YAML::EndMap;
  }

  void grasp(const MoveItGrasp& g)
  {
    out << YAML::BeginMap;
    out << YAML::Key << "id" << YAML::Value << YAML::DoubleQuoted << g.id;
    posture("pre_grasp_posture", g, g.preGraspPositions);
    posture("grasp_posture", g, g.graspPositions);
    pose(g);
    out << YAML::Key << "grasp_quality" << YAML::Value << num(g.quality);
    translation("pre_grasp_approach", g.approach);
    translation("post_grasp_retreat", g.retreat);
    translation("post_place_retreat", g.placeRetreat);
    out << YAML::Key << "max_contact_force" << YAML::Value << num(g.maxContactForce);
    out << YAML::Key << "allowed_touch_objects" << YAML::Value << YAML::Flow
        << g.allowedTouchObjects;
    out << YAML::EndMap;
  }
};

} // namespace

std::string moveItGraspsToYaml(const std::vector<MoveItGrasp>& grasps, RosVersion ros)
{
  Writer w{ {}, ros };
  w.out << YAML::BeginSeq;
  for (const MoveItGrasp& g : grasps)
    w.grasp(g);
  w.out << YAML::EndSeq;
  if (!w.out.good())
    throw InvalidArgument(std::string("moveit export: ") + w.out.GetLastError());
  return std::string(w.out.c_str()) + "\n";
}

} // namespace graspbox
