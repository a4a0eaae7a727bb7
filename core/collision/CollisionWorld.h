#pragma once
// The per-call state of collision queries: one robot state (link poses) over a shared, immutable
// CollisionModel (collision/CollisionModel.h), in the Model/Data style of Pinocchio. A world is
// cheap to make (one pose per link); each plan, search or path makes its own and changes only
// its own, so that any number of them can query one model on as many threads.
#include "collision/CollisionModel.h"

namespace graspbox
{

class CollisionWorld
{
public:
  /// The robot at the zero pose (every link at identity) until setRobotState. Throws
  /// InvalidArgument for a null model.
  explicit CollisionWorld(std::shared_ptr<const CollisionModel> model);
  /// A world over a model of the robot alone (no obstacle, no object, no allowed pair).
  explicit CollisionWorld(std::shared_ptr<const RobotModel> robot);

  /// The model: its facts (links with geometry, obstacles, object, allowed pairs) are read there.
  const CollisionModel& collisionModel() const;
  const std::shared_ptr<const CollisionModel>& collisionModelPtr() const;
  /// The robot of the collision model.
  const RobotModel& model() const;

  /// World pose of every link (as forwardKinematics returns them). Throws InvalidArgument on a
  /// size mismatch or non-finite pose.
  void setRobotState(const LinkPoses& linkPoses);
  /// forwardKinematics(model, q, base) then setRobotState. q taken as given (apply mimic first).
  void setJointValues(
    const Eigen::VectorXd& q, const Eigen::Isometry3d& base = Eigen::Isometry3d::Identity());
  const LinkPoses& linkPoses() const;

  // The model's queries (collision/CollisionModel.h) at this world's robot state.
  DistanceResult linkObjectDistance(int link, const DistanceRequest& request = {}) const;
  bool linkCollidesObject(int link) const;
  DistanceResult linkObstacleDistance(int link, int obstacle) const;
  bool linksCollide(int a, int b) const;
  CollisionReport checkRobot(const CollisionCheckRequest& request = {}) const;

private:
  std::shared_ptr<const CollisionModel> model_;
  LinkPoses poses_;
};

} // namespace graspbox
