#include "search/FingerPlacer.h"

#include "collision/CollisionWorld.h"
#include "hand/FingerCloser.h"
#include "model/Kinematics.h"
#include "search/PalmIk.h"

#include <Eigen/SVD>

#include <algorithm>
#include <optional>

namespace graspbox
{

namespace
{

/// The projector onto the directions in which the finger's variables move its tip at `poses`,
/// when they span fewer than three (a finger of one or two independent joints reaches a curve or
/// a surface only); nullopt when they span all three.
std::optional<Eigen::Matrix3d> tipSubspace(const RobotModel& robot,
  const std::vector<Eigen::Isometry3d>& poses, int tip, const std::vector<int>& variables)
{
  const Eigen::MatrixXd full = linkJacobian(robot, poses, tip);
  Eigen::MatrixXd J(3, static_cast<Eigen::Index>(variables.size()));
  for (std::size_t k = 0; k < variables.size(); ++k)
    J.col(static_cast<Eigen::Index>(k)) = full.block<3, 1>(0, variables[k]);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullU);
  const Eigen::VectorXd& sv = svd.singularValues();
  const double largest = sv.size() > 0 ? sv[0] : 0.0;
  int rank = 0;
  for (Eigen::Index i = 0; i < sv.size(); ++i)
    if (sv[i] > 1e-9 * std::max(largest, 1e-12))
      ++rank;
  if (rank >= 3)
    return std::nullopt;
  const Eigen::MatrixXd U = svd.matrixU().leftCols(rank);
  return Eigen::Matrix3d(U * U.transpose());
}

} // namespace

FingerPlacer::FingerPlacer(const RobotModel& robot, const HandDescription& hand,
  const GraspStyle& style, CollisionWorld& world, const SearchRequest& request,
  Eigen::VectorXd openPosture)
  : robot_(robot)
  , style_(style)
  , world_(world)
  , request_(request)
  , openPosture_(std::move(openPosture))
  , palmLink_(hand.palmLinkIndex)
{
  for (const StyleFinger& sf : style.fingers)
  {
    const FingerDescription& fd = hand.fingers[sf.fingerIndex];
    Finger f;
    f.variables = independentOf(robot, fd.variables);
    for (int j : fd.jointIndices)
    {
      const int l = robot.joint(j).childLink;
      if (std::find(sf.contactLinkIndices.begin(), sf.contactLinkIndices.end(), l) ==
        sf.contactLinkIndices.end())
        f.otherLinks.push_back(l);
    }
    fingers_.push_back(std::move(f));
  }
}

FingerPlacement FingerPlacer::place(
  const Eigen::VectorXd& q, Random& rng, SearchTracer& tracer, EventSite site)
{
  FingerPlacement out;
  out.q = q;
  const Eigen::Matrix3d palmAxes = forwardKinematics(robot_, q)[palmLink_].linear();
  for (int fi = 0; fi < static_cast<int>(style_.fingers.size()); ++fi)
    if (!placeOne(fi, palmAxes, out, rng, tracer, site))
      return out;
  out.ok = true;
  return out;
}

bool FingerPlacer::placeOne(int fi, const Eigen::Matrix3d& palmAxes, FingerPlacement& out,
  Random& rng, SearchTracer& tracer, EventSite site)
{
  const StyleFinger& sf = style_.fingers[fi];
  const Finger& finger = fingers_[fi];
  site.finger = fi;
  const int tip = sf.contactLinkIndices.front();
  const std::vector<Eigen::Isometry3d> poses = forwardKinematics(robot_, out.q);
  const Eigen::Vector3d nominalTip = poses[tip].translation();
  // Δp_i of a finger that cannot move its tip in three directions is drawn within those it can
  // (the draw projected onto them), so that its IK has a target it can reach.
  const std::optional<Eigen::Matrix3d> reachable =
    tipSubspace(robot_, poses, tip, finger.variables);
  for (int t = 0; t < request_.fingerTries; ++t)
  {
    Eigen::Vector3d dpi = rng.uniformInBox(Eigen::Vector3d::Constant(request_.fingerOffsetRange));
    if (reachable)
      dpi = palmAxes.transpose() * (*reachable * (palmAxes * dpi));
    IkRequest req;
    req.tipLink = tip;
    req.target.translation() = nominalTip + palmAxes * dpi;
    req.variables = finger.variables;
    req.positionOnly = true;
    req.maxIterations = request_.ik.finger.maxIterations;
    req.restarts = request_.ik.finger.restarts;
    req.positionTolerance = 2e-3;
    const IkResult ik = solveIk(robot_, out.q, req, rng);
    if (!ik.success)
    {
      tracer.emit(SearchStage::Finger, false, "finger IK failed", site)
        .delta(dpi)
        .contacts(out.contacts);
      continue;
    }
    CloseRequest close;
    close.closingVariable = sf.closingVariable;
    close.closingSign = sf.closingSign;
    close.contactLinks = sf.contactLinkIndices;
    close.contactTolerance = request_.contactTolerance;
    close.useConvexPieces =
      request_.useConvexPieces && world_.collisionModel().objectPieceCount() > 0;
    close.openPosture = openPosture_;
    close.fingerVariables = finger.variables;
    close.fingerLinks = finger.otherLinks;
    const CloseResult cr = closeFinger(robot_, world_, ik.q, close);
    // Only the contact links are taken as contacts: the finger's other links must stay clear of
    // the object, else the next Δp_i is tried.
    const std::string hit = cr.contact ? linkHittingObject(finger) : std::string();
    if (!cr.contact || !hit.empty())
    {
      tracer
        .emit(SearchStage::Finger, false, cr.contact ? hit + " hits the object" : cr.reason, site)
        .delta(dpi)
        .posture(cr.q)
        .contacts(out.contacts);
      continue;
    }
    out.q = cr.q;
    Contact c;
    c.position = cr.distance.pointOnObject;
    c.normal = -cr.distance.objectNormal;
    c.link = cr.link;
    out.contacts.push_back(c);
    out.deltaFingers.push_back(dpi);
    tracer.emit(SearchStage::Finger, true, "contact on " + robot_.link(cr.link).name, site)
      .delta(dpi)
      .posture(out.q)
      .contacts(out.contacts)
      .value(cr.distance.distance);
    return true;
  }
  return false;
}

std::string FingerPlacer::linkHittingObject(const Finger& finger) const
{
  for (int l : finger.otherLinks)
    if (world_.linkCollidesObject(l))
      return robot_.link(l).name;
  return "";
}

} // namespace graspbox
