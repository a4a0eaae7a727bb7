#include "search/PalmCandidates.h"

#include "collision/CollisionWorld.h"
#include "util/Format.h"

#include <algorithm>
#include <cmath>

namespace graspbox
{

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
      c.contains = grc.edges[gb] > eB && grc.edges[gc] > eC &&
        (style.type == GraspType::Fingertip || grc.edges[ga] > ocp.e_o[a]);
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

int rankPalmCandidates(CollisionWorld& world, std::vector<PalmCandidate>& candidates)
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
    [](const PalmCandidate& a, const PalmCandidate& b)
    {
      if (a.ikSolved != b.ikSolved)
        return a.ikSolved;
      return a.ikSolved && a.wristNorm < b.wristNorm;
    });
  return static_cast<int>(std::count_if(
    candidates.begin(), candidates.end(), [](const PalmCandidate& c) { return c.ikSolved; }));
}

} // namespace graspbox
