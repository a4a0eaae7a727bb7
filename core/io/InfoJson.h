#pragma once
// What `graspbox-cli info` reports of a workspace (planner/InfoReport.h makes it): the robot's
// joints and links, the object's solid properties, and whether the initial posture is collision
// free; and its JSON document, whose keys are documented in docs/cli.md and kept stable.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace graspbox
{

struct JointInfo
{
  std::string name;
  std::string type; ///< "revolute", "continuous", "prismatic"
  double lower = 0.0, upper = 0.0, velocity = 0.0;
  std::string mimic; ///< leader's name, "" when not a mimic joint
  double multiplier = 1.0, offset = 0.0;
};

struct ObjectInfo
{
  std::string name;
  std::size_t triangles = 0;
  double area = 0.0, volume = 0.0, mass = 0.0;
  bool closed = false;
  Eigen::Vector3d centerOfMass = Eigen::Vector3d::Zero(); ///< world frame
  Eigen::Vector3d boundsMin = Eigen::Vector3d::Zero(),
                  boundsMax = Eigen::Vector3d::Zero();    ///< world
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity(); ///< the object frame in the world
  bool placed = false; ///< put at rest on the support by the workspace (no pose given)
  std::string support; ///< the support link, when the workspace rested the object on one
  /// The object's stable rests on the support (each as the object's world pose resting so on the
  /// same spot), lowest centre of mass first, and the index of the one chosen (-1: none).
  std::vector<Eigen::Isometry3d> restPoses;
  std::vector<double> restHeights; ///< centre of mass above the support, m
  int rest = -1;
};

struct InfoReport
{
  std::string robotName, robotFile, handFile, sceneFile;
  std::string armFile;   ///< composed robots: the arm URDF (robotFile is then the hand's)
  std::string mountLink; ///< composed robots: the arm link the hand is mounted on
  bool floating = false; ///< a free-floating hand (its hand file has no arm)
  int dof = 0;
  int independentDof = 0;
  std::vector<JointInfo> joints; ///< movable joints, in joint-vector order
  std::vector<std::string> links;
  std::vector<int> styles; ///< grasp style ids of the hand description
  std::optional<ObjectInfo> object;
  bool initialPostureCollisionFree = false;
  std::vector<std::pair<std::string, std::string>> collisions;
};

/// The `info --json` document.
std::string toJson(const InfoReport& report);

} // namespace graspbox
