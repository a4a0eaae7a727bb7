#pragma once
// Planned grasps as moveit_msgs/Grasp (docs/moveit.md): from a `plan --json` document or a batch
// file, with the plan context's hand for the joint names and the style's open posture.
#include "io/MoveItGrasp.h"
#include "io/PlanJson.h"

#include <string>
#include <vector>

namespace graspbox
{

struct MoveItExportRequest
{
  /// World: grasp_pose and the translations in the world frame (`worldFrame`). Object: in the
  /// object's frame (`objectFrame`), from the plan's object_pose.
  enum class Frame
  {
    World,
    Object
  } frame = Frame::World;
  std::string worldFrame = "world";
  std::string objectFrame = "object"; ///< a batch uses each object's file stem instead
  double retreatDistance = 0.10;      ///< post_grasp_retreat: straight up, m
  double minDistanceFraction = 0.5;   ///< min_distance = this x desired_distance
  double postureTime = 0.5;           ///< time_from_start of each posture, s
  RosVersion ros = RosVersion::Ros2;
};

/// Every grasp of a plan document (`grasps`, best first): id "<idPrefix>grasp-<rank>". The hand's
/// joints are its non-mimic finger joints (HandDescription::handVariables without mimicJoints);
/// pre_grasp_posture is the style's open posture, grasp_posture the grasp's joints;
/// grasp_pose the palm link's pose; pre_grasp_approach from the intermediate palm pose to the palm
/// pose (d_r, the distance between them); post_grasp_retreat and post_place_retreat straight up
/// (world +z); grasp_quality epsilon; max_contact_force the grasp's f_max; allowed_touch_objects
/// the object's frame name. Throws LoadError naming `source` for a document that is not a plan
/// or found no grasp, InvalidArgument without a hand description.
std::vector<MoveItGrasp> moveItGraspsOfPlan(const std::string& planJson, const std::string& source,
  const PlanContext& context, const MoveItExportRequest& request, const std::string& idPrefix = "");

/// The grasps of every plan line of a batch file (error lines and plans without a grasp skipped),
/// ids "<object stem>/seed-<s>/grasp-<rank>", each with its object's file stem as object frame.
std::vector<MoveItGrasp> moveItGraspsOfBatch(
  const std::string& batchFile, const PlanContext& context, const MoveItExportRequest& request);

} // namespace graspbox
