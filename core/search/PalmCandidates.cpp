#include "search/PalmCandidates.h"

#include "collision/CollisionWorld.h"
#include "model/Kinematics.h"
#include "util/Format.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace graspbox
{

namespace
{

/// Whether GRC edges exceed the OCP extents `need` along the GRC's axes (a negative need is not
/// checked); for a miss, the edge that falls shortest and its extent.
void checkContainment(
  PalmCandidate& c, const Eigen::Vector3d& grcEdges, const Eigen::Vector3d& need)
{
  c.contains = true;
  double worst = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i)
  {
    if (need[i] < 0.0)
      continue;
    c.contains = c.contains && grcEdges[i] > need[i];
    if (need[i] - grcEdges[i] > worst)
    {
      worst = need[i] - grcEdges[i];
      c.grcEdge = grcEdges[i];
      c.ocpExtent = need[i];
    }
  }
}

} // namespace

std::vector<PalmCandidate> nominalPalmCandidates(const RobotModel& robot,
  const HandDescription& hand, const GraspStyle& style, const ObjectModel& object,
  const ObjectConvexPolygon& ocp, int ocpIndex, const Eigen::VectorXd& seed, Random& rng,
  const IkBudget& budget)
{
  const Eigen::Matrix3d Rw = object.pose.linear() * ocp.R_o; // OCP axes in the world
  const Eigen::Vector3d pw = object.pose * ocp.p_o;          // OCP centre in the world
  const GraspRectangularConvex& grc = style.grc;
  const int ga = grc.approachAxis();
  const double gs = grc.approachSign();
  const int gb = (ga + 1) % 3, gc = (ga + 2) % 3;
  const Eigen::Isometry3d palmToGrc = grc.pose();
  const Eigen::Isometry3d grcToPalm = palmToGrc.inverse();
  const std::vector<int> armVars = independentOf(robot, hand.arm.variables);

  std::vector<PalmCandidate> out;
  for (int f = 0; f < 6; ++f)
  {
    const int a = f / 2;
    const double s = (f % 2 == 0) ? 1.0 : -1.0;
    const Eigen::Vector3d nf = s * Rw.col(a); // outward normal of the OCP face
    const Eigen::Vector3d faceCenter = pw + nf * (0.5 * ocp.e_o[a]);
    const int ob = (a + 1) % 3, oc = (a + 2) % 3;
    for (int k = 0; k < 4; ++k)
    {
      PalmCandidate c;
      c.styleId = style.id;
      c.ocp = ocpIndex;
      c.face = f;
      c.rotation = k;
      if (ocp.faceTouchesOther[f])
      {
        c.reason = "face touches another OCP";
        c.rejection = PalmCandidate::Rejection::TouchingFace;
        out.push_back(c);
        continue;
      }
      // GRC axes in the world: d_r (approach, ga) goes into the face; gb turns in quarter steps
      // over the face's two axes.
      const Eigen::Vector3d axisB = Rw.col(ob), axisC = Rw.col(oc);
      const Eigen::Vector3d dirB = k == 0 ? axisB
        : k == 1                          ? axisC
        : k == 2                          ? Eigen::Vector3d(-axisB)
                                          : Eigen::Vector3d(-axisC);
      Eigen::Matrix3d R;
      R.col(ga) = -nf * gs;
      R.col(gb) = dirB;
      R.col(gc) = R.col(ga).cross(R.col(gb));
      const double eB = (k % 2 == 0) ? ocp.e_o[ob] : ocp.e_o[oc];
      const double eC = (k % 2 == 0) ? ocp.e_o[oc] : ocp.e_o[ob];
      Eigen::Vector3d need;
      need[ga] = style.type == GraspType::Fingertip ? -1.0 : ocp.e_o[a];
      need[gb] = eB;
      need[gc] = eC;
      checkContainment(c, grc.edges, need);
      c.grcPose.linear() = R;
      c.grcPose.translation() = pw;
      c.palmPose = c.grcPose * grcToPalm;
      Eigen::Isometry3d touch = c.grcPose;
      touch.translation() = faceCenter + nf * (0.5 * grc.edges[ga]);
      c.touchPalmPose = touch * grcToPalm;
      if (!c.contains)
      {
        c.reason = "GRC cannot contain the OCP in this rotation";
        c.rejection = PalmCandidate::Rejection::Containment;
        out.push_back(c);
        continue;
      }
      const IkRequest req = palmIkRequest(hand, armVars, c.palmPose, budget);
      const IkResult ik = solvePalmIk(robot, hand, seed, req, rng);
      c.ikSolved = ik.success;
      c.q = ik.q;
      if (!ik.success)
      {
        c.reason =
          "arm IK has no solution (position error " + formatNumber(ik.positionError) + " m)";
        c.rejection = PalmCandidate::Rejection::ArmIk;
        c.ikError = ik.positionError;
      }
      else
      {
        double w = 0.0;
        for (int v : hand.arm.wristVariables)
          w += c.q[v] * c.q[v];
        c.wristNorm = std::sqrt(w);
      }
      out.push_back(c);
    }
  }
  return out;
}

namespace
{

/// `v` placed at GRC pose `grc`: palm and touch poses, containment, arm IK, wrist norm.
void completeVariant(PalmCandidate& v, const Eigen::Isometry3d& grc, const RobotModel& robot,
  const HandDescription& hand, const GraspStyle& style, const Eigen::Matrix3d& ocpAxes,
  const Eigen::Vector3d& ocpEdges, const Eigen::VectorXd& seed, Random& rng, const IkBudget& budget)
{
  const GraspRectangularConvex& g = style.grc;
  const int ga = g.approachAxis();
  v.grcPose = grc;
  v.palmPose = grc * g.pose().inverse();
  const Eigen::Vector3d dr = grc.linear().col(ga) * g.approachSign();
  Eigen::Isometry3d touch = grc;
  touch.translation() -= dr * 0.5 * (g.edges[ga] + extentAlong(ocpAxes, ocpEdges, dr));
  v.touchPalmPose = touch * g.pose().inverse();
  Eigen::Vector3d need;
  for (int i = 0; i < 3; ++i)
    need[i] = i != ga || style.type == GraspType::Enveloping
      ? extentAlong(ocpAxes, ocpEdges, grc.linear().col(i))
      : -1.0;
  checkContainment(v, g.edges, need);
  v.ikSolved = false;
  if (!v.contains)
  {
    v.reason = "GRC cannot contain the OCP in this variant";
    v.rejection = PalmCandidate::Rejection::Containment;
    return;
  }
  const std::vector<int> armVars = independentOf(robot, hand.arm.variables);
  const IkResult ik =
    solvePalmIk(robot, hand, seed, palmIkRequest(hand, armVars, v.palmPose, budget), rng);
  v.ikSolved = ik.success;
  v.q = ik.q;
  v.reason.clear();
  v.rejection = PalmCandidate::Rejection::None;
  if (!ik.success)
  {
    v.reason = "arm IK has no solution (position error " + formatNumber(ik.positionError) + " m)";
    v.rejection = PalmCandidate::Rejection::ArmIk;
    v.ikError = ik.positionError;
    return;
  }
  double w = 0.0;
  for (int var : hand.arm.wristVariables)
    w += v.q[var] * v.q[var];
  v.wristNorm = std::sqrt(w);
}

} // namespace

std::vector<PalmCandidate> palmCandidateVariants(const RobotModel& robot,
  const HandDescription& hand, const GraspStyle& style, const ObjectModel& object,
  const ObjectConvexPolygon& ocp, const std::vector<PalmCandidate>& centred,
  const Eigen::VectorXd& seed, Random& rng, const IkBudget& budget, double tilt)
{
  const Eigen::Matrix3d ocpAxes = object.pose.linear() * ocp.R_o;
  const GraspRectangularConvex& g = style.grc;
  const int ga = g.approachAxis();
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  std::vector<PalmCandidate> out;
  for (const PalmCandidate& c : centred)
  {
    if (!c.contains || c.rejection == PalmCandidate::Rejection::TouchingFace)
      continue;
    const Eigen::Matrix3d R = c.grcPose.linear();
    // The in-plane GRC axes (not d_r), the most vertical and the most horizontal.
    int vert = (ga + 1) % 3, horiz = (ga + 2) % 3;
    if (std::abs(R.col(horiz).dot(up)) > std::abs(R.col(vert).dot(up)))
      std::swap(vert, horiz);
    const double extent = extentAlong(ocpAxes, ocp.e_o, R.col(vert));
    const double room = g.edges[vert] - extent;
    if (std::abs(R.col(vert).dot(up)) > 0.5 && room > 2e-3)
    {
      PalmCandidate v = c;
      v.variant = PalmCandidate::Variant::Slid;
      Eigen::Isometry3d grc = c.grcPose;
      const double sign = R.col(vert).dot(up) > 0.0 ? 1.0 : -1.0;
      // Up by half the room, but no more than a quarter of the OCP's extent: the palm stays over
      // the object (as the Δp_p range keeps it, search/PalmSampler.h).
      grc.translation() += sign * std::min(0.5 * room, 0.25 * extent) * R.col(vert);
      completeVariant(v, grc, robot, hand, style, ocpAxes, ocp.e_o, seed, rng, budget);
      out.push_back(v);
    }
    const Eigen::Vector3d dr = R.col(ga) * g.approachSign();
    if (tilt > 0.0 && std::abs(dr.dot(up)) < 0.9)
    {
      // Turn d_r about the horizontal in-plane axis so that it points further down (the palm
      // comes from above), about the OCP's centre.
      const Eigen::Vector3d axis = R.col(horiz);
      const Eigen::Matrix3d plus = Eigen::AngleAxisd(tilt, axis).toRotationMatrix();
      const Eigen::Matrix3d minus = Eigen::AngleAxisd(-tilt, axis).toRotationMatrix();
      const Eigen::Matrix3d turn = (plus * dr).dot(up) < (minus * dr).dot(up) ? plus : minus;
      PalmCandidate v = c;
      v.variant = PalmCandidate::Variant::Tilted;
      Eigen::Isometry3d grc = c.grcPose;
      grc.linear() = turn * R;
      completeVariant(v, grc, robot, hand, style, ocpAxes, ocp.e_o, seed, rng, budget);
      out.push_back(v);
    }
  }
  // After the others, so that theirs draw what they drew before this variant existed.
  for (const PalmCandidate& c : centred)
  {
    if (!c.contains || c.rejection == PalmCandidate::Rejection::TouchingFace)
      continue;
    // From above: the GRC backed off along d_r until its far face is level with the OCP's far
    // face, so that a GRC deeper than the object no longer reaches into what it stands on.
    const Eigen::Vector3d dr = c.grcPose.linear().col(ga) * g.approachSign();
    const double depthRoom = g.edges[ga] - extentAlong(ocpAxes, ocp.e_o, dr);
    if (dr.dot(up) > -0.5 || depthRoom <= 2e-3)
      continue;
    PalmCandidate v = c;
    v.variant = PalmCandidate::Variant::Raised;
    Eigen::Isometry3d grc = c.grcPose;
    grc.translation() -= 0.5 * depthRoom * dr;
    completeVariant(v, grc, robot, hand, style, ocpAxes, ocp.e_o, seed, rng, budget);
    out.push_back(v);
  }
  return out;
}

double extentAlong(const Eigen::Matrix3d& R, const Eigen::Vector3d& e, const Eigen::Vector3d& u)
{
  double s = 0.0;
  for (int j = 0; j < 3; ++j)
    s += std::abs(u.dot(R.col(j))) * e[j];
  return s;
}

void scorePalmCandidates(const RobotModel& robot, const HandDescription& hand,
  const GraspStyle& style, const ObjectModel& object, std::vector<PalmCandidate>& candidates,
  const PalmScoring& scoring)
{
  double bottom = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& v : object.mesh.vertices)
    bottom = std::min(bottom, (object.pose * v).z());
  Eigen::Vector3d towardObject = Eigen::Vector3d::Zero();
  if (scoring.approachFromBase && hand.arm.baseLinkIndex >= 0)
  {
    const Eigen::Vector3d base =
      linkPose(robot, robot.neutral(), hand.arm.baseLinkIndex).translation();
    towardObject = object.pose * object.mesh.bounds().center() - base;
    towardObject.z() = 0.0;
    towardObject = towardObject.norm() > 1e-9 ? towardObject.normalized() : Eigen::Vector3d::Zero();
  }
  const std::vector<int> links = hand.handLinks(robot);
  for (PalmCandidate& c : candidates)
  {
    if (!c.ikSolved)
      continue;
    const std::vector<Eigen::Isometry3d> poses = forwardKinematics(robot, c.q);
    double lowest = std::numeric_limits<double>::infinity();
    for (int l : links)
      lowest = std::min(lowest, poses[l].translation().z());
    c.clearance = lowest - bottom;
    c.score = c.wristNorm + 2.0 * std::max(0.0, 1.0 - c.clearance / scoring.clearanceMargin);
    if (towardObject.squaredNorm() > 0.0)
    {
      Eigen::Vector3d a =
        c.grcPose.linear().col(style.grc.approachAxis()) * style.grc.approachSign();
      a.z() = 0.0;
      const double along = a.norm() > 1e-9 ? a.normalized().dot(towardObject) : 0.0;
      c.score += 1.0 - along;
    }
  }
}

int rankPalmCandidates(CollisionWorld& world, std::vector<PalmCandidate>& candidates, int palmLink,
  bool byScore, bool palmCheckOnCentred)
{
  CollisionCheckRequest envOnly;
  envOnly.object = false;
  envOnly.stopAtFirst = true;
  for (PalmCandidate& c : candidates)
  {
    if (!c.ikSolved)
      continue;
    world.setJointValues(c.q);
    const CollisionReport rep = world.checkRobot(envOnly);
    // A variant moves the palm off the OCP's centre: it may sink it into the object's other
    // regions, which the GRC does not enclose; a centred pose of a style held at an OCP's end
    // may put it into that OCP, deeper than the GRC.
    const bool checkPalm = c.variant != PalmCandidate::Variant::Centred || palmCheckOnCentred;
    if (!rep.inCollision && checkPalm && palmLink >= 0 && world.linkCollidesObject(palmLink))
    {
      c.ikSolved = false;
      c.rejection = PalmCandidate::Rejection::Collision;
      c.collisionPair = { "palm", "object" };
      c.reason = "the palm hits the object at this variant";
      continue;
    }
    if (!rep.inCollision)
      continue;
    c.ikSolved = false;
    c.rejection = PalmCandidate::Rejection::Collision;
    if (!rep.pairs.empty())
      c.collisionPair = rep.pairs[0];
    c.reason = "robot hits " +
      (rep.pairs.empty() ? std::string("the environment")
                         : rep.pairs[0].first + " - " + rep.pairs[0].second) +
      " at the nominal pose";
  }
  std::stable_sort(candidates.begin(), candidates.end(),
    [byScore](const PalmCandidate& a, const PalmCandidate& b)
    {
      if (a.ikSolved != b.ikSolved)
        return a.ikSolved;
      if (!a.ikSolved)
        return false;
      if (byScore)
        return a.score < b.score;
      const bool ca = a.variant == PalmCandidate::Variant::Centred;
      const bool cb = b.variant == PalmCandidate::Variant::Centred;
      if (ca != cb)
        return ca;
      return a.wristNorm < b.wristNorm;
    });
  return static_cast<int>(std::count_if(
    candidates.begin(), candidates.end(), [](const PalmCandidate& c) { return c.ikSolved; }));
}

} // namespace graspbox
