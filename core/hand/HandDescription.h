#pragma once
// What the planner must know about a hand/arm beyond its URDF: the palm link (its frame is the
// palm frame of the GRCs), the arm chain, the fingers (joints, contact links, closing joints), the
// open posture used on the approach path, and the grasping styles. Names are kept alongside the
// RobotModel indices they resolve to, so a description can be written back (io/HandFile.h).
// File format: docs/hand-file.md.
#include "hand/GraspStyle.h"
#include "model/RobotComposition.h"
#include "model/RobotModel.h"

#include <Eigen/Core>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace graspbox
{

struct ArmDescription
{
  std::string baseLink;                 ///< the arm's fixed base (e.g. the torso)
  std::vector<std::string> joints;      ///< the arm's joints from the base to the palm
  std::vector<std::string> wristJoints; ///< the subset that orients the palm (paper: wrist norm)

  int baseLinkIndex = -1;
  std::vector<int> jointIndices;   ///< RobotModel joint indices of `joints`
  std::vector<int> variables;      ///< q indices of `joints`
  std::vector<int> wristVariables; ///< q indices of `wristJoints`
};

struct FingerDescription
{
  std::string name;                      ///< e.g. "thumb"
  std::vector<std::string> joints;       ///< every joint of the finger, mimic ones included
  std::vector<std::string> contactLinks; ///< links meant to touch the object (default for styles)
  std::string closingJoint;              ///< the joint closing the finger (default for styles)

  std::vector<int> jointIndices;
  std::vector<int> variables;
  std::vector<int> contactLinkIndices;
  int closingJointIndex = -1;
  int closingVariable = -1;
};

struct HandDescription
{
  int version = 1;        ///< format version the description was read with / is written as
  std::string sourceFile; ///< the file it was loaded from ("" when built in code)
  std::string robotFile;  ///< the robot URDF as written in the file (relative to that file)
  std::string palmLink;
  /// No arm in the file: the palm pose is free (the arm is floatingRobot's six virtual joints).
  bool floating = false;
  ArmDescription arm;
  std::vector<FingerDescription> fingers;
  /// Every hand joint's value with the fingers fully open (used on the approach path).
  std::map<std::string, double> openPosture;
  std::vector<GraspStyle> styles;
  /// The contact model and torsional friction gamma (m) of styles that set none; unset: the
  /// closure parameters' (point contacts).
  std::optional<ContactModel> contactModel;
  std::optional<double> torsionalFriction;
  ClosureDefaults closure; ///< defaults of the styles' closure parameters
  /// Couplings the URDF lacks (the file's `mimic` key); the robot must carry them (withMimics,
  /// as loadWorkspace applies them), which resolveHandDescription checks.
  std::vector<MimicCoupling> mimics;

  int palmLinkIndex = -1;
  /// Names of the hand's mimic joints (filled by resolveHandDescription).
  std::vector<std::string> mimicJoints;

  /// Index into `fingers`, -1 when absent.
  int fingerIndex(const std::string& name) const;
  /// nullptr when no style has this id.
  const GraspStyle* style(int id) const;
  /// q indices of every finger joint (mimic ones included), finger by finger.
  std::vector<int> handVariables() const;
  /// The palm and every link a finger joint moves (the links the search measures against the
  /// object), as `robot`'s link indices; needs a resolved description.
  std::vector<int> handLinks(const RobotModel& robot) const;
  /// The style's contact model: its own, else the hand's, else `fallback`.
  ContactModel contactModelOf(const GraspStyle& style, ContactModel fallback) const;
  /// The style's closure defaults: each field its own, else the hand's (unset when neither).
  ClosureDefaults closureOf(const GraspStyle& style) const;
  /// The style's torsional friction gamma (m): its own, else the hand's, else `fallback`.
  double torsionalFrictionOf(const GraspStyle& style, double fallback) const;
  /// The open posture of `style`: the hand's openPosture with the style's openPosture entries
  /// replacing it joint by joint. When the style lists any joint, the hand's entries for mimic
  /// joints (mimicJoints) the style does not list are left out: they follow their leaders
  /// (applyPosture derives them).
  std::map<std::string, double> openPostureOf(const GraspStyle& style) const;
};

/// Descriptions are equal when every named field is (sourceFile and the derived indices are not
/// compared).
bool operator==(const HandDescription& a, const HandDescription& b);
inline bool operator!=(const HandDescription& a, const HandDescription& b)
{
  return !(a == b);
}

/// Checks `hand` against `robot` and fills every index. Checks: palm and base links exist; arm
/// joints exist, are movable and lie between the base link and the palm; wrist joints are arm
/// joints; finger names are unique, finger joints exist, are movable, belong to one finger only and
/// are not arm joints; contact links exist; a closing joint is a non-mimic joint of its finger;
/// the open posture and every reference posture give every non-mimic hand joint, name only hand
/// joints, agree with the mimic relations (1e-6) and lie within the joint limits (1e-9); styles
/// have unique ids, a name, m_max > 0, a valid GRC (validateGrc), at least one finger, each known
/// and used once, closing signs of +-1.
/// Throws InvalidArgument with a one-line reason, e.g. "style 229: unknown joint 'x'".
void resolveHandDescription(HandDescription& hand, const RobotModel& robot);

/// q with the joints named in `posture` set to the given values, then every mimic variable derived
/// from its leader (RobotModel::applyMimic). Throws InvalidArgument when q.size() != robot.dof()
/// or a name is not a movable joint of `robot`.
Eigen::VectorXd applyPosture(
  const RobotModel& robot, const Eigen::VectorXd& q, const std::map<std::string, double>& posture);

} // namespace graspbox
