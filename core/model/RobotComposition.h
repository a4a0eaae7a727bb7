#pragma once
// Robots made of parts (docs/scenes.md, "Composing a robot"): an arm URDF and a hand URDF joined
// by a fixed mount joint from a named arm link to the hand's root, the arm's base placed in the
// world by a pose; and a free-floating hand, whose root is moved by six virtual joints (three
// prismatic, three revolute) so that every planner stage treats the free palm pose as an arm.
#include "model/RobotModel.h"

#include <Eigen/Geometry>

#include <set>
#include <string>
#include <vector>

namespace graspbox
{

/// Where the hand goes on the arm: its root link fixed to `link` at `transform` (the hand root's
/// frame in the arm link's frame).
struct RobotMount
{
  std::string link;
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
};

/// A coupling a URDF lacks (e.g. the BarrettHand's distal joints following their medial ones),
/// as a URDF <mimic>: q[joint] = multiplier * q[leader] + offset (rad or m).
struct MimicCoupling
{
  std::string joint;  ///< the follower
  std::string leader; ///< the joint it follows
  double multiplier = 1.0;
  double offset = 0.0;
};

/// The robot with `couplings` added as mimic relations. Throws InvalidArgument, naming the joint,
/// for an unknown or fixed joint or leader, a joint that follows itself, one that is already a
/// mimic joint (in the URDF or twice in `couplings`), or relations that form a cycle.
RobotModel withMimics(const RobotModel& robot, const std::vector<MimicCoupling>& couplings);

/// The name of the fixed joint composeRobots adds between the arm and the hand.
constexpr const char* kMountJointName = "graspbox_mount";
/// The root link a base pose or a floating base adds above the robot.
constexpr const char* kWorldLinkName = "graspbox_world";

/// The arm with the hand mounted on it, and the arm's root at `basePose` in the world (a fixed
/// joint from a new root link kWorldLinkName when basePose is not the identity). Link and joint
/// names must be unique across both files: a clash throws InvalidArgument naming the name and
/// both sources (`armSource`, `handSource`, e.g. their files). Geometry (meshes already resolved
/// against their own files) and mimic relations are kept.
RobotModel composeRobots(const RobotModel& arm, const std::string& armSource,
  const RobotModel& hand, const std::string& handSource, const RobotMount& mount,
  const Eigen::Isometry3d& basePose = Eigen::Isometry3d::Identity());

/// The robot placed at `basePose` in the world (as composeRobots does for the arm).
RobotModel placeRobot(const RobotModel& robot, const Eigen::Isometry3d& basePose);

/// The part of `robot` below `rootLink` (that link and every link under it, with their joints),
/// e.g. a hand cut from a combined arm-and-hand URDF. Throws InvalidArgument for an unknown link.
RobotModel subtreeRobot(const RobotModel& robot, const std::string& rootLink);

/// `link` and every link fixed to it through fixed joints, up or down the tree (e.g. a palm and
/// the links rigidly attached to it).
std::set<int> rigidlyAttachedLinks(const RobotModel& robot, int link);

/// The names of the six virtual joints of a floating base, in chain order: x, y, z (prismatic
/// along the world axes), then yaw, pitch, roll (revolute about z, y, x), so that the hand root's
/// pose is translation(x, y, z) * Rz(yaw) Ry(pitch) Rx(roll).
const std::vector<std::string>& floatingJointNames();

/// The hand with a floating base: kWorldLinkName, then the six virtual joints (with five virtual
/// links between them) down to the hand's root. The prismatic joints range over +-`reach` m
/// around the origin, the revolute ones over +-pi (yaw, roll) and +-pi/2 (pitch).
RobotModel floatingRobot(const RobotModel& hand, double reach = 3.0);

/// The values of the six floating joints that put the hand root at `rootPose` (rpy with pitch in
/// [-pi/2, pi/2]).
Eigen::Matrix<double, 6, 1> floatingJointValues(const Eigen::Isometry3d& rootPose);

} // namespace graspbox
