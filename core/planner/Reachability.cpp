#include "planner/Reachability.h"

#include "collision/CollisionWorld.h"
#include "hand/HandDescription.h"
#include "model/Kinematics.h"
#include "util/Error.h"
#include "util/Random.h"

#include <algorithm>

namespace graspbox
{

const char* palmOutcomeName(PalmOutcome outcome)
{
  switch (outcome)
  {
    case PalmOutcome::Ok:
      return "ok";
    case PalmOutcome::TouchingFace:
      return "touching_face";
    case PalmOutcome::Containment:
      return "containment";
    case PalmOutcome::ArmIk:
      return "arm_ik";
    case PalmOutcome::Collision:
      return "collision";
  }
  return "?";
}

PalmOutcome palmOutcome(const PalmCandidate& c)
{
  switch (c.rejection)
  {
    case PalmCandidate::Rejection::None:
      return PalmOutcome::Ok;
    case PalmCandidate::Rejection::TouchingFace:
      return PalmOutcome::TouchingFace;
    case PalmCandidate::Rejection::Containment:
      return PalmOutcome::Containment;
    case PalmCandidate::Rejection::ArmIk:
      return PalmOutcome::ArmIk;
    case PalmCandidate::Rejection::Collision:
      return PalmOutcome::Collision;
  }
  return PalmOutcome::Ok;
}

ReachabilityMap reachability(
  const Workspace& ws, int styleId, const Eigen::VectorXd& start, std::uint64_t seed)
{
  if (!ws.object)
    throw InvalidArgument("reachability needs an object");
  if (!ws.hand)
    throw InvalidArgument("reachability needs a hand description");
  const GraspStyle* style = nullptr;
  for (const GraspStyle& s : ws.hand->styles)
    if (s.id == styleId)
      style = &s;
  if (!style)
    throw InvalidArgument("the hand has no grasp style " + std::to_string(styleId));
  if (start.size() != ws.robot->dof())
    throw InvalidArgument("reachability: the posture has the wrong number of joints");
  // The search's collision model and OCPs (built once per object, then shared), a world of its
  // own over them and its IK seed.
  SearchModel sw = makeSearchModel(ws, true);
  CollisionWorld world(sw.collision);
  const Eigen::VectorXd seedPosture = applyPosture(*ws.robot, start, style->referencePosture);
  Random rng(seed);
  ReachabilityMap map;
  map.styleId = styleId;
  for (int o = 0; o < static_cast<int>(sw.ocps.size()); ++o)
  {
    std::vector<PalmCandidate> cands = nominalPalmCandidates(
      *ws.robot, *ws.hand, *style, *ws.object, sw.ocps[o], o, seedPosture, rng);
    rankPalmCandidates(world, cands, ws.hand->palmLinkIndex);
    // rankPalmCandidates puts the usable ones first; the map keeps nominalPalmCandidates' order.
    std::stable_sort(cands.begin(), cands.end(),
      [](const PalmCandidate& a, const PalmCandidate& b)
      { return a.face != b.face ? a.face < b.face : a.rotation < b.rotation; });
    map.candidates.insert(map.candidates.end(), cands.begin(), cands.end());
  }
  for (const PalmCandidate& c : map.candidates)
    ++map.counts[static_cast<int>(palmOutcome(c))];
  return map;
}

} // namespace graspbox
