#pragma once
// Forward kinematics and Jacobians of a RobotModel, as free functions over (model, q) in the
// Pinocchio style: the model is immutable, the joint vector and the results belong to the caller.
//
// Joint vector q: one entry per movable joint (RobotModel::dof()), mimic joints included, in the
// model's variable order. Radians for revolute and continuous joints, metres for prismatic ones.
// FK takes every entry of q as given, mimic entries too: call RobotModel::applyMimic(q) first when
// the mimic joints must follow their leaders.
#include "model/RobotModel.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace graspbox
{

/// World pose of every link (indexed like RobotModel::links()). The root link is at `base`
/// (identity by default). A joint places its child at parentPose * origin * motion(q), where
/// motion is a rotation by q about `axis` (revolute, continuous), a translation by q along `axis`
/// (prismatic) or the identity (fixed). Continuous joints are not wrapped.
/// Throws InvalidArgument when q.size() != model.dof() or q has a non-finite entry.
std::vector<Eigen::Isometry3d> forwardKinematics(const RobotModel& model, const Eigen::VectorXd& q,
  const Eigen::Isometry3d& base = Eigen::Isometry3d::Identity());

/// The joints from the root to `link`, root first, fixed ones included: the chain that
/// chainKinematics walks. Throws InvalidArgument on a bad link index.
std::vector<int> chainJoints(const RobotModel& model, int link);

/// The world poses of the child links of `joints` (a chain from the root, root first, as
/// chainJoints gives it): poses[i] for joints[i], resized to fit, each the same product, bit for
/// bit, as forwardKinematics gives it. For loops that need one chain only (IK's tip and Jacobian).
/// Throws InvalidArgument on a bad q.
void chainKinematics(const RobotModel& model, const Eigen::VectorXd& q,
  const std::vector<int>& joints, std::vector<Eigen::Isometry3d>& poses,
  const Eigen::Isometry3d& base = Eigen::Isometry3d::Identity());

/// The Jacobian column of one movable joint for the world point p, given the pose of the joint's
/// child link: what linkJacobian adds (times the mimic multiplier) to the column of the joint's
/// leader.
Eigen::Matrix<double, 6, 1> jointJacobianColumn(
  const Joint& joint, const Eigen::Isometry3d& child, const Eigen::Vector3d& p);

/// World pose of one link (same conventions as forwardKinematics; only its chain is evaluated).
/// Throws InvalidArgument on a bad q or link index.
Eigen::Isometry3d linkPose(const RobotModel& model, const Eigen::VectorXd& q, int link,
  const Eigen::Isometry3d& base = Eigen::Isometry3d::Identity());

/// A mimic variable as an affine function of the non-mimic variable at the end of its chain of
/// leaders: q[variable] = multiplier * q[leader] + offset. For a non-mimic variable: itself, 1, 0.
struct MimicSource
{
  int leader = -1;
  double multiplier = 1.0;
  double offset = 0.0;
};
/// Throws InvalidArgument when `variable` is out of range.
MimicSource resolveMimic(const RobotModel& model, int variable);

/// Geometric Jacobian (6 x dof) of the point `pointInLink` (link frame, m) attached to `link`:
/// rows 0-2 the world-frame linear velocity of the point (m/s), rows 3-5 the world-frame angular
/// velocity of the link (rad/s), per unit velocity of each variable.
/// Columns are indexed by variable. Mimic coupling is folded into the leaders: a mimic joint's
/// motion contributes multiplier x (its own column) to the column of its ultimate non-mimic leader
/// (chains compose their multipliers), and the mimic variables' own columns are zero. So J * dq
/// is the point's velocity when the independent variables move by dq and the mimic variables
/// follow them. Joints not between the root and `link` give zero columns.
/// Throws InvalidArgument on a bad q, link index or non-finite point.
Eigen::MatrixXd linkJacobian(const RobotModel& model, const Eigen::VectorXd& q, int link,
  const Eigen::Vector3d& pointInLink = Eigen::Vector3d::Zero(),
  const Eigen::Isometry3d& base = Eigen::Isometry3d::Identity());

/// The same Jacobian from link poses already computed by forwardKinematics (no FK inside).
/// Throws InvalidArgument when poses.size() != number of links or the link index is bad.
Eigen::MatrixXd linkJacobian(const RobotModel& model, const std::vector<Eigen::Isometry3d>& poses,
  int link, const Eigen::Vector3d& pointInLink = Eigen::Vector3d::Zero());

} // namespace graspbox
