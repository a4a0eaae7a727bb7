#include "model/RobotComposition.h"

#include "geometry/Rpy.h"
#include "util/Error.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace graspbox
{

namespace
{

/// The model's links and joints as plain input to the RobotModel constructor (derived fields
/// cleared), joint and link indices shifted by the given offsets.
void appendParts(const RobotModel& m, std::vector<Link>& links, std::vector<Joint>& joints)
{
  const int linkOffset = static_cast<int>(links.size());
  const int jointOffset = static_cast<int>(joints.size());
  for (Link l : m.links())
  {
    l.parentJoint = -1;
    l.childJoints.clear();
    links.push_back(std::move(l));
  }
  for (Joint j : m.joints())
  {
    j.parentLink += linkOffset;
    j.childLink += linkOffset;
    j.variable = -1;
    if (j.mimicJoint >= 0)
      j.mimicJoint += jointOffset;
    joints.push_back(std::move(j));
  }
}

void checkUnique(
  const RobotModel& a, const std::string& aSource, const RobotModel& b, const std::string& bSource)
{
  for (const Link& l : b.links())
    if (a.linkIndex(l.name) >= 0)
      throw InvalidArgument("link name '" + l.name + "' is in both " + aSource + " and " + bSource +
        "; rename it in one of them");
  for (const Joint& j : b.joints())
    if (a.jointIndex(j.name) >= 0)
      throw InvalidArgument("joint name '" + j.name + "' is in both " + aSource + " and " +
        bSource + "; rename it in one of them");
  for (const char* reserved : { kMountJointName, kWorldLinkName })
    if (a.linkIndex(reserved) >= 0 || b.linkIndex(reserved) >= 0 || a.jointIndex(reserved) >= 0 ||
      b.jointIndex(reserved) >= 0)
      throw InvalidArgument(std::string("'") + reserved +
        "' is a name Graspbox reserves for "
        "composed robots; " +
        aSource + " or " + bSource + " uses it");
}

Joint fixedJoint(const std::string& name, int parent, int child, const Eigen::Isometry3d& origin)
{
  Joint j;
  j.name = name;
  j.type = JointType::Fixed;
  j.parentLink = parent;
  j.childLink = child;
  j.origin = origin;
  return j;
}

/// A new root link kWorldLinkName above `robot`'s parts, joined to `root` by joint `name`.
void addWorldRoot(
  std::vector<Link>& links, std::vector<Joint>& joints, int root, const Eigen::Isometry3d& basePose)
{
  Link world;
  world.name = kWorldLinkName;
  links.push_back(world);
  joints.push_back(
    fixedJoint("graspbox_base_pose", static_cast<int>(links.size()) - 1, root, basePose));
}

} // namespace

RobotModel composeRobots(const RobotModel& arm, const std::string& armSource,
  const RobotModel& hand, const std::string& handSource, const RobotMount& mount,
  const Eigen::Isometry3d& basePose)
{
  checkUnique(arm, armSource, hand, handSource);
  const int mountLink = arm.linkIndex(mount.link);
  if (mountLink < 0)
    throw InvalidArgument("mount link '" + mount.link + "' is not a link of " + armSource);
  std::vector<Link> links;
  std::vector<Joint> joints;
  appendParts(arm, links, joints);
  const int handRoot = static_cast<int>(links.size()) + hand.rootLink();
  appendParts(hand, links, joints);
  joints.push_back(fixedJoint(kMountJointName, mountLink, handRoot, mount.transform));
  if (!basePose.isApprox(Eigen::Isometry3d::Identity(), 0.0))
    addWorldRoot(links, joints, arm.rootLink(), basePose);
  return RobotModel(arm.name() + "+" + hand.name(), std::move(links), std::move(joints));
}

RobotModel placeRobot(const RobotModel& robot, const Eigen::Isometry3d& basePose)
{
  if (robot.linkIndex(kWorldLinkName) >= 0)
    throw InvalidArgument(std::string("'") + kWorldLinkName + "' is a name Graspbox reserves");
  std::vector<Link> links;
  std::vector<Joint> joints;
  appendParts(robot, links, joints);
  addWorldRoot(links, joints, robot.rootLink(), basePose);
  return RobotModel(robot.name(), std::move(links), std::move(joints));
}

RobotModel subtreeRobot(const RobotModel& robot, const std::string& rootLink)
{
  const int root = robot.linkIndex(rootLink);
  if (root < 0)
    throw InvalidArgument("'" + rootLink + "' is not a link of " + robot.name());
  std::vector<int> newIndex(robot.links().size(), -1);
  std::vector<Link> links;
  std::vector<Joint> joints;
  std::vector<int> jointIndex(robot.joints().size(), -1), kept;
  std::vector<int> stack{ root };
  while (!stack.empty())
  {
    const int l = stack.back();
    stack.pop_back();
    newIndex[l] = static_cast<int>(links.size());
    Link copy = robot.link(l);
    copy.parentJoint = -1;
    copy.childJoints.clear();
    links.push_back(std::move(copy));
    for (int j : robot.link(l).childJoints)
    {
      jointIndex[j] = static_cast<int>(kept.size());
      kept.push_back(j);
      stack.push_back(robot.joint(j).childLink);
    }
  }
  for (int j : kept)
  {
    Joint copy = robot.joint(j);
    copy.parentLink = newIndex[copy.parentLink];
    copy.childLink = newIndex[copy.childLink];
    copy.variable = -1;
    if (copy.mimicJoint >= 0)
    {
      if (jointIndex[copy.mimicJoint] < 0)
        throw InvalidArgument("joint '" + copy.name + "' mimics '" +
          robot.joint(copy.mimicJoint).name + "', which is not below '" + rootLink + "'");
      copy.mimicJoint = jointIndex[copy.mimicJoint];
    }
    joints.push_back(std::move(copy));
  }
  return RobotModel(robot.name() + " from " + rootLink, std::move(links), std::move(joints));
}

std::set<int> rigidlyAttachedLinks(const RobotModel& robot, int link)
{
  std::set<int> group{ link };
  std::vector<int> todo{ link };
  while (!todo.empty())
  {
    const int l = todo.back();
    todo.pop_back();
    std::vector<int> joints = robot.link(l).childJoints;
    if (robot.link(l).parentJoint >= 0)
      joints.push_back(robot.link(l).parentJoint);
    for (int j : joints)
    {
      const Joint& jt = robot.joint(j);
      const int other = jt.childLink == l ? jt.parentLink : jt.childLink;
      if (!jt.movable() && group.insert(other).second)
        todo.push_back(other);
    }
  }
  return group;
}

const std::vector<std::string>& floatingJointNames()
{
  static const std::vector<std::string> names = { "graspbox_float_x", "graspbox_float_y",
    "graspbox_float_z", "graspbox_float_yaw", "graspbox_float_pitch", "graspbox_float_roll" };
  return names;
}

RobotModel withMimics(const RobotModel& robot, const std::vector<MimicCoupling>& couplings)
{
  std::vector<Link> links;
  std::vector<Joint> joints;
  appendParts(robot, links, joints);
  auto movable = [&](const std::string& name, const std::string& what)
  {
    const int j = robot.jointIndex(name);
    if (j < 0)
      throw InvalidArgument("mimic: unknown " + what + " '" + name + "'");
    if (robot.joint(j).type == JointType::Fixed)
      throw InvalidArgument("mimic: " + what + " '" + name + "' is a fixed joint");
    return j;
  };
  for (const MimicCoupling& c : couplings)
  {
    const int j = movable(c.joint, "joint");
    const int leader = movable(c.leader, "leader of '" + c.joint + "'");
    if (j == leader)
      throw InvalidArgument("mimic: joint '" + c.joint + "' cannot follow itself");
    if (joints[j].mimicJoint >= 0)
      throw InvalidArgument("mimic: joint '" + c.joint + "' already follows '" +
        robot.joint(joints[j].mimicJoint).name + "'");
    if (!std::isfinite(c.multiplier) || !std::isfinite(c.offset))
      throw InvalidArgument("mimic: joint '" + c.joint + "': multiplier and offset must be finite");
    joints[j].mimicJoint = leader;
    joints[j].mimicMultiplier = c.multiplier;
    joints[j].mimicOffset = c.offset;
  }
  // A chain of leaders longer than the number of joints runs in a circle.
  for (const MimicCoupling& c : couplings)
  {
    int at = robot.jointIndex(c.joint);
    for (std::size_t steps = 0; at >= 0 && joints[at].mimicJoint >= 0; ++steps)
    {
      if (steps > joints.size())
        throw InvalidArgument("mimic: joint '" + c.joint + "' is part of a cycle of mimic joints");
      at = joints[at].mimicJoint;
    }
  }
  return RobotModel(robot.name(), std::move(links), std::move(joints));
}

RobotModel floatingRobot(const RobotModel& hand, double reach)
{
  for (const std::string& n : floatingJointNames())
    if (hand.jointIndex(n) >= 0 || hand.linkIndex(n) >= 0)
      throw InvalidArgument("'" + n + "' is a name Graspbox reserves for floating hands");
  if (hand.linkIndex(kWorldLinkName) >= 0)
    throw InvalidArgument(std::string("'") + kWorldLinkName + "' is a name Graspbox reserves");
  std::vector<Link> links;
  std::vector<Joint> joints;
  appendParts(hand, links, joints);
  const int handRoot = hand.rootLink();
  Link world;
  world.name = kWorldLinkName;
  links.push_back(world);
  int parent = static_cast<int>(links.size()) - 1;
  const Eigen::Vector3d axes[6] = { Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
    Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(),
    Eigen::Vector3d::UnitX() };
  const double limits[6] = { reach, reach, reach, M_PI, M_PI / 2, M_PI };
  for (int i = 0; i < 6; ++i)
  {
    int child = handRoot;
    if (i < 5)
    {
      Link l;
      l.name = floatingJointNames()[i] + "_link";
      links.push_back(l);
      child = static_cast<int>(links.size()) - 1;
    }
    Joint j = fixedJoint(floatingJointNames()[i], parent, child, Eigen::Isometry3d::Identity());
    j.type = i < 3 ? JointType::Prismatic : JointType::Revolute;
    j.axis = axes[i];
    j.lower = -limits[i];
    j.upper = limits[i];
    j.velocity = i < 3 ? 0.5 : 1.0;
    j.effort = 100.0;
    joints.push_back(j);
    parent = child;
  }
  return RobotModel(hand.name() + " (floating)", std::move(links), std::move(joints));
}

Eigen::Matrix<double, 6, 1> floatingJointValues(const Eigen::Isometry3d& rootPose)
{
  const Eigen::Vector3d rpy = rpyFromRotation(rootPose.linear());
  Eigen::Matrix<double, 6, 1> q;
  q << rootPose.translation(), rpy.z(), rpy.y(), rpy.x(); // x, y, z, yaw, pitch, roll
  return q;
}

} // namespace graspbox
