// Forward kinematics and geometric Jacobians.
#include "model/Kinematics.h"

#include "util/Error.h"

#include <string>

namespace graspbox
{

namespace
{

void checkQ(const RobotModel& model, const Eigen::VectorXd& q, const char* fn)
{
  if (q.size() != model.dof())
    throw InvalidArgument(std::string(fn) + ": joint vector of size " + std::to_string(q.size()) +
      ", expected " + std::to_string(model.dof()));
  if (!q.allFinite())
    throw InvalidArgument(std::string(fn) + ": non-finite joint value");
}

void checkLink(const RobotModel& model, int link, const char* fn)
{
  if (link < 0 || link >= static_cast<int>(model.links().size()))
    throw InvalidArgument(
      std::string(fn) + ": link index " + std::to_string(link) + " out of range");
}

/// Child link pose in the parent link frame for joint j at value x.
Eigen::Isometry3d jointTransform(const Joint& j, double x)
{
  Eigen::Isometry3d T = j.origin;
  switch (j.type)
  {
    case JointType::Revolute:
    case JointType::Continuous:
      T.rotate(Eigen::AngleAxisd(x, j.axis));
      break;
    case JointType::Prismatic:
      T.translate(x * j.axis);
      break;
    case JointType::Fixed:
      break;
  }
  return T;
}

double jointValue(const Joint& j, const Eigen::VectorXd& q)
{
  return j.variable >= 0 ? q[j.variable] : 0.0;
}

} // namespace

std::vector<Eigen::Isometry3d> forwardKinematics(
  const RobotModel& model, const Eigen::VectorXd& q, const Eigen::Isometry3d& base)
{
  checkQ(model, q, "forwardKinematics");
  std::vector<Eigen::Isometry3d> poses(model.links().size(), Eigen::Isometry3d::Identity());
  poses[model.rootLink()] = base;
  // Joints are in depth-first order: a parent link's pose is always known before its children.
  for (const Joint& j : model.joints())
    poses[j.childLink] = poses[j.parentLink] * jointTransform(j, jointValue(j, q));
  return poses;
}

std::vector<int> chainJoints(const RobotModel& model, int link)
{
  checkLink(model, link, "chainJoints");
  std::vector<int> chain;
  for (int l = link; model.link(l).parentJoint >= 0;
       l = model.joint(model.link(l).parentJoint).parentLink)
    chain.push_back(model.link(l).parentJoint);
  return { chain.rbegin(), chain.rend() };
}

void chainKinematics(const RobotModel& model, const Eigen::VectorXd& q,
  const std::vector<int>& joints, std::vector<Eigen::Isometry3d>& poses,
  const Eigen::Isometry3d& base)
{
  checkQ(model, q, "chainKinematics");
  poses.resize(joints.size());
  for (std::size_t i = 0; i < joints.size(); ++i)
  {
    const Joint& j = model.joint(joints[i]);
    poses[i] = (i == 0 ? base : poses[i - 1]) * jointTransform(j, jointValue(j, q));
  }
}

Eigen::Isometry3d linkPose(
  const RobotModel& model, const Eigen::VectorXd& q, int link, const Eigen::Isometry3d& base)
{
  checkQ(model, q, "linkPose");
  checkLink(model, link, "linkPose");
  Eigen::Isometry3d T = base;
  for (int l : model.chainTo(link))
  {
    const int pj = model.link(l).parentJoint;
    if (pj >= 0)
    {
      const Joint& j = model.joint(pj);
      T = T * jointTransform(j, jointValue(j, q));
    }
  }
  return T;
}

MimicSource resolveMimic(const RobotModel& model, int variable)
{
  if (variable < 0 || variable >= model.dof())
    throw InvalidArgument("resolveMimic: variable " + std::to_string(variable) + " out of range");
  MimicSource s;
  int k = model.variableJoint(variable);
  while (model.joint(k).isMimic())
  {
    const Joint& j = model.joint(k);
    s.offset = s.multiplier * j.mimicOffset + s.offset;
    s.multiplier *= j.mimicMultiplier;
    k = j.mimicJoint;
  }
  s.leader = model.joint(k).variable;
  return s;
}

Eigen::MatrixXd linkJacobian(const RobotModel& model, const std::vector<Eigen::Isometry3d>& poses,
  int link, const Eigen::Vector3d& pointInLink)
{
  if (poses.size() != model.links().size())
    throw InvalidArgument("linkJacobian: " + std::to_string(poses.size()) + " poses for " +
      std::to_string(model.links().size()) + " links");
  checkLink(model, link, "linkJacobian");
  if (!pointInLink.allFinite())
    throw InvalidArgument("linkJacobian: non-finite point");
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(6, model.dof());
  const Eigen::Vector3d p = poses[link] * pointInLink;
  for (int ji : model.jointsBetween(model.rootLink(), link))
  {
    const Joint& j = model.joint(ji);
    const MimicSource s = resolveMimic(model, j.variable);
    J.col(s.leader) += s.multiplier * jointJacobianColumn(j, poses[j.childLink], p);
  }
  return J;
}

Eigen::Matrix<double, 6, 1> jointJacobianColumn(
  const Joint& j, const Eigen::Isometry3d& child, const Eigen::Vector3d& p)
{
  // The joint's own motion leaves its axis fixed, so the child's rotation maps it to the world.
  const Eigen::Vector3d axis = child.linear() * j.axis;
  Eigen::Matrix<double, 6, 1> col;
  if (j.type == JointType::Prismatic)
  {
    col.head<3>() = axis;
    col.tail<3>().setZero();
  }
  else
  {
    // Rotation about the axis through the joint frame's origin, which is the child's origin.
    col.head<3>() = axis.cross(p - child.translation());
    col.tail<3>() = axis;
  }
  return col;
}

Eigen::MatrixXd linkJacobian(const RobotModel& model, const Eigen::VectorXd& q, int link,
  const Eigen::Vector3d& pointInLink, const Eigen::Isometry3d& base)
{
  checkQ(model, q, "linkJacobian");
  return linkJacobian(model, forwardKinematics(model, q, base), link, pointInLink);
}

} // namespace graspbox
