#include "planner/StyleTrial.h"

#include "collision/CollisionWorld.h"
#include "geometry/Mesh.h"
#include "hand/FingerCloser.h"
#include "model/Kinematics.h"
#include "search/StyleSearch.h"
#include "util/Error.h"

#include <algorithm>

namespace graspbox
{

namespace
{
/// The style's finger `sf` closed from `q` on the world's object; the trial's line for it, and the
/// contact (appended) when a contact link touches.
StyleTrial::Finger closeOne(const RobotModel& robot, CollisionWorld& world, const StyleFinger& sf,
  const SearchRequest& request, Eigen::VectorXd& q, std::vector<Contact>& contacts)
{
  StyleTrial::Finger f;
  f.finger = sf.finger;
  CloseRequest close;
  close.closingVariable = sf.closingVariable;
  close.closingSign = sf.closingSign;
  close.contactLinks = sf.contactLinkIndices;
  close.contactTolerance = request.contactTolerance;
  close.useConvexPieces = false;
  const CloseResult cr = closeFinger(robot, world, q, close);
  f.touched = cr.contact;
  f.reason = cr.reason;
  if (!cr.contact)
    return f;
  q = cr.q;
  f.link = robot.link(cr.link).name;
  Contact c;
  c.position = cr.distance.pointOnObject;
  c.normal = -cr.distance.objectNormal;
  c.link = cr.link;
  contacts.push_back(c);
  return f;
}
} // namespace

StyleTrial tryStyleOnBox(const std::shared_ptr<const RobotModel>& robot,
  const HandDescription& hand, int styleId, const Eigen::VectorXd& q, std::optional<double> mass,
  const SearchRequest& request)
{
  const GraspStyle* style = hand.style(styleId);
  if (!style)
    throw InvalidArgument("the hand has no grasp style " + std::to_string(styleId));
  if (!robot || q.size() != robot->dof())
    throw InvalidArgument("trying a style: the posture has the wrong number of joints");
  StyleTrial t;
  t.styleId = styleId;
  t.q = applyPosture(*robot, q, style->referencePosture);
  t.boxPose = linkPose(*robot, t.q, hand.palmLinkIndex) * style->grc.pose();
  t.boxEdges = style->grc.edges;
  t.mass = mass.value_or(style->m_max);
  auto box = std::make_shared<CollisionModel>(robot);
  box->setObject(makeBox(t.boxEdges), {}, t.boxPose);
  CollisionWorld world(std::move(box));
  for (const StyleFinger& sf : style->fingers)
    t.fingers.push_back(closeOne(*robot, world, sf, request, t.q, t.contacts));
  ClosureParameters params = styleClosureParameters(hand, *style, request);
  params.mass = t.mass;
  params.centerOfMass = t.boxPose.translation();
  // rho as the search takes it: the farthest point of the object from its centre of mass.
  params.rho = 0.5 * t.boxEdges.norm();
  t.closure = evaluateClosure(t.contacts, params);
  return t;
}

} // namespace graspbox
