#pragma once
// The search request's named choices as graspbox-cli and the Python module spell them
// (docs/cli.md): one place for the names, so both fronts map them the same way. Each setter
// throws InvalidArgument naming the option and the accepted values for an unknown name.
#include "search/GraspSearch.h"

#include <string>

namespace graspbox
{

/// fast (expanding polytope + LP, exact), hull (qhull union hull + LP, the reference) or
/// combination (union hull + the paper's combination hull).
void setFinalTest(ClosureParameters& params, const std::string& name);
/// none (only exact tests reject) or ellipsoid (the paper's eq. 3 rejects first).
void setPrefilter(SearchRequest& request, const std::string& name);
/// in-turn (every kept style, best first) or best (the paper's single best style).
void setStyleOrder(SearchRequest& request, const std::string& name);
/// extended (nominal palm poses, then slid, tilted and raised variants) or paper.
void setPalmCandidates(SearchRequest& request, const std::string& name);
/// wrist-norm (the paper's: centred candidates by wrist norm, then the variants) or score
/// (PalmScoring: wrist norm, clearance and, when asked, the approach side).
void setPalmRanking(SearchRequest& request, const std::string& name);
/// point or soft_finger, for every style (overrides the hand file's).
void setContactModel(SearchRequest& request, const std::string& name);

} // namespace graspbox
