#pragma once
// A collision check for planners that test many postures of one robot: the verdict of
// CollisionWorld::checkRobot (self-collision without the allowed pairs, the environment, the object
// with excluded links), with link-link and link-object pairs whose bounding spheres are apart
// skipped. Link spheres bound each link's collision geometries (inflated by 1% + 1 mm); the object
// is bounded by a sphere and by boxes of slabs across its longest extent (object frame).
#include "collision/CollisionWorld.h"
#include "geometry/ObjectModel.h"
#include "model/RobotModel.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <utility>
#include <vector>

namespace graspbox
{

class SphereBroadPhase
{
public:
  /// Checks `robot` in `world` (which must hold the robot's allowed pairs and, when `object` is
  /// given, the object at object->pose). The world's robot state is changed by every query.
  SphereBroadPhase(const RobotModel& robot, CollisionWorld& world, const ObjectModel* object);
  /// True when posture q collides (robot-environment, robot-robot, robot-object except `excluded`).
  bool collides(const Eigen::VectorXd& q, const std::vector<int>& excluded = {});
  /// Every colliding pair at q, for a reason text (CollisionWorld::checkRobot itself).
  CollisionReport report(const Eigen::VectorXd& q, const std::vector<int>& excluded = {});
  /// collides() calls so far.
  long checks() const
  {
    return checks_;
  }

private:
  struct Sphere
  {
    int link = -1;
    Eigen::Vector3d center = Eigen::Vector3d::Zero(); // link frame
    double radius = 0.0;
  };
  static std::vector<Sphere> linkSpheres(const RobotModel& robot, int link);
  // Whether a sphere (world frame) can touch the object's solid.
  bool nearObject(const Eigen::Vector3d& center, double radius) const;

  const RobotModel& robot;
  CollisionWorld& world;
  long checks_ = 0;
  std::vector<std::vector<Sphere>> spheres; // per link
  std::vector<std::pair<int, int>> selfPairs;
  bool haveObjectBounds = false;
  std::vector<Eigen::AlignedBox3d> objectBoxes; // object frame
  Eigen::Isometry3d objectPoseInverse = Eigen::Isometry3d::Identity();
  Eigen::Vector3d objectCenter = Eigen::Vector3d::Zero(); // object frame, with objectRadius a bound
  double objectRadius = 0.0;
};

} // namespace graspbox
