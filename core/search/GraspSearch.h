#pragma once
// The final grasping posture, paper Sec. III-B and IV: nominal palm poses from GRC/OCP face
// contact with arm IK, then Algorithm 1 (random sampling of the palm offset Δp_p and fingertip
// offsets Δp_i, fingers closed until they touch, the ellipsoid test with margin δ_f, then the final
// test on the wrench hull). Everything random draws from one Random seeded by the request's seed.
#include "closure/ClosureTest.h"
#include "closure/Contact.h"
#include "closure/WrenchSpace.h"
#include "geometry/ObjectConvexPolygon.h"
#include "geometry/ObjectModel.h"
#include "hand/HandDescription.h"
#include "hand/StyleSelection.h"
#include "model/RobotModel.h"
#include "search/PalmCandidates.h"
#include "search/SearchTrace.h"
#include "util/Random.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace graspbox
{

class CollisionModel;

/// Per-stage rejection counts (what the CLI prints when nothing is found).
struct Rejections
{
  int style = 0;     ///< styles rejected by eq. (1) or m_max
  int palmPose = 0;  ///< nominal candidates rejected (containment, IK, collision)
  int ik = 0;        ///< palm samples whose arm IK failed
  int finger = 0;    ///< samples where a finger found no contact (IK or closing)
  int collision = 0; ///< samples where the robot hit itself, the table or the object
  int ellipsoid = 0; ///< samples with n - f < δ_f (they stop there only with Prefilter::Ellipsoid)
  int qhull = 0;     ///< samples rejected by the final test
};

/// Wall-clock milliseconds per stage. ocpMs: the OCPs (split included) and the object's mass
/// properties; robotWorldMs: the robot's and the environment's collision world when it is built
/// for this plan (about 0 when a workspace cache had it); objectWorldMs: the object's collision
/// geometry (its mesh's BVH and the convex pieces of its OCP regions).
struct StageTimes
{
  double ocpMs = 0, robotWorldMs = 0, objectWorldMs = 0, styleMs = 0, palmPoseMs = 0, ikMs = 0,
         fingerMs = 0, collisionMs = 0, ellipsoidMs = 0, finalMs = 0, totalMs = 0;
};

/// One grasp found.
struct Grasp
{
  int styleId = 0;
  int candidate = -1; ///< index into SearchResult::palmCandidates
  int ocp = -1, face = -1, rotation = 0;
  int sample = -1;
  Eigen::Vector3d deltaPalm = Eigen::Vector3d::Zero(); ///< Δp_p, GRC frame, m
  std::vector<Eigen::Vector3d> deltaFingers;           ///< Δp_i per style finger, palm frame, m
  Eigen::Isometry3d palmPose = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d touchPalmPose =
    Eigen::Isometry3d::Identity(); ///< the approach's intermediate goal
  Eigen::VectorXd q;               ///< the final grasping posture (every joint)
  std::vector<Contact> contacts;   ///< on the real surface; normals inward
  ClosureReport closure;           ///< ellipsoid value, force closure, holds, epsilon
  /// mu, k, f_max, alpha, δ_f its tests used (the request's, or its style's hand-file defaults).
  double mu = 0.0, fMax = 0.0, alpha = 0.0, deltaF = 0.0;
  int k = 0;
  /// The contact model its tests used, and gamma (m) for soft fingers.
  ClosureParameters::ContactModel contactModel = ClosureParameters::ContactModel::Point;
  double torsionalFriction = 0.0;
};

struct SearchRequest
{
  std::uint64_t seed = 1;
  std::optional<int> style; ///< force a grasp style (Kapandji id)
  /// Which kept styles are searched (docs/search.md, "Styles in turn"). InTurn: the styles kept
  /// by eq. (1) are searched in the order of their expected modification
  /// (StyleSelection::ranking), each with an equal share of what is left of the sample and time
  /// budgets (a style that ends early, or has no usable palm pose, passes the rest on); what is
  /// left after the last goes back to the styles their share cut short, in the same order; until
  /// `count` grasps are found. Style k draws from its own generator (the seed's for the first),
  /// so the first style's search is the same as alone. Best: the paper's single style, the best
  /// ranked, with the whole budget. A forced `style` is the only one searched either way.
  enum class StyleOrder
  {
    InTurn,
    Best
  } styleOrder = StyleOrder::InTurn;
  int count = 1;                 ///< stop after this many grasps (distinct samples)
  int maxSamples = 400;          ///< palm samples over all candidates
  int samplesPerCandidate = 100; ///< palm samples before moving to the next nominal candidate
  int fingerTries = 5;           ///< Δp_i draws per finger (the inner loop's m)
  double timeBudgetMs =
    10000.0; ///< wall-clock budget (ends the search early: then not deterministic)
  /// Paper: the nominal palm poses of Fig. 5 only (the GRC centred on the OCP). Extended: also
  /// slid, tilted and raised variants of each (PalmCandidate::Variant), tried after the paper's
  /// ones.
  enum class PalmCandidates
  {
    Paper,
    Extended
  } palmCandidates = PalmCandidates::Extended;
  /// How the usable palm candidates are ordered (docs/search.md, "Palm candidates"). WristNorm:
  /// the paper's centred candidates by wrist norm, then the variants by wrist norm. Score: all of
  /// them by PalmCandidate::score (the wrist norm plus a clearance term and, with
  /// approachFromBase, an approach term), lowest first.
  enum class PalmRanking
  {
    WristNorm,
    Score
  } palmRanking = PalmRanking::WristNorm;
  PalmScoring palmScoring;          ///< the score's options
  double tiltAngle = 0.35;          ///< rad (20 degrees): the tilted variants' turn of the approach
  double fingerOffsetRange = 0.005; ///< Δp_i uniform in [-r, r]^3, m
  double minPalmRange = 0.001;      ///< lower bound of the half range of Δp_p per axis, m
  double contactTolerance = 2e-3;   ///< finger closing: contact when within this distance, m
  /// Iteration budgets of the search's IK calls (per attempt, extra random restarts).
  struct IkBudgets
  {
    IkBudget nominal{ 150, 4 };     ///< arm IK of a nominal palm pose (Fig. 5)
    IkBudget palmSample{ 60, 1 };   ///< arm IK of a sampled palm pose (Δp_p), from the nominal q
    IkBudget palmApproach{ 40, 0 }; ///< each step of bringing the palm onto the object
    IkBudget finger{ 60, 0 };       ///< finger IK to the sampled fingertip offset (Δp_i)
  } ik;
  bool useConvexPieces = true; ///< coarse distances on convex hulls of the OCP regions
  /// Enveloping styles also take the palm as a contact (Sec. III-A: in the digito-palmar and full
  /// palmar prehensions the hand touches the object at the palm): after the arm IK of a palm
  /// sample, the palm is moved along the approach d_r until it is within contactTolerance of the
  /// object (arm IK again), and that contact joins the fingertips'.
  bool palmContact = true;
  /// Which cheap test may reject a sample before the final test (docs/search.md). None: only
  /// exact tests reject, cheapest first (the hold LP, then force closure and epsilon); the
  /// ellipsoid test (eq. 3) is still computed and reported. Ellipsoid: the paper's pipeline,
  /// n - f < δ_f rejects, which also loses grasps the final test accepts.
  enum class Prefilter
  {
    None,
    Ellipsoid
  } prefilter = Prefilter::None;
  /// Benchmark baseline: no pre-filter whatever `prefilter` says, and the whole final test
  /// (force closure, epsilon and holds) on every candidate, none skipped after a failure.
  bool finalTestEveryCandidate = false;
  ClosureParameters closure; ///< mu, k, f_max, alpha, δ_f (mass, c and rho are set from the object)
  /// The fields of `closure` the caller set on purpose; the others take the style's (then the
  /// hand's) `closure` defaults from the hand file when it sets them (HandDescription::closureOf).
  struct ClosureGiven
  {
    bool mu = false, fMax = false, k = false, alpha = false, deltaF = false;
  } closureGiven;
  /// The contact model and gamma of every style; unset: each style's from the hand file
  /// (HandDescription::contactModelOf), else closure's.
  std::optional<ClosureParameters::ContactModel> contactModel;
  std::optional<double> torsionalFriction;
  SearchTrace* trace = nullptr; ///< when set, every step is appended
  /// Polled before every palm sample; returning true ends the search (status Timeout).
  std::function<bool()> cancelled;
};

enum class SearchStatus
{
  Found,
  NoStyle,         ///< no style fits any OCP (or the mass is too large)
  NoPalmPose,      ///< no nominal palm pose is reachable
  BudgetExhausted, ///< maxSamples drawn, fewer than `count` grasps
  Timeout
};
const char* statusName(SearchStatus status);

/// What happened to one style the search tried.
struct StyleAttempt
{
  int styleId = 0;
  int ocp = -1;                                   ///< the OCP its palm was placed on (its best fit)
  SearchStatus status = SearchStatus::NoPalmPose; ///< Found, NoPalmPose, BudgetExhausted, Timeout
  int sampleBudget = 0;                           ///< its share of the palm samples
  int samples = 0;                                ///< palm samples drawn
  int firstCandidate = 0;   ///< index of its first candidate in SearchResult::palmCandidates
  int usableCandidates = 0; ///< nominal palm poses left after containment, IK and collision
  int grasps = 0;           ///< grasps it found
  /// Its sampling stopped at the end of its share (not of its candidates): it may go on with
  /// what the styles after it leave, from candidate nextCandidate, sample nextSample.
  bool cutByShare = false;
  bool cancelled = false; ///< SearchRequest::cancelled ended its sampling (and the search)
  int nextCandidate = -1, nextSample = 0;
  std::string reason; ///< one line: what ended it
};

struct SearchResult
{
  SearchStatus status = SearchStatus::NoStyle;
  /// One sentence on what ended a search that found nothing ("" when it found a grasp), as
  /// search/MissReport.h whyNoGrasp composes it from this result: the style selection's verdict,
  /// or per style searched what rejected its palm poses or its samples.
  std::string reason;
  bool found() const
  {
    return !grasps.empty();
  }
  std::vector<ObjectConvexPolygon> ocps; ///< object frame
  StyleSelection selection;
  int styleId = 0; ///< the style of the best grasp; when none, the first style searched
  /// Every style searched, in the order tried.
  std::vector<StyleAttempt> attempts;
  /// Per style searched, in that order: its candidates, usable ones first, smallest wrist norm
  /// first.
  std::vector<PalmCandidate> palmCandidates;
  std::vector<Grasp> grasps; ///< ranked by epsilon, best first
  Rejections rejections;
  int samples = 0;
  bool ellipsoidPrefilter = false; ///< the ellipsoid test rejected samples (Prefilter::Ellipsoid)
  StageTimes timing;
  Eigen::Vector3d centerOfMass = Eigen::Vector3d::Zero(); ///< world
  double rho = 0.0;
};

/// What the search needs of the workspace. The collision model must hold the environment and the
/// robot's allowed pairs (planner/Workspace.h makeCollisionModel). Without an object the search
/// makes a model of its own with the object and its convex pieces added; with one, the object must
/// be `object` at its pose with the convex pieces objectConvexPieces(object, ocps) (the planner
/// facade's makeSearchModel prepares such models, and `ocps` must then be given too). The model is
/// only read: the search queries it through a CollisionWorld of its own.
struct SearchProblem
{
  std::shared_ptr<const RobotModel> robot;
  std::shared_ptr<const HandDescription> hand;
  const ObjectModel* object = nullptr;
  Eigen::VectorXd start; ///< seed posture for the arm IK
  std::shared_ptr<const CollisionModel> collision;
  /// OCPs to use (object frame); empty: computed (objectOcps).
  std::vector<ObjectConvexPolygon> ocps;
};

/// The OCPs of an object, object frame: from its split planes, else by automatic splitting
/// (geometry/ObjectSplitter.h), unless that split leaves fewer approachable faces (faces touching
/// no other OCP) than the whole object's single OCP has (6): then that one OCP.
std::vector<ObjectConvexPolygon> objectOcps(const ObjectModel& object);
/// Faces of `ocps` that touch no other OCP (the ones a palm may approach through).
int approachableFaces(const std::vector<ObjectConvexPolygon>& ocps);

/// The search's convex model of the object (object frame): the convex hull of each OCP region's
/// surface, in OCP order; a region whose hull cannot be built (flat) is left out, with a log line.
std::vector<Mesh> objectConvexPieces(
  const ObjectModel& object, const std::vector<ObjectConvexPolygon>& ocps);

/// `robotModel` (the robot and the environment) with the object added as the search queries it:
/// its exact mesh and, with useConvexPieces, its convex pieces objectConvexPieces(object, ocps),
/// at object.pose. A copy that shares robotModel's built geometry.
std::shared_ptr<CollisionModel> searchCollisionModel(const CollisionModel& robotModel,
  const ObjectModel& object, const std::vector<ObjectConvexPolygon>& ocps, bool useConvexPieces);

/// Throws InvalidArgument for a missing robot, hand, object or world, or bad request values.
SearchResult searchGrasp(const SearchProblem& problem, const SearchRequest& request);

} // namespace graspbox
