#include "collision/CollisionWorld.h"

#include "model/Kinematics.h"
#include "util/Error.h"

namespace graspbox
{

CollisionWorld::CollisionWorld(std::shared_ptr<const CollisionModel> model)
  : model_(std::move(model))
{
  if (!model_)
    throw InvalidArgument("CollisionWorld: null collision model");
  poses_.assign(model_->linkCount(), Eigen::Isometry3d::Identity());
}

CollisionWorld::CollisionWorld(std::shared_ptr<const RobotModel> robot)
  : CollisionWorld(std::make_shared<const CollisionModel>(std::move(robot)))
{
}

const CollisionModel& CollisionWorld::collisionModel() const
{
  return *model_;
}

const std::shared_ptr<const CollisionModel>& CollisionWorld::collisionModelPtr() const
{
  return model_;
}

const RobotModel& CollisionWorld::model() const
{
  return model_->robot();
}

void CollisionWorld::setRobotState(const LinkPoses& linkPoses)
{
  if (linkPoses.size() != poses_.size())
    throw InvalidArgument("CollisionWorld::setRobotState: " + std::to_string(linkPoses.size()) +
      " poses for " + std::to_string(poses_.size()) + " links");
  for (const Eigen::Isometry3d& T : linkPoses)
    if (!T.matrix().allFinite())
      throw InvalidArgument("CollisionWorld::setRobotState: non-finite link pose");
  poses_ = linkPoses;
}

void CollisionWorld::setJointValues(const Eigen::VectorXd& q, const Eigen::Isometry3d& base)
{
  setRobotState(forwardKinematics(model_->robot(), q, base));
}

const LinkPoses& CollisionWorld::linkPoses() const
{
  return poses_;
}

DistanceResult CollisionWorld::linkObjectDistance(int link, const DistanceRequest& request) const
{
  return model_->linkObjectDistance(poses_, link, request);
}

bool CollisionWorld::linkCollidesObject(int link) const
{
  return model_->linkCollidesObject(poses_, link);
}

DistanceResult CollisionWorld::linkObstacleDistance(int link, int obstacle) const
{
  return model_->linkObstacleDistance(poses_, link, obstacle);
}

bool CollisionWorld::linksCollide(int a, int b) const
{
  return model_->linksCollide(poses_, a, b);
}

CollisionReport CollisionWorld::checkRobot(const CollisionCheckRequest& request) const
{
  return model_->checkRobot(poses_, request);
}

} // namespace graspbox
