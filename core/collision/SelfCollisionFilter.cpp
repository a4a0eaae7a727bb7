// Self-collision filtering: adjacency from the tree, "always touching" pairs from sampling.
#include "collision/SelfCollisionFilter.h"

#include "collision/CollisionWorld.h"
#include "model/Kinematics.h"
#include "util/Error.h"

#include <algorithm>
#include <memory>
#include <set>

namespace graspbox
{

namespace
{

/// Rigid group of each link: the topmost link reached through fixed joints.
std::vector<int> rigidGroups(const RobotModel& m)
{
  const int nl = static_cast<int>(m.links().size());
  std::vector<int> group(nl, -1);
  // Joints are depth first, so a parent's group is known before its child's.
  group[m.rootLink()] = m.rootLink();
  for (const Joint& j : m.joints())
    group[j.childLink] = j.movable() ? j.childLink : group[j.parentLink];
  return group;
}

} // namespace

std::vector<std::pair<int, int>> adjacentLinkPairs(const RobotModel& model)
{
  const int nl = static_cast<int>(model.links().size());
  const std::vector<int> group = rigidGroups(model);
  std::vector<std::vector<int>> members(nl); // links with geometry per group head
  for (int l = 0; l < nl; ++l)
    if (!model.link(l).collisions.empty())
      members[group[l]].push_back(l);

  std::set<std::pair<int, int>> pairs;
  auto addAll = [&](const std::vector<int>& A, const std::vector<int>& B)
  {
    for (int a : A)
      for (int b : B)
        if (a != b)
          pairs.emplace(std::min(a, b), std::max(a, b));
  };
  for (int g = 0; g < nl; ++g)
  {
    if (group[g] != g || members[g].empty())
      continue;
    addAll(members[g], members[g]);
    // Nearest ancestor group with geometry.
    int l = g;
    while (model.link(l).parentJoint >= 0)
    {
      const int up = group[model.joint(model.link(l).parentJoint).parentLink];
      if (!members[up].empty())
      {
        addAll(members[g], members[up]);
        break;
      }
      l = up;
    }
  }
  return { pairs.begin(), pairs.end() };
}

std::vector<std::pair<int, int>> computeAlwaysIgnoredPairs(
  const RobotModel& model, Random& rng, int samples)
{
  if (samples < 1)
    throw InvalidArgument("computeAlwaysIgnoredPairs: samples must be >= 1");
  const std::vector<std::pair<int, int>> adjacent = adjacentLinkPairs(model);
  std::set<std::pair<int, int>> ignored(adjacent.begin(), adjacent.end());

  // A non-owning pointer: the world lives only inside this call.
  CollisionWorld world(std::shared_ptr<const RobotModel>(&model, [](const RobotModel*) {}));
  const int nl = static_cast<int>(model.links().size());
  std::vector<std::pair<int, int>> candidates;
  for (int a = 0; a < nl; ++a)
    for (int b = a + 1; b < nl; ++b)
      if (world.collisionModel().linkHasGeometry(a) && world.collisionModel().linkHasGeometry(b) &&
        !ignored.count({ a, b }))
        candidates.emplace_back(a, b);

  // A pair stays a candidate while it has collided in every posture so far.
  for (int s = 0; s < samples && !candidates.empty(); ++s)
  {
    Eigen::VectorXd q = model.neutral();
    for (int v : model.independentVariables())
    {
      const Joint& j = model.joint(model.variableJoint(v));
      q[v] = j.lower < j.upper ? rng.uniform(j.lower, j.upper) : j.lower;
    }
    model.applyMimic(q);
    world.setJointValues(q);
    std::vector<std::pair<int, int>> still;
    for (const auto& [a, b] : candidates)
      if (world.linksCollide(a, b))
        still.emplace_back(a, b);
    candidates = std::move(still);
  }
  ignored.insert(candidates.begin(), candidates.end());
  return { ignored.begin(), ignored.end() };
}

} // namespace graspbox
