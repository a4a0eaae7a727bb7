#pragma once
// Nominal palm poses, paper Sec. III-B and Fig. 5: the GRC's approach face put on each face of the
// selected OCP in four rotations, kept when the GRC can contain the OCP and the arm IK reaches the
// palm pose, and ranked by the wrist norm as the paper chooses among them.
#include "geometry/ObjectConvexPolygon.h"
#include "geometry/ObjectModel.h"
#include "hand/HandDescription.h"
#include "model/RobotModel.h"
#include "search/PalmIk.h"
#include "util/Random.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <utility>
#include <vector>

namespace graspbox
{

class CollisionWorld;

/// A nominal palm pose (Fig. 5): the GRC's approach face put on OCP face `face`, centre on centre,
/// in one of four rotations about the approach axis.
struct PalmCandidate
{
  int styleId = 0; ///< the style whose GRC is placed
  int ocp = -1;
  int face = -1;    ///< 0..5: +x, -x, +y, -y, +z, -z of the OCP
  int rotation = 0; ///< 0..3: quarter turns about the approach axis
  /// Centred: the paper's placement, centre on centre. Slid: the GRC moved up along the face by
  /// half its room over the OCP (at most a quarter of the OCP's extent), so that the hand stays
  /// clear of what the object stands on.
  /// Tilted: the approach turned by SearchRequest::tiltAngle about the face's most horizontal axis,
  /// towards coming from above (docs/search.md, "Palm candidates").
  /// Raised: an approach from above with the GRC backed off along d_r until its far face is level
  /// with the OCP's, so that a GRC deeper than the object stays out of what the object stands on.
  enum class Variant
  {
    Centred,
    Slid,
    Tilted,
    Raised
  } variant = Variant::Centred;
  bool contains = false; ///< the GRC slid along d_r can contain the OCP
  Eigen::Isometry3d grcPose = Eigen::Isometry3d::Identity();  ///< world, GRC centred on the OCP
  Eigen::Isometry3d palmPose = Eigen::Isometry3d::Identity(); ///< world palm pose at grcPose
  /// The intermediate goal of the approach (Sec. V): the GRC's approach face touching the OCP face.
  Eigen::Isometry3d touchPalmPose = Eigen::Isometry3d::Identity();
  bool ikSolved = false;
  Eigen::VectorXd q;      ///< arm IK solution at palmPose (hand in the reference posture)
  double wristNorm = 0.0; ///< || wrist joints || of q: the paper's choice among candidates
  /// Height of the hand's lowest link frame above the object's lowest point at q (the support's
  /// height for an object at rest on it), m; and the candidate's score (scorePalmCandidates).
  double clearance = 0.0;
  double score = 0.0;
  std::string reason; ///< why rejected, "" when usable
  /// The cause of a rejection, by kind (reason says it in words).
  enum class Rejection
  {
    None,
    TouchingFace, ///< the OCP face touches another OCP (no approach through it)
    Containment,  ///< the GRC cannot contain the OCP in this rotation
    ArmIk,        ///< the arm IK has no solution for the nominal palm pose
    Collision     ///< the robot at the nominal pose hits the environment or itself
  } rejection = Rejection::None;
  double ikError = 0.0; ///< ArmIk: the IK's closest position residual, m
  /// Containment: the GRC edge that falls shortest of the OCP extent it must exceed (the largest
  /// extent minus edge over the GRC's checked axes), and that extent, m.
  double grcEdge = 0.0, ocpExtent = 0.0;
  std::pair<std::string, std::string> collisionPair; ///< Collision: the first pair found
};

/// Extent of an oriented box (axes R as columns, edges e) along the unit direction u.
double extentAlong(const Eigen::Matrix3d& R, const Eigen::Vector3d& e, const Eigen::Vector3d& u);

/// The nominal palm candidates of `style` on `ocp` (all 6 faces x 4 rotations, with the reason
/// for each rejection), IK solved for those that contain the OCP. Object frame OCP, world poses.
std::vector<PalmCandidate> nominalPalmCandidates(const RobotModel& robot,
  const HandDescription& hand, const GraspStyle& style, const ObjectModel& object,
  const ObjectConvexPolygon& ocp, int ocpIndex, const Eigen::VectorXd& seed, Random& rng,
  const IkBudget& budget = { 150, 4 });

/// Beyond the paper's placement: for every centred candidate that can contain the OCP, a slid
/// variant (when the GRC has more than 2 mm of room along the face's most vertical axis) and a
/// tilted one (by `tilt` rad, when the approach is not vertical), each checked for containment
/// and solved by arm IK like the centred ones. World poses.
std::vector<PalmCandidate> palmCandidateVariants(const RobotModel& robot,
  const HandDescription& hand, const GraspStyle& style, const ObjectModel& object,
  const ObjectConvexPolygon& ocp, const std::vector<PalmCandidate>& centred,
  const Eigen::VectorXd& seed, Random& rng, const IkBudget& budget, double tilt);

/// The terms of a palm candidate's score (docs/search.md, "Palm candidates"):
///   score = wrist norm (rad, the paper's criterion)
///         + 2 max(0, 1 - clearance / clearanceMargin)     (the hand near or below the support)
///         + (approachFromBase ? 1 - a_h . u_h : 0)           (the palm on the object's far side)
/// where a_h is the horizontal part of the approach direction d_r (unit; zero for a vertical
/// approach) and u_h the horizontal unit vector from the arm's base (its base link at the neutral
/// posture) to the centre of the object's bounds (no term without an arm).
struct PalmScoring
{
  double clearanceMargin = 0.05; ///< m
  bool approachFromBase = false;
};

/// Sets clearance and score of every candidate whose arm IK was solved (FK at its q).
void scorePalmCandidates(const RobotModel& robot, const HandDescription& hand,
  const GraspStyle& style, const ObjectModel& object, std::vector<PalmCandidate>& candidates,
  const PalmScoring& scoring);

/// Rejects the reachable candidates whose robot posture hits the environment or itself (the object
/// is not checked: the GRC is meant to enclose it), then orders the usable ones first: the paper's
/// centred candidates by wrist norm, then the variants by wrist norm (stable), or, `byScore`, all
/// of them by score (stable). Returns the number of usable candidates.
/// Variants are also rejected when the link `palmLink` (>= 0) touches the object (`world` holds
/// it), and so are the centred candidates with `palmCheckOnCentred`.
int rankPalmCandidates(CollisionWorld& world, std::vector<PalmCandidate>& candidates,
  int palmLink = -1, bool byScore = false, bool palmCheckOnCentred = false);

} // namespace graspbox
