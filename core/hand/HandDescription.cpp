#include "hand/HandDescription.h"

#include "model/RobotComposition.h"
#include "util/Error.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace graspbox
{

int HandDescription::fingerIndex(const std::string& name) const
{
  for (std::size_t i = 0; i < fingers.size(); ++i)
    if (fingers[i].name == name)
      return static_cast<int>(i);
  return -1;
}

const GraspStyle* HandDescription::style(int id) const
{
  for (const auto& s : styles)
    if (s.id == id)
      return &s;
  return nullptr;
}

std::vector<int> HandDescription::handVariables() const
{
  std::vector<int> v;
  for (const auto& f : fingers)
    v.insert(v.end(), f.variables.begin(), f.variables.end());
  return v;
}

std::vector<int> HandDescription::handLinks(const RobotModel& robot) const
{
  std::vector<int> links{ palmLinkIndex };
  for (const FingerDescription& f : fingers)
    for (int j : f.jointIndices)
      links.push_back(robot.joint(j).childLink);
  return links;
}

std::map<std::string, double> HandDescription::openPostureOf(const GraspStyle& style) const
{
  std::map<std::string, double> posture = openPosture;
  if (style.openPosture.empty())
    return posture;
  for (const auto& name : mimicJoints)
    if (!style.openPosture.count(name))
      posture.erase(name);
  for (const auto& [joint, value] : style.openPosture)
    posture[joint] = value;
  return posture;
}

namespace
{

bool sameArm(const ArmDescription& a, const ArmDescription& b)
{
  return a.baseLink == b.baseLink && a.joints == b.joints && a.wristJoints == b.wristJoints;
}

bool sameFinger(const FingerDescription& a, const FingerDescription& b)
{
  return a.name == b.name && a.joints == b.joints && a.contactLinks == b.contactLinks &&
    a.closingJoint == b.closingJoint;
}

std::string quoted(const std::string& s)
{
  return "'" + s + "'";
}

int needLink(const RobotModel& robot, const std::string& name, const std::string& what)
{
  const int i = robot.linkIndex(name);
  if (i < 0)
    throw InvalidArgument(what + ": unknown link " + quoted(name));
  return i;
}

int needMovableJoint(const RobotModel& robot, const std::string& name, const std::string& what)
{
  const int i = robot.jointIndex(name);
  if (i < 0)
    throw InvalidArgument(what + ": unknown joint " + quoted(name));
  if (!robot.joint(i).movable())
    throw InvalidArgument(what + ": joint " + quoted(name) + " is fixed");
  return i;
}

// A posture over the hand joints: known, hand joints only, every non-mimic hand joint given,
// mimic values consistent, within limits.
void checkPosture(const RobotModel& robot, const std::map<std::string, double>& posture,
  const std::set<int>& handJoints, const std::string& what)
{
  Eigen::VectorXd q = robot.neutral();
  for (const auto& [name, value] : posture)
  {
    const int j = needMovableJoint(robot, name, what);
    if (!handJoints.count(j))
      throw InvalidArgument(what + ": joint " + quoted(name) + " is not a finger joint");
    if (!std::isfinite(value))
      throw InvalidArgument(what + ": joint " + quoted(name) + " value is not finite");
    q[robot.joint(j).variable] = value;
  }
  for (int j : handJoints)
    if (!robot.joint(j).isMimic() && !posture.count(robot.joint(j).name))
      throw InvalidArgument(what + ": misses joint " + quoted(robot.joint(j).name));
  Eigen::VectorXd derived = q;
  robot.applyMimic(derived);
  for (const auto& [name, value] : posture)
  {
    const Joint& jt = robot.joint(robot.jointIndex(name));
    if (jt.isMimic() && std::abs(derived[jt.variable] - value) > 1e-6)
      throw InvalidArgument(what + ": mimic joint " + quoted(name) + " = " + std::to_string(value) +
        " disagrees with its leader (" + std::to_string(derived[jt.variable]) + ")");
    if (jt.type != JointType::Continuous && (value < jt.lower - 1e-9 || value > jt.upper + 1e-9))
      throw InvalidArgument(what + ": joint " + quoted(name) + " = " + std::to_string(value) +
        " outside its limits [" + std::to_string(jt.lower) + ", " + std::to_string(jt.upper) + "]");
  }
}

} // namespace

bool operator==(const HandDescription& a, const HandDescription& b)
{
  if (a.version != b.version || a.robotFile != b.robotFile || a.palmLink != b.palmLink ||
    !sameArm(a.arm, b.arm) || a.fingers.size() != b.fingers.size() ||
    a.openPosture != b.openPosture || a.styles != b.styles || a.contactModel != b.contactModel ||
    a.torsionalFriction != b.torsionalFriction || a.floating != b.floating)
    return false;
  for (std::size_t i = 0; i < a.fingers.size(); ++i)
    if (!sameFinger(a.fingers[i], b.fingers[i]))
      return false;
  return true;
}

namespace
{

/// A finger is a chain below the palm: each of its joints below the palm's rigid group, each
/// contact link moved by one of its joints.
void checkFingerChain(const RobotModel& robot, const HandDescription& hand,
  const FingerDescription& f, const std::string& what)
{
  const std::set<int> palm = rigidlyAttachedLinks(robot, hand.palmLinkIndex);
  auto below = [&](int link)
  {
    const std::vector<int> chain = robot.chainTo(link);
    return std::any_of(chain.begin(), chain.end(), [&](int l) { return palm.count(l) > 0; });
  };
  for (int j : f.jointIndices)
    if (!below(robot.joint(j).parentLink))
      throw InvalidArgument(what + ": joint " + quoted(robot.joint(j).name) +
        " is not below the palm link " + quoted(hand.palmLink) + " (the chain leaves the hand)");
  for (std::size_t k = 0; k < f.contactLinkIndices.size(); ++k)
  {
    const std::vector<int> chain = robot.chainTo(f.contactLinkIndices[k]);
    const bool moved = std::any_of(f.jointIndices.begin(), f.jointIndices.end(),
      [&](int j)
      { return std::find(chain.begin(), chain.end(), robot.joint(j).childLink) != chain.end(); });
    if (!moved)
      throw InvalidArgument(what + ": contact link " + quoted(f.contactLinks[k]) +
        " is not moved by any of the finger's joints");
  }
}

} // namespace

namespace
{

// The arm's joints between its base link and the palm; returns them.
std::set<int> resolveArm(HandDescription& hand, const RobotModel& robot)
{
  ArmDescription& arm = hand.arm;
  arm.baseLinkIndex = needLink(robot, arm.baseLink, "arm");
  if (arm.joints.empty())
    throw InvalidArgument("arm: no joints");
  const std::vector<int> chain = robot.jointsBetween(arm.baseLinkIndex, hand.palmLinkIndex);
  arm.jointIndices.clear();
  arm.variables.clear();
  arm.wristVariables.clear();
  std::set<int> armJoints;
  for (const auto& name : arm.joints)
  {
    const int j = needMovableJoint(robot, name, "arm");
    if (std::find(chain.begin(), chain.end(), j) == chain.end())
      throw InvalidArgument("arm: joint " + quoted(name) + " is not between base link " +
        quoted(arm.baseLink) + " and palm link " + quoted(hand.palmLink));
    if (!armJoints.insert(j).second)
      throw InvalidArgument("arm: joint " + quoted(name) + " listed twice");
    arm.jointIndices.push_back(j);
    arm.variables.push_back(robot.joint(j).variable);
  }
  for (const auto& name : arm.wristJoints)
  {
    const int j = needMovableJoint(robot, name, "arm: wrist_joints");
    if (!armJoints.count(j))
      throw InvalidArgument("arm: wrist joint " + quoted(name) + " is not an arm joint");
    arm.wristVariables.push_back(robot.joint(j).variable);
  }

  return armJoints;
}

// One finger: its joints (no arm joint, no other finger's), contact links, chain and closing joint.
void resolveFinger(const RobotModel& robot, const HandDescription& hand, FingerDescription& f,
  const std::set<int>& armJoints, std::set<int>& handJoints, std::set<std::string>& fingerNames)
{
  const std::string what = "finger " + quoted(f.name);
  if (f.name.empty())
    throw InvalidArgument("fingers: a finger has no name");
  if (!fingerNames.insert(f.name).second)
    throw InvalidArgument(what + ": defined twice");
  if (f.joints.empty())
    throw InvalidArgument(what + ": no joints");
  f.jointIndices.clear();
  f.variables.clear();
  f.contactLinkIndices.clear();
  for (const auto& name : f.joints)
  {
    const int j = needMovableJoint(robot, name, what);
    if (armJoints.count(j))
      throw InvalidArgument(what + ": joint " + quoted(name) + " is an arm joint");
    if (!handJoints.insert(j).second)
      throw InvalidArgument(what + ": joint " + quoted(name) + " belongs to another finger");
    f.jointIndices.push_back(j);
    f.variables.push_back(robot.joint(j).variable);
  }
  if (f.contactLinks.empty())
    throw InvalidArgument(what + ": no contact_links");
  for (const auto& name : f.contactLinks)
    f.contactLinkIndices.push_back(needLink(robot, name, what));
  checkFingerChain(robot, hand, f, what);
  const int c = needMovableJoint(robot, f.closingJoint, what);
  if (std::find(f.jointIndices.begin(), f.jointIndices.end(), c) == f.jointIndices.end())
    throw InvalidArgument(
      what + ": closing joint " + quoted(f.closingJoint) + " is not one of its joints");
  if (robot.joint(c).isMimic())
    throw InvalidArgument(what + ": closing joint " + quoted(f.closingJoint) + " is a mimic joint");
  f.closingJointIndex = c;
  f.closingVariable = robot.joint(c).variable;
}

// One finger of a style: the hand's finger it names, its contact links and closing joint.
void resolveStyleFinger(const RobotModel& robot, const HandDescription& hand, StyleFinger& sf,
  const std::string& what, std::set<std::string>& used)
{
  const int fi = hand.fingerIndex(sf.finger);
  if (fi < 0)
    throw InvalidArgument(what + ": unknown finger " + quoted(sf.finger));
  if (!used.insert(sf.finger).second)
    throw InvalidArgument(what + ": finger " + quoted(sf.finger) + " listed twice");
  const FingerDescription& f = hand.fingers[fi];
  sf.fingerIndex = fi;
  if (sf.contactLinks.empty())
    sf.contactLinks = f.contactLinks;
  if (sf.closingJoint.empty())
    sf.closingJoint = f.closingJoint;
  sf.contactLinkIndices.clear();
  for (const auto& name : sf.contactLinks)
    sf.contactLinkIndices.push_back(needLink(robot, name, what));
  const int c = needMovableJoint(robot, sf.closingJoint, what);
  if (std::find(f.jointIndices.begin(), f.jointIndices.end(), c) == f.jointIndices.end())
    throw InvalidArgument(what + ": closing joint " + quoted(sf.closingJoint) +
      " is not a joint of finger " + quoted(f.name));
  if (robot.joint(c).isMimic())
    throw InvalidArgument(
      what + ": closing joint " + quoted(sf.closingJoint) + " is a mimic joint");
  if (sf.closingSign != 1.0 && sf.closingSign != -1.0)
    throw InvalidArgument(
      what + ": closing sign of finger " + quoted(sf.finger) + " must be 1 or -1");
  sf.closingJointIndex = c;
  sf.closingVariable = robot.joint(c).variable;
}

// One style: id, name, m_max, GRC, fingers, reference and open postures.
void resolveStyle(const RobotModel& robot, const HandDescription& hand, GraspStyle& s,
  const std::set<int>& handJoints, std::set<int>& ids)
{
  const std::string what = "style " + std::to_string(s.id);
  if (!ids.insert(s.id).second)
    throw InvalidArgument(what + ": duplicate style id");
  if (s.name.empty())
    throw InvalidArgument(what + ": no name");
  if (!(s.m_max > 0.0) || !std::isfinite(s.m_max))
    throw InvalidArgument(what + ": m_max must be > 0 kg");
  validateGrc(s.grc, what);
  if (s.fingers.empty())
    throw InvalidArgument(what + ": no fingers");
  std::set<std::string> used;
  for (auto& sf : s.fingers)
    resolveStyleFinger(robot, hand, sf, what, used);
  checkPosture(robot, s.referencePosture, handJoints, what + ": reference_posture");
  checkPosture(robot, hand.openPostureOf(s), handJoints, what + ": open_posture");
}

/// The file's `mimic` couplings are the robot's: each joint follows its leader with the same
/// multiplier and offset (the robot was built with withMimics).
void checkDeclaredMimics(const RobotModel& robot, const HandDescription& hand)
{
  for (const MimicCoupling& c : hand.mimics)
  {
    const int j = robot.jointIndex(c.joint);
    const int leader = robot.jointIndex(c.leader);
    const bool same = j >= 0 && leader >= 0 && robot.joint(j).mimicJoint == leader &&
      robot.joint(j).mimicMultiplier == c.multiplier && robot.joint(j).mimicOffset == c.offset;
    if (!same)
      throw InvalidArgument("mimic: joint " + quoted(c.joint) + " does not follow " +
        quoted(c.leader) + " in the robot (it must be loaded with the hand file's couplings)");
  }
}

} // namespace

void resolveHandDescription(HandDescription& hand, const RobotModel& robot)
{
  hand.palmLinkIndex = needLink(robot, hand.palmLink, "palm_link");
  checkDeclaredMimics(robot, hand);
  const std::set<int> armJoints = resolveArm(hand, robot);
  if (hand.fingers.empty())
    throw InvalidArgument("fingers: none given");
  std::set<int> handJoints;
  std::set<std::string> fingerNames;
  for (auto& f : hand.fingers)
    resolveFinger(robot, hand, f, armJoints, handJoints, fingerNames);
  checkPosture(robot, hand.openPosture, handJoints, "open_posture");
  hand.mimicJoints.clear();
  for (int j : handJoints)
    if (robot.joint(j).isMimic())
      hand.mimicJoints.push_back(robot.joint(j).name);
  std::set<int> ids;
  for (auto& s : hand.styles)
    resolveStyle(robot, hand, s, handJoints, ids);
}

Eigen::VectorXd applyPosture(
  const RobotModel& robot, const Eigen::VectorXd& q, const std::map<std::string, double>& posture)
{
  if (q.size() != robot.dof())
    throw InvalidArgument("applyPosture: q has " + std::to_string(q.size()) +
      " entries, the robot " + std::to_string(robot.dof()));
  Eigen::VectorXd out = q;
  for (const auto& [name, value] : posture)
  {
    const int j = robot.jointIndex(name);
    if (j < 0 || !robot.joint(j).movable())
      throw InvalidArgument("applyPosture: " + quoted(name) + " is not a movable joint");
    out[robot.joint(j).variable] = value;
  }
  robot.applyMimic(out);
  return out;
}

ContactModel HandDescription::contactModelOf(const GraspStyle& style, ContactModel fallback) const
{
  return style.contactModel.value_or(contactModel.value_or(fallback));
}

double HandDescription::torsionalFrictionOf(const GraspStyle& style, double fallback) const
{
  return style.torsionalFriction.value_or(torsionalFriction.value_or(fallback));
}

ClosureDefaults HandDescription::closureOf(const GraspStyle& style) const
{
  ClosureDefaults d;
  const ClosureDefaults& s = style.closure;
  d.mu = s.mu ? s.mu : closure.mu;
  d.fMax = s.fMax ? s.fMax : closure.fMax;
  d.alpha = s.alpha ? s.alpha : closure.alpha;
  d.deltaF = s.deltaF ? s.deltaF : closure.deltaF;
  d.k = s.k ? s.k : closure.k;
  return d;
}

} // namespace graspbox
