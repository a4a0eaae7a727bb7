#pragma once
// Which link pairs a self-collision check may skip, found once per robot (as MoveIt's setup
// assistant does): adjacent links, rigidly attached links, and pairs touching in every sampled
// posture. See docs/model.md for the rule.
#include "model/RobotModel.h"
#include "util/Random.h"

#include <utility>
#include <vector>

namespace graspbox
{

/// Pairs (a < b, sorted) of links with collision geometry that never need checking because of the
/// tree alone: links joined by fixed joints only (constant relative pose), and links whose rigid
/// groups are adjacent, i.e. one movable joint apart once groups without collision geometry in
/// between are skipped (a child group is paired with its nearest ancestor group that has geometry).
std::vector<std::pair<int, int>> adjacentLinkPairs(const RobotModel& model);

/// adjacentLinkPairs plus every other pair of links with geometry that collides in all of
/// `samples` postures drawn from `rng` (independent variables uniform within their limits,
/// continuous joints in [-pi, pi), mimic joints derived). Sorted, a < b. Throws InvalidArgument
/// when samples < 1.
std::vector<std::pair<int, int>> computeAlwaysIgnoredPairs(
  const RobotModel& model, Random& rng, int samples = 200);

} // namespace graspbox
