#include "hand/HandStarter.h"

#include "model/Kinematics.h"
#include "model/RobotComposition.h"
#include "util/Error.h"
#include "util/Format.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace graspbox
{

namespace
{

/// A finger found in the tree: its movable joints from the palm outwards, its contact link.
struct Chain
{
  std::vector<int> joints;
  int contact = -1;
};

int subtreeSize(const RobotModel& robot, int link)
{
  int n = 1;
  for (int j : robot.link(link).childJoints)
    n += subtreeSize(robot, robot.joint(j).childLink);
  return n;
}

/// From joint `first` down to a leaf, always into the largest subtree.
Chain followChain(const RobotModel& robot, int first)
{
  Chain c;
  int j = first;
  while (j >= 0)
  {
    const Joint& jt = robot.joint(j);
    if (jt.movable())
      c.joints.push_back(j);
    const int link = jt.childLink;
    if (!robot.link(link).collisions.empty())
      c.contact = link;
    else if (c.contact < 0 && robot.link(link).childJoints.empty())
      c.contact = link;
    int next = -1, best = 0;
    for (int k : robot.link(link).childJoints)
      if (const int s = subtreeSize(robot, robot.joint(k).childLink); s > best)
      {
        best = s;
        next = k;
      }
    j = next;
  }
  return c;
}

/// The fingers: chains of movable joints that leave the palm's rigid group downwards.
std::vector<Chain> fingerChains(const RobotModel& robot, int palm)
{
  const std::set<int> group = rigidlyAttachedLinks(robot, palm);
  const std::vector<int> up = robot.chainTo(palm);
  std::vector<Chain> out;
  for (int l : group)
    for (int j : robot.link(l).childJoints)
    {
      const int child = robot.joint(j).childLink;
      if (group.count(child) || std::find(up.begin(), up.end(), child) != up.end())
        continue;
      Chain c = followChain(robot, j);
      if (!c.joints.empty())
        out.push_back(std::move(c));
    }
  return out;
}

/// A point of the contact link in the palm frame: its first collision geometry's origin.
Eigen::Vector3d contactPoint(
  const RobotModel& robot, const Eigen::VectorXd& q, int palm, int contact)
{
  const std::vector<Eigen::Isometry3d> poses = forwardKinematics(robot, q);
  const Link& l = robot.link(contact);
  const Eigen::Vector3d local = l.collisions.empty()
    ? Eigen::Vector3d(Eigen::Vector3d::Zero())
    : Eigen::Vector3d(l.collisions.front().origin.translation());
  return poses[palm].inverse() * (poses[contact] * local);
}

/// How far joint variable v can move from q in direction `sign` (rad or m).
double roomFrom(const Joint& j, double q, double sign)
{
  return sign > 0 ? j.upper - q : q - j.lower;
}

/// d(contact point, palm frame)/dq_v at q (central difference within the limits).
Eigen::Vector3d tipVelocity(
  const RobotModel& robot, const Eigen::VectorXd& q, int palm, int contact, int v)
{
  const double h = 1e-5;
  Eigen::VectorXd a = q, b = q;
  a[v] += h;
  b[v] -= h;
  robot.applyMimic(a);
  robot.applyMimic(b);
  return (contactPoint(robot, a, palm, contact) - contactPoint(robot, b, palm, contact)) / (2 * h);
}

Eigen::Vector3d snapToAxis(const Eigen::Vector3d& v)
{
  int k = 0;
  v.cwiseAbs().maxCoeff(&k);
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  axis[k] = v[k] >= 0.0 ? 1.0 : -1.0;
  return axis;
}

/// The finger's closing joint (largest motion of its contact link along n) and its sign.
std::pair<int, double> closingJoint(const RobotModel& robot, const FingerDescription& f,
  const Eigen::VectorXd& q, int palm, const Eigen::Vector3d& n)
{
  int best = -1;
  double bestValue = 0.0, sign = 1.0;
  for (int j : f.jointIndices)
  {
    const Joint& jt = robot.joint(j);
    if (jt.isMimic())
      continue;
    const double c = tipVelocity(robot, q, palm, f.contactLinkIndices.front(), jt.variable).dot(n);
    const double s = c >= 0.0 ? 1.0 : -1.0;
    if (std::abs(c) > bestValue && roomFrom(jt, q[jt.variable], s) > 0.2)
    {
      best = j;
      bestValue = std::abs(c);
      sign = s;
    }
  }
  return { best, sign };
}

} // namespace

Eigen::Vector3d detectPalmNormal(const RobotModel& robot, const HandDescription& hand)
{
  // Every finger joint turned the way it has more room (flexion ranges are lopsided towards the
  // palm): the contact links' motion, summed over the hand, points to the palm's inner side.
  const Eigen::VectorXd q = applyPosture(robot, robot.neutral(), hand.openPosture);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const FingerDescription& f : hand.fingers)
    for (int j : f.jointIndices)
    {
      const Joint& jt = robot.joint(j);
      if (jt.isMimic())
        continue;
      const double v = q[jt.variable];
      const double s = roomFrom(jt, v, 1.0) >= roomFrom(jt, v, -1.0) ? 1.0 : -1.0;
      sum +=
        s * tipVelocity(robot, q, hand.palmLinkIndex, f.contactLinkIndices.front(), jt.variable);
    }
  if (!(sum.norm() > 0.0))
    throw InvalidArgument("hand init: the fingers' joints do not move their contact links");
  return snapToAxis(sum);
}

GraspRectangularConvex suggestGrc(const RobotModel& robot, const HandDescription& hand,
  const GraspStyle& style, const Eigen::Vector3d& palmNormal)
{
  const Eigen::VectorXd q = applyPosture(robot, robot.neutral(), style.referencePosture);
  const int palm = hand.palmLinkIndex;
  // The palm's inner face: the highest point along n of the palm's rigid group's geometry.
  const std::vector<Eigen::Isometry3d> poses = forwardKinematics(robot, q);
  double face = -1e9;
  for (int l : rigidlyAttachedLinks(robot, palm))
    for (const Geometry& g : robot.link(l).collisions)
      for (const Eigen::Vector3d& v :
        g.toMesh().transformed(poses[palm].inverse() * poses[l] * g.origin).vertices)
        face = std::max(face, v.dot(palmNormal));
  if (face < -1e8)
    face = 0.0; // a palm without geometry: its frame's origin
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
  for (const StyleFinger& sf : style.fingers)
  {
    const Eigen::Vector3d p = contactPoint(robot, q, palm, sf.contactLinkIndices.front());
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  int a = 0;
  palmNormal.cwiseAbs().maxCoeff(&a);
  const double s = palmNormal[a];
  // Along n: from the palm's face (enveloping) or 2 cm below the lowest contact (fingertip) to
  // the farthest contact; across: the contacts' span, at least 2 cm.
  const double far = s > 0 ? hi[a] : -lo[a];
  const double nearFace =
    style.type == GraspType::Enveloping ? face : std::max(face, (s > 0 ? lo[a] : -hi[a]) - 0.02);
  GraspRectangularConvex grc;
  for (int i = 0; i < 3; ++i)
  {
    if (i == a)
    {
      grc.edges[i] = std::max(0.01, far - nearFace);
      grc.position[i] = s * 0.5 * (far + nearFace);
    }
    else
    {
      grc.edges[i] = std::max(0.02, hi[i] - lo[i]);
      grc.position[i] = 0.5 * (hi[i] + lo[i]);
    }
  }
  grc.approach = palmNormal;
  return grc;
}

namespace
{

const char* kFingerNames[] = { "thumb", "index", "middle", "ring", "little" };

/// The fingers named: the thumb is the finger whose contact link lies farthest from the others'
/// mean at the open posture; the rest by their distance from it (index nearest).
void nameFingers(
  const RobotModel& robot, int palm, std::vector<Chain>& chains, std::vector<std::string>& names)
{
  const Eigen::VectorXd q = robot.neutral();
  std::vector<Eigen::Vector3d> tips;
  for (const Chain& c : chains)
    tips.push_back(contactPoint(robot, q, palm, c.contact));
  const int n = static_cast<int>(chains.size());
  int thumb = 0;
  double farthest = -1.0;
  for (int i = 0; i < n && n > 1; ++i)
  {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int k = 0; k < n; ++k)
      if (k != i)
        mean += tips[k] / (n - 1);
    if ((tips[i] - mean).norm() > farthest)
    {
      farthest = (tips[i] - mean).norm();
      thumb = i;
    }
  }
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i)
    order[i] = i;
  std::stable_sort(order.begin(), order.end(),
    [&](int a, int b)
    {
      if ((a == thumb) != (b == thumb))
        return a == thumb;
      return (tips[a] - tips[thumb]).norm() < (tips[b] - tips[thumb]).norm();
    });
  std::vector<Chain> sorted;
  for (int k = 0; k < n; ++k)
  {
    sorted.push_back(chains[order[k]]);
    names.push_back(k < 5 ? kFingerNames[k] : "finger" + std::to_string(k + 1));
  }
  chains = std::move(sorted);
}

/// The style of kind `kind`: its fingers, and a reference posture closing each of them by
/// `closure` of the room its flexion joints have (joints that move the contact link along n by at
/// least 30 % of the finger's most effective one).
GraspStyle starterStyle(const RobotModel& robot, const HandDescription& hand,
  const std::string& kind, const Eigen::Vector3d& n, double closure)
{
  GraspStyle s;
  std::vector<std::string> fingers;
  if (kind == "power")
  {
    s.id = 229;
    s.name = "full palmar prehension";
    s.type = GraspType::Enveloping;
    s.m_max = 1.0;
    for (const FingerDescription& f : hand.fingers)
      fingers.push_back(f.name);
  }
  else if (kind == "pinch" || kind == "tripod")
  {
    const bool pinch = kind == "pinch";
    s.id = pinch ? 213 : 221;
    s.name = pinch ? "prehension by subterminal opposition" : "pollici-tridigital prehension";
    s.type = GraspType::Fingertip;
    s.m_max = pinch ? 0.3 : 0.5;
    const std::size_t need = pinch ? 2 : 3;
    if (hand.fingers.size() < need)
      throw InvalidArgument("hand init: a " + kind + " needs " + std::to_string(need) +
        " fingers, the hand has " + std::to_string(hand.fingers.size()));
    for (std::size_t k = 0; k < need; ++k)
      fingers.push_back(hand.fingers[k].name);
    if (pinch)
      s.contactModel = ContactModel::SoftFinger;
  }
  else
    throw InvalidArgument("hand init: unknown style kind '" + kind + "' (power, pinch, tripod)");
  const Eigen::VectorXd open = applyPosture(robot, robot.neutral(), hand.openPosture);
  Eigen::VectorXd q = open;
  for (const std::string& name : fingers)
  {
    StyleFinger sf;
    sf.finger = name;
    s.fingers.push_back(sf);
    const FingerDescription& f = hand.fingers[hand.fingerIndex(name)];
    std::vector<std::pair<int, double>> effect;
    double most = 0.0;
    for (int j : f.jointIndices)
    {
      const Joint& jt = robot.joint(j);
      if (jt.isMimic())
        continue;
      const double c =
        tipVelocity(robot, open, hand.palmLinkIndex, f.contactLinkIndices.front(), jt.variable)
          .dot(n);
      effect.emplace_back(j, c);
      most = std::max(most, std::abs(c));
    }
    for (const auto& [j, c] : effect)
      if (std::abs(c) >= 0.3 * most && most > 0.0)
      {
        const Joint& jt = robot.joint(j);
        const double sign = c >= 0.0 ? 1.0 : -1.0;
        q[jt.variable] += sign * closure * roomFrom(jt, open[jt.variable], sign);
      }
  }
  robot.applyMimic(q);
  for (const FingerDescription& f : hand.fingers)
    for (int j : f.jointIndices)
      s.referencePosture[robot.joint(j).name] = q[robot.joint(j).variable];
  return s;
}

} // namespace

HandStarter startHand(const RobotModel& input, const HandStarterRequest& request)
{
  const int palmIn = input.linkIndex(request.palmLink);
  if (palmIn < 0)
    throw InvalidArgument("hand init: '" + request.palmLink + "' is not a link of the robot");
  HandStarter out;
  HandDescription& hand = out.hand;
  hand.palmLink = request.palmLink;
  const std::vector<int> armJoints = input.jointsBetween(input.rootLink(), palmIn);
  hand.floating = armJoints.empty();
  // A hand without arm joints above its palm floats (docs/scenes.md).
  const RobotModel robot = hand.floating ? floatingRobot(input) : input;
  const int palm = robot.linkIndex(request.palmLink);
  hand.arm.baseLink = hand.floating ? kWorldLinkName : robot.link(robot.rootLink()).name;
  for (int j : robot.jointsBetween(robot.rootLink(), palm))
    hand.arm.joints.push_back(robot.joint(j).name);
  for (std::size_t k = hand.arm.joints.size() >= 3 && !hand.floating ? hand.arm.joints.size() - 3
                                                                     : hand.arm.joints.size();
       k < hand.arm.joints.size(); ++k)
    hand.arm.wristJoints.push_back(hand.arm.joints[k]);
  std::vector<Chain> chains = fingerChains(robot, palm);
  if (chains.empty())
    throw InvalidArgument(
      "hand init: no finger (a chain of movable joints) below '" + request.palmLink + "'");
  std::vector<std::string> names;
  nameFingers(robot, palm, chains, names);
  const Eigen::VectorXd open = robot.neutral();
  for (std::size_t i = 0; i < chains.size(); ++i)
  {
    FingerDescription f;
    f.name = names[i];
    for (int j : chains[i].joints)
    {
      f.joints.push_back(robot.joint(j).name);
      hand.openPosture[robot.joint(j).name] = open[robot.joint(j).variable];
    }
    f.contactLinks = { robot.link(chains[i].contact).name };
    // A placeholder, replaced below once the palm normal is known; never a mimic joint (a robot
    // composed with a hand file's couplings has them), which the description refuses.
    for (int j : chains[i].joints)
      if (!robot.joint(j).isMimic())
      {
        f.closingJoint = robot.joint(j).name;
        break;
      }
    if (f.closingJoint.empty())
      throw InvalidArgument("hand init: finger " + f.name + " has only mimic joints");
    hand.fingers.push_back(f);
  }
  resolveHandDescription(hand, robot);
  out.palmNormal =
    request.palmNormal ? snapToAxis(*request.palmNormal) : detectPalmNormal(robot, hand);
  out.notes.push_back("palm normal (the fingers close towards it): palm frame (" +
    formatNumber(out.palmNormal.x()) + ", " + formatNumber(out.palmNormal.y()) + ", " +
    formatNumber(out.palmNormal.z()) + ")");
  std::map<std::string, double> signs;
  for (FingerDescription& f : hand.fingers)
  {
    const auto [j, sign] = closingJoint(robot, f, open, palm, out.palmNormal);
    if (j < 0)
      throw InvalidArgument("hand init: finger " + f.name + " has no joint that moves " +
        f.contactLinks.front() + " towards the palm");
    f.closingJoint = robot.joint(j).name;
    out.notes.push_back("finger " + f.name + ": contact link " + f.contactLinks.front() +
      ", closing joint " + f.closingJoint + (sign > 0 ? " (+)" : " (-)"));
    signs[f.name] = sign;
  }
  resolveHandDescription(hand, robot);
  for (const std::string& kind : request.styles)
  {
    GraspStyle s = starterStyle(robot, hand, kind, out.palmNormal, request.closure);
    for (StyleFinger& sf : s.fingers)
    {
      sf.closingSign = signs[sf.finger];
      sf.contactLinkIndices = hand.fingers[hand.fingerIndex(sf.finger)].contactLinkIndices;
    }
    s.grc = suggestGrc(robot, hand, s, out.palmNormal);
    hand.styles.push_back(s);
  }
  resolveHandDescription(hand, robot);
  return out;
}

} // namespace graspbox
