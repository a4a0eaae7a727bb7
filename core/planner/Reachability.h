#pragma once
// The reachability of a grasp style on the workspace's object: every nominal palm pose of the
// style (paper Fig. 5: the GRC's approach face on each face of each OCP, in four rotations) with
// the search's verdict on it, so that a user sees where to move the object or the arm's base. The
// verdicts are the search's own stages (search/PalmCandidates.h: containment, arm IK, the robot's
// collisions in the search's world), run on every OCP rather than only the one style selection
// picks.
#include "planner/Workspace.h"
#include "search/PalmCandidates.h"

#include <cstdint>
#include <vector>

namespace graspbox
{

/// What a nominal palm pose came to, in the order the search rejects.
enum class PalmOutcome
{
  Ok,           ///< the GRC contains the OCP, the arm reaches the pose, the robot hits nothing
  TouchingFace, ///< the OCP face touches another OCP: no approach through it
  Containment,  ///< the GRC cannot contain the OCP in this rotation
  ArmIk,        ///< the arm IK has no solution
  Collision     ///< the robot at the pose hits the environment or itself
};
/// "ok", "touching_face", "containment", "arm_ik", "collision".
const char* palmOutcomeName(PalmOutcome outcome);
PalmOutcome palmOutcome(const PalmCandidate& candidate);

struct ReachabilityMap
{
  int styleId = 0;
  /// Every OCP's 24 nominal candidates, OCP by OCP, faces and rotations in nominalPalmCandidates'
  /// order; world poses, the reason of each rejection in `reason`.
  std::vector<PalmCandidate> candidates;
  /// How many candidates have each outcome (indexed by PalmOutcome).
  int counts[5] = { 0, 0, 0, 0, 0 };
};

/// The reachability of style `styleId` on the workspace's object at posture `start` (the IK starts
/// from it with the style's reference posture, as the search's does), the IK's restarts drawn from
/// `seed`. Deterministic. Throws InvalidArgument without an object, a hand description, or such a
/// style.
ReachabilityMap reachability(
  const Workspace& ws, int styleId, const Eigen::VectorXd& start, std::uint64_t seed = 1);

} // namespace graspbox
