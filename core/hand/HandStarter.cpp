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

/// The contact link's point: its first collision geometry's origin (the link frame's without one).
Eigen::Vector3d contactLocal(const Link& l)
{
  return l.collisions.empty() ? Eigen::Vector3d(Eigen::Vector3d::Zero())
                              : Eigen::Vector3d(l.collisions.front().origin.translation());
}

/// The contact link's point in the palm frame at q.
Eigen::Vector3d contactPoint(
  const RobotModel& robot, const Eigen::VectorXd& q, int palm, int contact)
{
  const std::vector<Eigen::Isometry3d> poses = forwardKinematics(robot, q);
  return poses[palm].inverse() * (poses[contact] * contactLocal(robot.link(contact)));
}

/// The contact point in the palm frame at `poses` and its derivative by each variable (3 x dof;
/// a mimic joint's motion folded into its leader's column, as linkJacobian does): with x = R^T
/// (p - o) for the palm's rotation R and origin o, dx = R^T (dp - do - w x (p - o)).
struct TipJacobian
{
  Eigen::Vector3d point;
  Eigen::Matrix3Xd velocity;
};

TipJacobian tipJacobian(
  const RobotModel& robot, const std::vector<Eigen::Isometry3d>& poses, int palm, int contact)
{
  const Eigen::Vector3d local = contactLocal(robot.link(contact));
  const Eigen::Vector3d p = poses[contact] * local;
  const Eigen::MatrixXd jc = linkJacobian(robot, poses, contact, local);
  const Eigen::MatrixXd jp = linkJacobian(robot, poses, palm);
  const Eigen::Matrix3d rt = poses[palm].linear().transpose();
  const Eigen::Vector3d r = p - poses[palm].translation();
  TipJacobian out{ poses[palm].inverse() * p, Eigen::Matrix3Xd(3, jc.cols()) };
  for (int v = 0; v < jc.cols(); ++v)
    out.velocity.col(v) =
      rt * (jc.block<3, 1>(0, v) - jp.block<3, 1>(0, v) - jp.block<3, 1>(3, v).cross(r));
  return out;
}

/// How far joint variable v can move from q in direction `sign` (rad or m).
double roomFrom(const Joint& j, double q, double sign)
{
  return sign > 0 ? j.upper - q : q - j.lower;
}

/// d(contact point, palm frame)/dq_v at q.
Eigen::Vector3d tipVelocity(
  const RobotModel& robot, const Eigen::VectorXd& q, int palm, int contact, int v)
{
  return tipJacobian(robot, forwardKinematics(robot, q), palm, contact).velocity.col(v);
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

/// The palm's extent along `axis` (palm frame): the lowest and highest points of its rigid group's
/// geometry; (0, 0), the frame's origin, for a palm without geometry.
std::pair<double, double> palmExtent(const RobotModel& robot, int palm, const Eigen::Vector3d& axis)
{
  const std::vector<Eigen::Isometry3d> poses = forwardKinematics(robot, robot.neutral());
  double lo = 1e9, hi = -1e9;
  for (int l : rigidlyAttachedLinks(robot, palm))
    for (const Geometry& g : robot.link(l).collisions)
      for (const Eigen::Vector3d& v :
        g.toMesh().transformed(poses[palm].inverse() * poses[l] * g.origin).vertices)
      {
        lo = std::min(lo, v.dot(axis));
        hi = std::max(hi, v.dot(axis));
      }
  return hi < lo ? std::make_pair(0.0, 0.0) : std::make_pair(lo, hi);
}

/// The palm's inner face along n: the farthest point of its geometry that way.
double palmFace(const RobotModel& robot, int palm, const Eigen::Vector3d& n)
{
  return palmExtent(robot, palm, n).second;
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
  const double face = palmFace(robot, palm, palmNormal);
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
  // Across the opposition (the other palm axis along which the contacts spread less), an object
  // may stick out of the hand's sides: the GRC spans three widths of the palm (its geometry's
  // extent that way).
  const int b = (a + 1) % 3, c = (a + 2) % 3;
  const int across = hi[b] - lo[b] <= hi[c] - lo[c] ? b : c;
  const auto [handLo, handHi] = palmExtent(robot, palm, Eigen::Vector3d::Unit(across));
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
      grc.edges[i] =
        std::max(i == across ? 3.0 * (handHi - handLo) : 0.0, std::max(0.02, hi[i] - lo[i]));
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

/// The thumb's closing at posture q: of its joints with 0.2 rad of room that way, the one that
/// moves its contact link fastest towards `target` (palm frame); its joint, sign and `cosine`, the
/// cosine between that motion and the direction to the target (opposeThumb's score once it is
/// multiplied by the fingers' closingTowardsTip).
struct Opposition
{
  double cosine = -1.0;
  int joint = -1;
  double sign = 1.0;
};

Opposition closingTowards(const RobotModel& robot, const FingerDescription& thumb,
  const Eigen::VectorXd& q, const TipJacobian& tip, const Eigen::Vector3d& target)
{
  Opposition best;
  double fastest = 0.0;
  const Eigen::Vector3d d = (target - tip.point).normalized();
  for (int j : thumb.jointIndices)
  {
    const Joint& jt = robot.joint(j);
    if (jt.isMimic())
      continue;
    const Eigen::Vector3d v = tip.velocity.col(jt.variable);
    const double speed = v.dot(d);
    const double s = speed >= 0.0 ? 1.0 : -1.0;
    if (std::abs(speed) > fastest && roomFrom(jt, q[jt.variable], s) >= 0.2)
    {
      fastest = std::abs(speed);
      best = { std::abs(speed) / v.norm(), j, s };
    }
  }
  return best;
}

/// A finger's contact point and the velocity its closing joint gives it (palm frame).
struct TipMotion
{
  Eigen::Vector3d tip;
  Eigen::Vector3d velocity;
};

/// A finger the thumb is opposed to: the link it touches with and the joint that closes it.
struct Opposed
{
  int contact;
  int closing;
};

std::vector<TipMotion> tipMotions(
  const RobotModel& robot, const Eigen::VectorXd& q, int palm, const std::vector<Opposed>& fingers)
{
  const std::vector<Eigen::Isometry3d> poses = forwardKinematics(robot, q);
  std::vector<TipMotion> out;
  for (const Opposed& f : fingers)
  {
    const TipJacobian t = tipJacobian(robot, poses, palm, f.contact);
    out.push_back({ t.point, t.velocity.col(robot.joint(f.closing).variable) });
  }
  return out;
}

/// How directly the fingers' closing motions point at `tip`: the mean |cosine| between each
/// finger's motion and its direction to the tip.
double closingTowardsTip(const std::vector<TipMotion>& fingers, const Eigen::Vector3d& tip)
{
  double sum = 0.0;
  for (const TipMotion& m : fingers)
    sum += m.velocity.norm() > 1e-9
      ? std::abs(m.velocity.normalized().dot((tip - m.tip).normalized()))
      : 0.0;
  return sum / static_cast<double>(fingers.size());
}

Eigen::Vector3d meanTip(const std::vector<TipMotion>& fingers)
{
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const TipMotion& m : fingers)
    sum += m.tip;
  return sum / static_cast<double>(fingers.size());
}

/// Whether a joint outside `finger` follows one of its joints (a mimic coupling across fingers):
/// the other fingers' contact links then move with the thumb's grid.
bool drivesOtherFingers(const RobotModel& robot, const FingerDescription& finger)
{
  const auto inFinger = [&](int j)
  {
    return std::find(finger.jointIndices.begin(), finger.jointIndices.end(), j) !=
      finger.jointIndices.end();
  };
  for (int j = 0; j < static_cast<int>(robot.joints().size()); ++j)
  {
    int lead = j;
    for (int hops = 0; robot.joint(lead).isMimic() && hops < 64; ++hops)
      lead = robot.joint(lead).mimicJoint;
    if (lead != j && inFinger(lead) && !inFinger(j))
      return true;
  }
  return false;
}

/// The thumb's opposition (docs/hand-file.md, "the thumb's opposition"): from a grid over the
/// thumb's joints (5 points of each range, 3 beyond four joints), with its contact link in front of
/// the palm's face and at least 3 cm from the mean of the other fingers' contact links (their
/// joints as in q), the posture of the best score: how directly the thumb closes towards that mean
/// (closingTowards) times how directly the fingers close towards the thumb (closingTowardsTip); of
/// the postures within 0.05 of the best, the one nearest the open posture q. Sets the thumb's
/// joints in q; returns its closing joint and sign there (joint -1: no posture qualifies, q
/// unchanged).
Opposition opposeThumb(const RobotModel& robot, int palm, double face, const Eigen::Vector3d& n,
  const FingerDescription& thumb, const std::vector<Opposed>& others, Eigen::VectorXd& q)
{
  std::vector<int> joints;
  for (int j : thumb.jointIndices)
    if (!robot.joint(j).isMimic())
      joints.push_back(j);
  const int levels = joints.size() <= 4 ? 5 : 3;
  struct Candidate
  {
    Opposition closing;
    double change;
    Eigen::VectorXd q;
  };
  std::vector<Candidate> candidates;
  const bool coupled = drivesOtherFingers(robot, thumb);
  Eigen::VectorXd followed = q; // the curled fingers' mimic joints follow their leaders
  robot.applyMimic(followed);
  std::vector<TipMotion> fingers = tipMotions(robot, followed, palm, others);
  std::vector<int> at(joints.size(), 0);
  for (bool more = !joints.empty(); more;)
  {
    Eigen::VectorXd c = q;
    double change = 0.0;
    for (std::size_t k = 0; k < joints.size(); ++k)
    {
      const Joint& jt = robot.joint(joints[k]);
      c[jt.variable] = jt.lower + (jt.upper - jt.lower) * at[k] / (levels - 1);
      if (jt.upper > jt.lower)
        change += std::pow((c[jt.variable] - q[jt.variable]) / (jt.upper - jt.lower), 2);
    }
    robot.applyMimic(c);
    if (coupled)
      fingers = tipMotions(robot, c, palm, others);
    const TipJacobian tip =
      tipJacobian(robot, forwardKinematics(robot, c), palm, thumb.contactLinkIndices.front());
    const Eigen::Vector3d target = meanTip(fingers);
    if (tip.point.dot(n) >= face && (target - tip.point).norm() >= 0.03)
      if (Opposition o = closingTowards(robot, thumb, c, tip, target); o.joint >= 0)
      {
        o.cosine *= closingTowardsTip(fingers, tip.point);
        candidates.push_back({ o, change, c });
      }
    std::size_t k = 0;
    while (k < at.size() && ++at[k] == levels)
      at[k++] = 0;
    more = k < at.size();
  }
  double best = -1.0;
  for (const Candidate& c : candidates)
    best = std::max(best, c.closing.cosine);
  const Candidate* chosen = nullptr;
  for (const Candidate& c : candidates)
    if (c.closing.cosine >= best - 0.05 && (!chosen || c.change < chosen->change))
      chosen = &c;
  if (!chosen)
    return {};
  q = chosen->q;
  return chosen->closing;
}

/// The links of finger `f` that its closing joint moves and that have collision geometry, the
/// contact link first (an enveloping style touches with any of them).
std::vector<std::string> closingLinks(
  const RobotModel& robot, const FingerDescription& f, int closing)
{
  std::vector<std::string> out;
  for (int l = f.contactLinkIndices.front(); l >= 0;)
  {
    if (!robot.link(l).collisions.empty() || l == f.contactLinkIndices.front())
      out.push_back(robot.link(l).name);
    const int j = robot.link(l).parentJoint;
    if (j < 0 || j == closing)
      break;
    l = robot.joint(j).parentLink;
  }
  return out;
}

/// The style of kind `kind`: id, name, type, m_max and fingers (thumb first), no posture yet.
GraspStyle styleOfKind(const HandDescription& hand, const std::string& kind)
{
  GraspStyle s;
  std::size_t need = hand.fingers.size();
  if (kind == "power")
  {
    s.id = 229;
    s.name = "full palmar prehension";
    s.type = GraspType::Enveloping;
    s.m_max = 1.0;
  }
  else if (kind == "pinch" || kind == "tripod" || kind == "lateral")
  {
    const bool tripod = kind == "tripod", lateral = kind == "lateral";
    s.id = tripod ? 221 : lateral ? 214 : 213;
    s.name = tripod ? "pollici-tridigital prehension"
      : lateral     ? "prehension by subtermino-lateral opposition"
                    : "prehension by subterminal opposition";
    s.type = GraspType::Fingertip;
    s.m_max = tripod ? 0.5 : 0.3;
    need = tripod ? 3 : 2;
    if (hand.fingers.size() < need)
      throw InvalidArgument("hand init: a " + kind + " needs " + std::to_string(need) +
        " fingers, the hand has " + std::to_string(hand.fingers.size()));
    if (!tripod)
      s.contactModel = ContactModel::SoftFinger;
  }
  else
    throw InvalidArgument(
      "hand init: unknown style kind '" + kind + "' (power, pinch, tripod, lateral)");
  for (std::size_t k = 0; k < need; ++k)
  {
    StyleFinger sf;
    sf.finger = hand.fingers[k].name;
    s.fingers.push_back(sf);
  }
  return s;
}

/// Finger `f`'s flexion joints, palm outwards, with the sign that flexes each: the joints that move
/// the contact link along n by at least 30 % of the finger's most effective one, at `open`.
std::vector<std::pair<int, double>> flexionJoints(const RobotModel& robot, int palm,
  const FingerDescription& f, const Eigen::Vector3d& n, const Eigen::VectorXd& open)
{
  std::vector<std::pair<int, double>> effect, out;
  double most = 0.0;
  for (int j : f.jointIndices)
  {
    const Joint& jt = robot.joint(j);
    if (jt.isMimic())
      continue;
    const double c =
      tipVelocity(robot, open, palm, f.contactLinkIndices.front(), jt.variable).dot(n);
    effect.emplace_back(j, c);
    most = std::max(most, std::abs(c));
  }
  for (const auto& [j, c] : effect)
    if (std::abs(c) >= 0.3 * most && most > 0.0)
      out.emplace_back(j, c >= 0.0 ? 1.0 : -1.0);
  return out;
}

/// Finger `f` curled in q by `closure` of the room of its flexion joints, from `open`.
void curlFinger(const RobotModel& robot, int palm, const FingerDescription& f,
  const Eigen::Vector3d& n, double closure, const Eigen::VectorXd& open, Eigen::VectorXd& q)
{
  for (const auto& [j, sign] : flexionJoints(robot, palm, f, n, open))
  {
    const Joint& jt = robot.joint(j);
    q[jt.variable] += sign * closure * roomFrom(jt, open[jt.variable], sign);
  }
}

/// The lateral style's index (docs/hand-file.md, "styles"): curled by twice `closure` (at most
/// 0.9) so that its side faces the thumb; it touches with its middle phalanx (the child link of
/// its second flexion joint) and closes sideways: by the joint that does not flex it (its
/// abduction; any joint for a finger of flexion joints only) that moves that link fastest towards
/// the thumb's contact link in the open posture, with 0.2 rad of room that way.
Opposed lateralIndex(const RobotModel& robot, int palm, const FingerDescription& index,
  const FingerDescription& thumb, const Eigen::Vector3d& n, double closure,
  const Eigen::VectorXd& open, Eigen::VectorXd& q, StyleFinger& sf)
{
  const std::vector<std::pair<int, double>> flexion = flexionJoints(robot, palm, index, n, open);
  curlFinger(robot, palm, index, n, std::min(0.9, 2.0 * closure), open, q);
  Opposed out{ index.contactLinkIndices.front(), index.closingJointIndex };
  if (flexion.size() >= 2)
    out.contact = robot.joint(flexion[1].first).childLink;
  Eigen::VectorXd c = q;
  robot.applyMimic(c);
  const TipJacobian side = tipJacobian(robot, forwardKinematics(robot, c), palm, out.contact);
  const Eigen::Vector3d d =
    (contactPoint(robot, open, palm, thumb.contactLinkIndices.front()) - side.point).normalized();
  double fastest = 0.0;
  const auto flexes = [&](int j)
  {
    return std::any_of(flexion.begin(), flexion.end(),
      [j](const std::pair<int, double>& f) { return f.first == j; });
  };
  for (int j : index.jointIndices)
  {
    const Joint& jt = robot.joint(j);
    // Sideways: a joint that does not flex the finger (its abduction), when it has one.
    const bool sideways = flexion.size() < index.jointIndices.size() ? !flexes(j) : true;
    const double speed = jt.isMimic() || !sideways ? 0.0 : side.velocity.col(jt.variable).dot(d);
    const double sign = speed >= 0.0 ? 1.0 : -1.0;
    if (std::abs(speed) > fastest && roomFrom(jt, c[jt.variable], sign) >= 0.2)
    {
      fastest = std::abs(speed);
      out.closing = j;
      sf.closingJoint = jt.name;
      sf.closingSign = sign;
    }
  }
  sf.contactLinks = { robot.link(out.contact).name };
  return out;
}

/// The style of kind `kind` with its reference posture: the fingers other than the thumb curled
/// (curlFinger; the lateral style's index by lateralIndex), the thumb opposed to them (opposeThumb;
/// curled too when it cannot be or the style has one finger); the thumb's closing joint and sign
/// are the opposition's. An enveloping style touches with every link its fingers' closing joints
/// move (closingLinks).
GraspStyle starterStyle(const RobotModel& robot, const HandDescription& hand,
  const std::string& kind, const Eigen::Vector3d& n, double closure)
{
  GraspStyle s = styleOfKind(hand, kind);
  const int palm = hand.palmLinkIndex;
  const Eigen::VectorXd open = applyPosture(robot, robot.neutral(), hand.openPosture);
  Eigen::VectorXd q = open;
  const FingerDescription& thumb = hand.fingers[hand.fingerIndex(s.fingers[0].finger)];
  std::vector<Opposed> others;
  for (std::size_t k = 1; k < s.fingers.size(); ++k)
  {
    const FingerDescription& f = hand.fingers[hand.fingerIndex(s.fingers[k].finger)];
    if (kind == "lateral")
      others.push_back(lateralIndex(robot, palm, f, thumb, n, closure, open, q, s.fingers[k]));
    else
    {
      others.push_back({ f.contactLinkIndices.front(), f.closingJointIndex });
      curlFinger(robot, palm, f, n, closure, open, q);
    }
  }
  Opposition o;
  if (!others.empty())
    o = opposeThumb(robot, palm, palmFace(robot, palm, n), n, thumb, others, q);
  if (o.joint >= 0)
  {
    s.fingers[0].closingJoint = robot.joint(o.joint).name;
    s.fingers[0].closingSign = o.sign;
  }
  else
    curlFinger(robot, palm, thumb, n, closure, open, q);
  robot.applyMimic(q);
  for (const FingerDescription& f : hand.fingers)
    for (int j : f.jointIndices)
      s.referencePosture[robot.joint(j).name] = q[robot.joint(j).variable];
  if (s.type == GraspType::Enveloping)
    for (StyleFinger& sf : s.fingers)
    {
      const FingerDescription& f = hand.fingers[hand.fingerIndex(sf.finger)];
      sf.contactLinks = closingLinks(robot, f,
        sf.closingJoint.empty() ? f.closingJointIndex : robot.jointIndex(sf.closingJoint));
    }
  return s;
}

/// A finger that every style closes by the same joint and sign (the thumb's opposition,
/// opposeThumb) takes that joint as its own: the file and the wizard then show what the styles use.
void adoptStylesClosing(std::vector<GraspStyle>& styles, FingerDescription& f, double& sign)
{
  std::set<std::pair<std::string, double>> used;
  for (const GraspStyle& s : styles)
    for (const StyleFinger& sf : s.fingers)
      if (sf.finger == f.name)
        used.insert({ sf.closingJoint.empty() ? f.closingJoint : sf.closingJoint, sf.closingSign });
  if (used.size() != 1)
    return;
  f.closingJoint = used.begin()->first;
  sign = used.begin()->second;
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
    signs[f.name] = sign;
  }
  resolveHandDescription(hand, robot);
  for (const std::string& kind : request.styles)
  {
    GraspStyle s = starterStyle(robot, hand, kind, out.palmNormal, request.closure);
    for (StyleFinger& sf : s.fingers)
    {
      if (sf.closingJoint.empty())
        sf.closingSign = signs[sf.finger];
      sf.contactLinkIndices = hand.fingers[hand.fingerIndex(sf.finger)].contactLinkIndices;
      if (!sf.contactLinks.empty()) // the style's own (the lateral index's side, 229's phalanges)
        sf.contactLinkIndices = { robot.linkIndex(sf.contactLinks.front()) };
    }
    s.grc = suggestGrc(robot, hand, s, out.palmNormal);
    hand.styles.push_back(s);
  }
  for (FingerDescription& f : hand.fingers)
  {
    const std::string measured = f.closingJoint;
    adoptStylesClosing(hand.styles, f, signs[f.name]);
    out.notes.push_back("finger " + f.name + ": contact link " + f.contactLinks.front() +
      ", closing joint " + f.closingJoint + (signs[f.name] > 0 ? " (+)" : " (-)") +
      (f.closingJoint == measured ? ""
                                  : " as every style closes it (opposed to the other fingers; " +
            measured + " in the open posture)"));
  }
  resolveHandDescription(hand, robot);
  return out;
}

} // namespace graspbox
