#include "planner/InfoReport.h"

#include "collision/CollisionWorld.h"
#include "geometry/Mesh.h"
#include "model/Kinematics.h"
#include "model/RobotComposition.h"
#include "planner/ObjectPlacement.h"
#include "util/Error.h"

#include <iomanip>
#include <sstream>

namespace graspbox
{

namespace
{
const char* jointTypeName(JointType t)
{
  switch (t)
  {
    case JointType::Revolute:
      return "revolute";
    case JointType::Continuous:
      return "continuous";
    case JointType::Prismatic:
      return "prismatic";
    case JointType::Fixed:
      return "fixed";
  }
  return "?";
}
} // namespace

namespace
{
/// The object's stable rests on the support, as world poses on the same spot. The workspace's
/// placement when it made one; else computed for the environment's support, when there is one
/// the object fits on (an object given a pose lists its rests too, for `--object-rest N`).
void addRests(const Workspace& ws, ObjectInfo& oi)
{
  oi.placed = ws.placement.has_value();
  std::optional<ObjectPlacement> p = ws.placement;
  if (!p && !ws.environment.empty())
  {
    try
    {
      p = placeOnSupport(*ws.object, ws.environment, armBasePosition(ws));
    }
    catch (const Error&)
    {
      return; // no support, no stable rest, or it does not fit: nothing to list
    }
  }
  if (!p)
    return;
  oi.support = p->support.link;
  oi.rest = ws.placement ? p->restIndex : -1;
  for (const RestPose& rest : p->rests)
  {
    oi.restPoses.push_back(restingPose(rest, p->centerOfMass, p->support.z, p->spot));
    oi.restHeights.push_back(rest.comHeight);
  }
}
} // namespace

InfoReport makeInfoReport(const Workspace& ws)
{
  InfoReport r;
  const RobotModel& robot = *ws.robot;
  r.robotName = robot.name();
  r.robotFile = ws.robotFile;
  r.armFile = ws.armFile;
  if (!ws.armFile.empty() && robot.jointIndex(kMountJointName) >= 0)
    r.mountLink = robot.link(robot.joint(robot.jointIndex(kMountJointName)).parentLink).name;
  r.floating = ws.hand && ws.hand->floating;
  r.handFile = ws.handFile;
  r.sceneFile = ws.sceneFile;
  r.dof = robot.dof();
  r.independentDof = static_cast<int>(robot.independentVariables().size());
  for (int v = 0; v < robot.dof(); ++v)
  {
    const Joint& j = robot.joint(robot.variableJoint(v));
    JointInfo ji;
    ji.name = j.name;
    ji.type = jointTypeName(j.type);
    ji.lower = j.lower;
    ji.upper = j.upper;
    ji.velocity = j.velocity;
    if (j.isMimic())
    {
      ji.mimic = robot.joint(j.mimicJoint).name;
      ji.multiplier = j.mimicMultiplier;
      ji.offset = j.mimicOffset;
    }
    r.joints.push_back(ji);
  }
  for (const Link& l : robot.links())
    r.links.push_back(l.name);
  if (ws.hand)
    for (const GraspStyle& s : ws.hand->styles)
      r.styles.push_back(s.id);
  if (ws.object)
  {
    const ObjectModel& o = *ws.object;
    const Mesh world = o.mesh.transformed(o.pose);
    const MassProperties mp = computeMassProperties(world);
    ObjectInfo oi;
    oi.name = o.name;
    oi.triangles = o.mesh.triangleCount();
    oi.area = mp.area;
    oi.volume = mp.volume;
    oi.mass = o.mass;
    oi.closed = mp.closed;
    oi.centerOfMass = mp.centerOfMass;
    const Eigen::AlignedBox3d b = world.bounds();
    oi.boundsMin = b.min();
    oi.boundsMax = b.max();
    oi.pose = o.pose;
    addRests(ws, oi);
    r.object = oi;
  }
  const auto world = makeCollisionWorld(ws);
  const CollisionReport cr = world->checkRobot();
  r.initialPostureCollisionFree = !cr.inCollision;
  r.collisions = cr.pairs;
  return r;
}

std::string toText(const InfoReport& r)
{
  std::ostringstream s;
  s << std::setprecision(6);
  s << "robot: " << r.robotName << " (" << r.robotFile << ")\n";
  if (!r.armFile.empty())
    s << "  composed: the hand above mounted on " << r.mountLink << " of " << r.armFile << "\n";
  if (r.floating)
    s << "  free-floating hand: its palm pose is free (six virtual joints graspbox_float_*)\n";
  if (!r.handFile.empty())
    s << "hand file: " << r.handFile << "\n";
  s << "dof: " << r.dof << " (" << r.independentDof << " independent)\n";
  s << "joints:\n";
  for (const JointInfo& ji : r.joints)
  {
    s << "  " << std::left << std::setw(24) << ji.name << std::setw(11) << ji.type << " ["
      << ji.lower << ", " << ji.upper << "]";
    if (!ji.mimic.empty())
      s << "  mimic " << ji.mimic << " x " << ji.multiplier << " + " << ji.offset;
    s << "\n";
  }
  s << "links (" << r.links.size() << "):";
  for (const auto& l : r.links)
    s << " " << l;
  s << "\n";
  if (!r.styles.empty())
  {
    s << "grasp styles:";
    for (int id : r.styles)
      s << " " << id;
    s << "\n";
  }
  if (r.object)
  {
    const ObjectInfo& o = *r.object;
    s << "object: " << o.name << "\n"
      << "  triangles: " << o.triangles << (o.closed ? " (closed)" : " (not closed)") << "\n"
      << "  area: " << o.area << " m^2\n  volume: " << o.volume << " m^3\n  mass: " << o.mass
      << " kg\n  center of mass: " << o.centerOfMass.transpose()
      << " m\n  bounds: " << o.boundsMin.transpose() << " .. " << o.boundsMax.transpose() << " m\n";
  }
  s << "initial posture: " << (r.initialPostureCollisionFree ? "collision free" : "IN COLLISION");
  for (const auto& [a, b] : r.collisions)
    s << "\n  " << a << " - " << b;
  s << "\n";
  return s.str();
}

} // namespace graspbox
