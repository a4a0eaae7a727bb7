#pragma once
// A kinematic tree of links and joints, as read from a URDF. Immutable once built; per-query
// state (joint values, link poses) lives outside it, as in Pinocchio's Model/Data split.
#include "geometry/Mesh.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace graspbox
{

struct Geometry
{
  enum class Kind
  {
    Box,
    Cylinder,
    Sphere,
    Mesh
  };
  Kind kind = Kind::Box;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity(); ///< in the link frame
  Eigen::Vector3d size = Eigen::Vector3d::Zero();           ///< box edge lengths
  double radius = 0.0;                                      ///< cylinder, sphere
  double length = 0.0;                                      ///< cylinder (along local z)
  std::shared_ptr<const Mesh> mesh; ///< Kind::Mesh: vertices in the geometry frame, scale applied
  std::string meshFile;             ///< resolved absolute path, for display
  Eigen::Vector4d rgba{ 0.7, 0.7, 0.7, 1.0 };
  /// A triangle mesh of this geometry in the geometry frame (tessellates primitives).
  Mesh toMesh() const;
};

struct Link
{
  std::string name;
  std::vector<Geometry> visuals;
  std::vector<Geometry> collisions;
  double mass = 0.0;
  int parentJoint = -1; ///< index into RobotModel::joints(), -1 for the root
  std::vector<int> childJoints;
};

enum class JointType
{
  Fixed,
  Revolute,
  Continuous,
  Prismatic
};

struct Joint
{
  std::string name;
  JointType type = JointType::Fixed;
  int parentLink = -1;
  int childLink = -1;
  Eigen::Isometry3d origin =
    Eigen::Isometry3d::Identity();                 ///< child joint frame in parent link frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ(); ///< unit, in the joint frame
  double lower = 0.0, upper = 0.0; ///< rad or m; continuous: -pi..pi for sampling, unbounded for FK
  double velocity = 0.0;           ///< rad/s or m/s limit; 0 when the URDF gives none
  double effort = 0.0;
  int variable = -1; ///< index into the joint vector q, -1 for fixed joints
  // <mimic>: q[variable] = multiplier * q[mimicked's variable] + offset
  int mimicJoint = -1; ///< index into joints(), -1 when not a mimic joint
  double mimicMultiplier = 1.0;
  double mimicOffset = 0.0;
  bool movable() const
  {
    return type != JointType::Fixed;
  }
  bool isMimic() const
  {
    return mimicJoint >= 0;
  }
};

class RobotModel
{
public:
  RobotModel() = default;
  /// Builds the tree; validates it (one root, no cycles, known link names, finite values).
  /// Joints are re-ordered depth first from the root so that a parent joint always comes before
  /// its children; variables are numbered in that order. Throws InvalidArgument on a bad tree.
  RobotModel(std::string name, std::vector<Link> links, std::vector<Joint> joints);

  const std::string& name() const
  {
    return name_;
  }
  const std::vector<Link>& links() const
  {
    return links_;
  }
  const std::vector<Joint>& joints() const
  {
    return joints_;
  }
  const Link& link(int i) const
  {
    return links_.at(i);
  }
  const Joint& joint(int i) const
  {
    return joints_.at(i);
  }
  int rootLink() const
  {
    return root_;
  }
  /// -1 when absent.
  int linkIndex(const std::string& name) const;
  int jointIndex(const std::string& name) const;
  /// Number of movable joints, mimic joints included (the length of a joint vector q).
  int dof() const
  {
    return static_cast<int>(variableJoints_.size());
  }
  /// Joint index of variable v.
  int variableJoint(int v) const
  {
    return variableJoints_.at(v);
  }
  /// Variables that are not mimic joints (what a sampler or a path planner draws).
  const std::vector<int>& independentVariables() const
  {
    return independent_;
  }
  /// All zeros, clamped into the limits, mimic joints derived.
  Eigen::VectorXd neutral() const;
  /// Clamps every bounded variable to its limits.
  Eigen::VectorXd clamp(const Eigen::VectorXd& q) const;
  /// Overwrites every mimic variable from its leader (leaders may themselves be mimics).
  void applyMimic(Eigen::VectorXd& q) const;
  bool withinLimits(const Eigen::VectorXd& q, double tolerance = 1e-9) const;
  /// Links from the root to `link`, inclusive, in order.
  std::vector<int> chainTo(int link) const;
  /// Movable joints on the path from link `from` (an ancestor) down to link `to`.
  std::vector<int> jointsBetween(int from, int to) const;

private:
  std::string name_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  int root_ = -1;
  std::vector<int> variableJoints_;
  std::vector<int> independent_;
};

} // namespace graspbox
