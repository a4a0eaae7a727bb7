// RobotModel: validation of the tree, depth-first ordering of the joints, numbering of the joint
// variables, limits and mimic handling.
#include "model/RobotModel.h"

#include "util/Error.h"

#include <cmath>
#include <set>

namespace graspbox
{

namespace
{

bool finiteIso(const Eigen::Isometry3d& T)
{
  return T.matrix().allFinite();
}

[[noreturn]] void fail(const std::string& robot, const std::string& what)
{
  throw InvalidArgument("robot '" + robot + "': " + what);
}

void validateGeometry(const std::string& robot, const std::string& link, const Geometry& g)
{
  const std::string where = "link '" + link + "' geometry: ";
  if (!finiteIso(g.origin))
    fail(robot, where + "non-finite origin");
  switch (g.kind)
  {
    case Geometry::Kind::Box:
      if (!g.size.allFinite() || (g.size.array() < 0.0).any())
        fail(robot, where + "box size must be finite and non-negative");
      break;
    case Geometry::Kind::Cylinder:
      if (!std::isfinite(g.radius) || !std::isfinite(g.length) || g.radius < 0.0 || g.length < 0.0)
        fail(robot, where + "cylinder radius and length must be finite and non-negative");
      break;
    case Geometry::Kind::Sphere:
      if (!std::isfinite(g.radius) || g.radius < 0.0)
        fail(robot, where + "sphere radius must be finite and non-negative");
      break;
    case Geometry::Kind::Mesh:
      if (!g.mesh)
        fail(robot, where + "mesh geometry without a mesh");
      if (!g.mesh->allFinite())
        fail(robot, where + "mesh has non-finite vertices");
      break;
  }
}

} // namespace

Mesh Geometry::toMesh() const
{
  switch (kind)
  {
    case Kind::Box:
      return makeBox(size);
    case Kind::Cylinder:
      return makeCylinder(radius, length);
    case Kind::Sphere:
      return makeSphere(radius);
    case Kind::Mesh:
      return mesh ? *mesh : Mesh{};
  }
  return Mesh{};
}

namespace
{

// Link names unique and non-empty, masses and geometries valid; joint names unique.
void checkNames(
  const std::string& model, const std::vector<Link>& links, const std::vector<Joint>& joints)
{
  std::set<std::string> seen;
  for (const Link& l : links)
  {
    if (l.name.empty())
      fail(model, "a link has an empty name");
    if (!seen.insert(l.name).second)
      fail(model, "duplicate link name '" + l.name + "'");
    if (!std::isfinite(l.mass) || l.mass < 0.0)
      fail(model, "link '" + l.name + "' has a non-finite or negative mass");
    for (const Geometry& g : l.visuals)
      validateGeometry(model, l.name, g);
    for (const Geometry& g : l.collisions)
      validateGeometry(model, l.name, g);
  }
  seen.clear();
  for (const Joint& j : joints)
    if (!seen.insert(j.name).second)
      fail(model, "duplicate joint name '" + j.name + "'");
}

// Joint i's links, origin, limits, axis (normalised) and mimic reference; records the link's
// parent joint in parentOf. Continuous joints without finite limits get -pi..pi.
void checkJoint(const std::string& model, const std::vector<Link>& links,
  std::vector<Joint>& joints, int i, std::vector<int>& parentOf)
{
  const int nl = static_cast<int>(links.size());
  const int nj = static_cast<int>(joints.size());
  Joint& j = joints[i];
  const std::string where = "joint '" + j.name + "': ";
  if (j.parentLink < 0 || j.parentLink >= nl)
    fail(model, where + "unknown parent link (index " + std::to_string(j.parentLink) + ")");
  if (j.childLink < 0 || j.childLink >= nl)
    fail(model, where + "unknown child link (index " + std::to_string(j.childLink) + ")");
  if (j.parentLink == j.childLink)
    fail(model, where + "parent and child are the same link");
  if (parentOf[j.childLink] >= 0)
    fail(model,
      "link '" + links[j.childLink].name + "' is the child of two joints ('" +
        joints[parentOf[j.childLink]].name + "' and '" + j.name + "')");
  parentOf[j.childLink] = i;
  if (!finiteIso(j.origin))
    fail(model, where + "non-finite origin");
  if (!std::isfinite(j.velocity) || !std::isfinite(j.effort))
    fail(model, where + "non-finite velocity or effort limit");
  if (!std::isfinite(j.mimicMultiplier) || !std::isfinite(j.mimicOffset))
    fail(model, where + "non-finite mimic multiplier or offset");
  if (j.movable())
  {
    if (!j.axis.allFinite())
      fail(model, where + "non-finite axis");
    const double n = j.axis.norm();
    if (n < 1e-12)
      fail(model, where + "zero axis");
    j.axis /= n;
  }
  if (j.type == JointType::Continuous)
  {
    // Unbounded for clamping and FK; -pi..pi is the range samplers draw from.
    if (!(std::isfinite(j.lower) && std::isfinite(j.upper) && j.lower < j.upper))
    {
      j.lower = -M_PI;
      j.upper = M_PI;
    }
  }
  else if (j.movable())
  {
    if (!std::isfinite(j.lower) || !std::isfinite(j.upper))
      fail(model, where + "non-finite limits");
    if (j.lower > j.upper)
      fail(model, where + "lower limit above upper limit");
  }
  if (j.isMimic())
  {
    if (j.mimicJoint >= nj)
      fail(model, where + "mimics an unknown joint");
    if (j.mimicJoint == i)
      fail(model, where + "mimics itself");
    if (!j.movable())
      fail(model, where + "a fixed joint cannot be a mimic joint");
    if (!joints[j.mimicJoint].movable())
      fail(model, where + "mimics the fixed joint '" + joints[j.mimicJoint].name + "'");
  }
}

// Follows each chain of mimic leaders; it must end within nj steps.
void checkMimicCycles(const std::string& model, const std::vector<Joint>& joints)
{
  const int nj = static_cast<int>(joints.size());
  for (int i = 0; i < nj; ++i)
  {
    int k = i, steps = 0;
    while (joints[k].isMimic())
    {
      k = joints[k].mimicJoint;
      if (++steps > nj)
        fail(model, "mimic cycle through joint '" + joints[i].name + "'");
    }
  }
}

// The one link without a parent joint.
int findRoot(
  const std::string& model, const std::vector<Link>& links, const std::vector<int>& parentOf)
{
  const int nl = static_cast<int>(links.size());
  std::vector<int> roots;
  for (int l = 0; l < nl; ++l)
    if (parentOf[l] < 0)
      roots.push_back(l);
  if (roots.empty())
    fail(model, "no root link (the joints form a cycle)");
  if (roots.size() > 1)
    fail(model,
      "more than one root link ('" + links[roots[0]].name + "' and '" + links[roots[1]].name +
        "')");
  return roots[0];
}

// Input joint indices in depth-first (pre-order) order from the root, children in input order;
// every link reached exactly once.
std::vector<int> depthFirstJoints(const std::string& model, const std::vector<Link>& links,
  const std::vector<Joint>& joints, int root)
{
  const int nl = static_cast<int>(links.size());
  const int nj = static_cast<int>(joints.size());
  std::vector<std::vector<int>> children(nl);
  for (int i = 0; i < nj; ++i)
    children[joints[i].parentLink].push_back(i);
  std::vector<int> order; // input joint indices in depth-first order
  order.reserve(nj);
  std::vector<char> reached(nl, 0);
  reached[root] = 1;
  // Explicit stack of (link, next child to visit): children are visited in input order.
  std::vector<std::pair<int, std::size_t>> frames{ { root, 0 } };
  while (!frames.empty())
  {
    auto& [link, next] = frames.back();
    if (next >= children[link].size())
    {
      frames.pop_back();
      continue;
    }
    const int ji = children[link][next++];
    const int child = joints[ji].childLink;
    if (reached[child])
      fail(model, "link '" + links[child].name + "' is reached twice (cycle)");
    reached[child] = 1;
    order.push_back(ji);
    frames.emplace_back(child, 0);
  }
  for (int l = 0; l < nl; ++l)
    if (!reached[l])
      fail(model, "link '" + links[l].name + "' is not connected to the root (cycle)");

  return order;
}

} // namespace

RobotModel::RobotModel(std::string name, std::vector<Link> links, std::vector<Joint> joints)
  : name_(std::move(name))
{
  const int nl = static_cast<int>(links.size());
  const int nj = static_cast<int>(joints.size());
  if (nl == 0)
    fail(name_, "no links");
  checkNames(name_, links, joints);
  std::vector<int> parentOf(nl, -1); // input joint index whose child is the link
  for (int i = 0; i < nj; ++i)
    checkJoint(name_, links, joints, i, parentOf);
  checkMimicCycles(name_, joints);
  root_ = findRoot(name_, links, parentOf);
  const std::vector<int> order = depthFirstJoints(name_, links, joints, root_);
  // Re-number joints; remap mimic references; rebuild the link-joint connectivity.
  std::vector<int> newIndex(nj, -1);
  for (int k = 0; k < nj; ++k)
    newIndex[order[k]] = k;
  joints_.resize(nj);
  for (int k = 0; k < nj; ++k)
  {
    joints_[k] = joints[order[k]];
    if (joints_[k].isMimic())
      joints_[k].mimicJoint = newIndex[joints_[k].mimicJoint];
  }
  links_ = std::move(links);
  for (Link& l : links_)
  {
    l.parentJoint = -1;
    l.childJoints.clear();
  }
  for (int k = 0; k < nj; ++k)
  {
    links_[joints_[k].childLink].parentJoint = k;
    links_[joints_[k].parentLink].childJoints.push_back(k);
  }

  // Variables in depth-first joint order.
  variableJoints_.clear();
  independent_.clear();
  for (int k = 0; k < nj; ++k)
  {
    Joint& j = joints_[k];
    if (!j.movable())
    {
      j.variable = -1;
      continue;
    }
    j.variable = static_cast<int>(variableJoints_.size());
    variableJoints_.push_back(k);
    if (!j.isMimic())
      independent_.push_back(j.variable);
  }
}

int RobotModel::linkIndex(const std::string& name) const
{
  for (std::size_t i = 0; i < links_.size(); ++i)
    if (links_[i].name == name)
      return static_cast<int>(i);
  return -1;
}

int RobotModel::jointIndex(const std::string& name) const
{
  for (std::size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].name == name)
      return static_cast<int>(i);
  return -1;
}

Eigen::VectorXd RobotModel::neutral() const
{
  Eigen::VectorXd q = clamp(Eigen::VectorXd::Zero(dof()));
  applyMimic(q);
  return q;
}

Eigen::VectorXd RobotModel::clamp(const Eigen::VectorXd& q) const
{
  if (q.size() != dof())
    throw InvalidArgument("RobotModel::clamp: joint vector of size " + std::to_string(q.size()) +
      ", expected " + std::to_string(dof()));
  Eigen::VectorXd out = q;
  for (int v = 0; v < dof(); ++v)
  {
    const Joint& j = joints_[variableJoints_[v]];
    if (j.type == JointType::Continuous)
      continue;
    out[v] = std::min(std::max(out[v], j.lower), j.upper);
  }
  return out;
}

void RobotModel::applyMimic(Eigen::VectorXd& q) const
{
  if (q.size() != dof())
    throw InvalidArgument("RobotModel::applyMimic: joint vector of size " +
      std::to_string(q.size()) + ", expected " + std::to_string(dof()));
  // Each mimic variable is an affine function of its ultimate (non-mimic) leader: compose the
  // chain's maps, so the result does not depend on the order in which variables are visited.
  for (int v = 0; v < dof(); ++v)
  {
    int k = variableJoints_[v];
    if (!joints_[k].isMimic())
      continue;
    double m = 1.0, o = 0.0; // q_v = m * q_leader + o
    while (joints_[k].isMimic())
    {
      const Joint& j = joints_[k];
      // q_k = j.mult * q_leader(k) + j.off; substituting: q_v = m*(mult*q_l + off) + o
      o = m * j.mimicOffset + o;
      m = m * j.mimicMultiplier;
      k = j.mimicJoint;
    }
    q[v] = m * q[joints_[k].variable] + o;
  }
}

bool RobotModel::withinLimits(const Eigen::VectorXd& q, double tolerance) const
{
  if (q.size() != dof())
    return false;
  for (int v = 0; v < dof(); ++v)
  {
    if (!std::isfinite(q[v]))
      return false;
    const Joint& j = joints_[variableJoints_[v]];
    if (j.type == JointType::Continuous)
      continue;
    if (q[v] < j.lower - tolerance || q[v] > j.upper + tolerance)
      return false;
  }
  return true;
}

std::vector<int> RobotModel::chainTo(int link) const
{
  if (link < 0 || link >= static_cast<int>(links_.size()))
    throw InvalidArgument(
      "RobotModel::chainTo: link index " + std::to_string(link) + " out of range");
  std::vector<int> chain;
  int l = link;
  while (true)
  {
    chain.push_back(l);
    const int pj = links_[l].parentJoint;
    if (pj < 0)
      break;
    l = joints_[pj].parentLink;
  }
  return { chain.rbegin(), chain.rend() };
}

std::vector<int> RobotModel::jointsBetween(int from, int to) const
{
  const int nl = static_cast<int>(links_.size());
  if (from < 0 || from >= nl || to < 0 || to >= nl)
    throw InvalidArgument("RobotModel::jointsBetween: link index out of range");
  std::vector<int> js;
  int l = to;
  while (l != from)
  {
    const int pj = links_[l].parentJoint;
    if (pj < 0)
      throw InvalidArgument("RobotModel::jointsBetween: link '" + links_[from].name +
        "' is not an ancestor of '" + links_[to].name + "'");
    if (joints_[pj].movable())
      js.push_back(pj);
    l = joints_[pj].parentLink;
  }
  return { js.rbegin(), js.rend() };
}

} // namespace graspbox
