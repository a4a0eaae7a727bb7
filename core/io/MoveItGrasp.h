#pragma once
// moveit_msgs/Grasp messages as YAML (docs/moveit.md): the fields of the message, in its order,
// as a list of messages, the way `ros2 topic echo` (ROS 2) or `rostopic echo` (ROS 1) prints
// them, so that a node can load them with its message YAML reader. This file knows the message
// layout only; io/MoveItExport fills it from a plan.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace graspbox
{

/// moveit_msgs/GripperTranslation: a motion of the gripper along a direction.
struct MoveItTranslation
{
  std::string frameId;                                  ///< frame of `direction`
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ(); ///< unit vector
  double desiredDistance = 0.0;                         ///< m
  double minDistance = 0.0;                             ///< m
};

/// One moveit_msgs/Grasp.
struct MoveItGrasp
{
  std::string id;
  std::vector<std::string> handJoints;   ///< joint_names of both postures
  std::vector<double> preGraspPositions; ///< pre_grasp_posture (open hand), rad or m
  std::vector<double> graspPositions;    ///< grasp_posture (closed on the object)
  double postureTime = 0.5;              ///< time_from_start of each posture's one point, s
  std::string poseFrameId;               ///< grasp_pose.header.frame_id
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity(); ///< grasp_pose.pose
  double quality = 0.0;                                   ///< grasp_quality
  MoveItTranslation approach;                             ///< pre_grasp_approach
  MoveItTranslation retreat;                              ///< post_grasp_retreat
  MoveItTranslation placeRetreat;                         ///< post_place_retreat
  double maxContactForce = 0.0;                           ///< N
  std::vector<std::string> allowedTouchObjects;
};

enum class RosVersion
{
  Ros1, ///< header {seq, stamp {secs, nsecs}, frame_id}; durations {secs, nsecs}
  Ros2  ///< header {stamp {sec, nanosec}, frame_id}; durations {sec, nanosec}
};

/// The grasps as a YAML sequence of moveit_msgs/Grasp. Throws InvalidArgument for non-finite
/// numbers or postures whose sizes differ from handJoints.
std::string moveItGraspsToYaml(const std::vector<MoveItGrasp>& grasps, RosVersion ros);

} // namespace graspbox
