#pragma once
// Why a plan found nothing, or what stood in its way: the nominal palm poses' rejections split by
// cause (a face touching another OCP, containment, arm IK with its closest residual, collision with
// the pairs hit) and one sentence about the nearest miss. Computed from a SearchResult; no planning.
#include "search/GraspSearch.h"

#include <map>
#include <string>
#include <utility>

namespace graspbox
{

struct PalmPoseCauses
{
  int touchingFace = 0;
  int containment = 0;
  int armIk = 0;
  int collision = 0;
  double closestIkResidual = -1.0; ///< m, over the ArmIk rejections; -1 when none
  /// The ArmIk rejection with that residual: its index in SearchResult::palmCandidates; -1 when
  /// none.
  int closestIkCandidate = -1;
  /// The Containment rejection that missed by least: its GRC edge and the OCP extent that edge
  /// must exceed, m; -1 when none.
  double closestGrcEdge = -1.0, closestOcpExtent = -1.0;
  std::map<std::pair<std::string, std::string>, int> collisionPairs; ///< pair -> nominal poses
};

/// "+x", "-x", "+y", "-y", "+z" or "-z": an OCP face as PalmCandidate::face numbers it.
const char* ocpFaceName(int face);
/// "centred", "slid", "tilted" or "raised".
const char* variantName(PalmCandidate::Variant variant);

/// The palm candidates' rejections of `result`, by cause; with `styleId`, of that style's only.
PalmPoseCauses palmPoseCauses(const SearchResult& result, int styleId = -1);

/// One sentence on why `result` found no grasp ("" when it found one): the style selection's
/// verdict when no style was kept, else per style searched the nominal palm poses' causes with the
/// closest containment miss, the closest arm IK residual and the most frequent collision pair, or
/// the stage that rejected its samples most.
std::string whyNoGrasp(const SearchResult& result);

} // namespace graspbox
