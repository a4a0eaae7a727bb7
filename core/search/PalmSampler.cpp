#include "search/PalmSampler.h"

#include "collision/CollisionWorld.h"
#include "search/SearchTracer.h"

#include <algorithm>
#include <cmath>

namespace graspbox
{

PalmSampler::PalmSampler(const RobotModel& robot, const HandDescription& hand,
  const GraspStyle& style, CollisionWorld& world, const SearchRequest& request)
  : robot_(robot)
  , hand_(hand)
  , style_(style)
  , world_(world)
  , request_(request)
  , armVariables_(independentOf(robot, hand.arm.variables))
  , grcToPalm_(style.grc.pose().inverse())
  , usePalm_(request.palmContact && style.type == GraspType::Enveloping)
{
}

Eigen::Vector3d PalmSampler::offsetRange(const PalmCandidate& candidate,
  const Eigen::Matrix3d& ocpAxes, const Eigen::Vector3d& ocpEdges) const
{
  Eigen::Vector3d half;
  for (int i = 0; i < 3; ++i)
  {
    const double extent = extentAlong(ocpAxes, ocpEdges, candidate.grcPose.linear().col(i));
    half[i] = std::max(
      request_.minPalmRange, std::min(0.5 * (style_.grc.edges[i] - extent), 0.25 * extent));
  }
  return half;
}

PalmSample PalmSampler::sample(
  const PalmCandidate& candidate, const Eigen::Vector3d& half, Random& rng, StageTimes& timing)
{
  StageTimer timer(timing.ikMs);
  PalmSample s;
  // Δp_p: the OCP's position w.r.t. its nominal one, in the GRC frame.
  s.deltaPalm = rng.uniformInBox(half);
  Eigen::Isometry3d grcPose = candidate.grcPose;
  grcPose.translation() -= grcPose.linear() * s.deltaPalm;
  s.palmPose = grcPose * grcToPalm_;
  const IkResult ik = solvePalmIk(robot_, hand_, candidate.q,
    palmIkRequest(hand_, armVariables_, s.palmPose, request_.ik.palmSample), rng);
  if (!ik.success)
  {
    s.reason = "arm IK failed";
    return s;
  }
  s.q = ik.q;
  if (usePalm_ && !bringPalmOnto(s, grcPose.linear(), rng))
  {
    s.reason = "palm could not be brought onto the object";
    return s;
  }
  s.ok = true;
  return s;
}

bool PalmSampler::bringPalmOnto(PalmSample& s, const Eigen::Matrix3d& grcAxes, Random& rng)
{
  const Eigen::Vector3d dWorld = (grcAxes * style_.grc.approach).normalized();
  DistanceRequest exact;
  exact.useConvexPieces = false;
  for (int it = 0; it < 4; ++it)
  {
    world_.setJointValues(s.q);
    const DistanceResult d = world_.linkObjectDistance(hand_.palmLinkIndex, exact);
    if (!d.valid() || !(d.distance > 0.0))
      return false;
    if (d.distance <= request_.contactTolerance)
    {
      Contact c;
      c.position = d.pointOnObject;
      c.normal = -d.objectNormal;
      c.link = hand_.palmLinkIndex;
      s.palmContact = c;
      return true;
    }
    // Move by the gap along d_r, less half the tolerance (the gap is measured along the nearest
    // direction, which is no longer than the gap along d_r).
    s.palmPose.translation() += dWorld * (d.distance - 0.5 * request_.contactTolerance);
    const IkResult ik = solvePalmIk(robot_, hand_, s.q,
      palmIkRequest(hand_, armVariables_, s.palmPose, request_.ik.palmApproach), rng);
    if (!ik.success)
      return false;
    s.q = ik.q;
  }
  return false;
}

} // namespace graspbox
