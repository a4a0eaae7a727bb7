#pragma once
// The approach path of the paper, Sec. V: from the initial posture to the intermediate goal (the
// GRC's approach face touching the OCP face, fingers fully open), then the palm translated along
// the approach to the final palm pose, then the fingers closed to the final grasping posture.
// Segment 1 is a straight joint-space line when it is collision free, else a sampling planner (PRM,
// as in the paper's Fig. 12; LazyPRM or RRTConnect on request) on OMPL, which stays private to
// path/*.cpp. Request in, result out; expected failures (start in collision, goal unreachable,
// timeout) are status values with a reason. Method, conventions and formats: docs/path.md.
#include "geometry/ObjectModel.h"
#include "hand/HandDescription.h"
#include "model/RobotModel.h"
#include "path/TimeParameterization.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace graspbox
{

class CollisionModel;

struct PathRequest
{
  enum class Planner
  {
    PRM,
    LazyPRM,
    RRTConnect
  };
  Planner planner = Planner::PRM;
  /// Wall-clock limit of the segment-1 planner (s, > 0). A search that reaches it ends with
  /// PathStatus::Timeout (and is then not reproducible).
  double timeLimit = 2.0;
  /// Seeds OMPL's global RNG (ompl::RNG::setSeed) and the restarts of the arm IK.
  std::uint64_t seed = 1;
  /// Motion resolution (rad, or m for prismatic joints): consecutive checked states of a motion
  /// differ by at most this in the Euclidean norm over the planned joints, hence in every joint.
  double resolution = 0.02;
  /// Segment 2: palm waypoints every this many metres along the approach line (> 0).
  double translationStep = 0.002;
  /// When the hand in the open posture cannot pass the translation (e.g. an open thumb that reaches
  /// into the object at the final palm pose), retry with the hand pre-shaped: open + λ (final -
  /// open), λ = 0.1, 0.2 ... 0.9, the first that passes. false: InvalidGoal instead.
  bool preshapeFallback = true;
  /// Try the straight joint-space line of segment 1 before planning.
  bool straightLineFirst = true;
  /// Shorten the planner's path (OMPL PathSimplifier), within simplifyTimeLimit (s).
  bool simplify = true;
  double simplifyTimeLimit = 1.0;
  /// Densify the trajectory so that consecutive points differ by at most `resolution` per joint;
  /// false: the trajectory holds the segments' waypoints only.
  bool interpolate = true;
  /// PRM: grow the roadmap in the calling thread by milestone counts (reproducible for a seed), not
  /// with OMPL's PRM::solve (a second thread looks for the solution while the roadmap grows for
  /// wall-clock slices, so the roadmap and path depend on timing). LazyPRM and RRTConnect are
  /// single threaded in OMPL 1.5 and reproducible either way.
  bool deterministic = true;
  /// Deterministic PRM/LazyPRM: give up (Failed) once the roadmap has this many vertices.
  int maxRoadmapVertices = 20000;
  /// Neighbours each new PRM milestone tries to connect to (OMPL's default is 10).
  int prmNeighbours = 10;
  /// RRTConnect step (rad, Euclidean over the planned joints); 0: OMPL's default (0.2 x extent).
  double rrtRange = 0.0;
  TimingOptions timing;
  /// Polled while the segment-1 planner runs (from the calling thread); returning true stops it:
  /// PathStatus::Timeout with the reason "cancelled".
  std::function<bool()> cancelled;
};

/// Name of a planner as used in JSON and on the command line: "PRM", "LazyPRM", "RRTConnect".
const char* plannerName(PathRequest::Planner planner);
/// Case-insensitive inverse of plannerName ("prm", "lazyprm", "rrtconnect"). Throws
/// InvalidArgument for another name.
PathRequest::Planner parsePlanner(const std::string& name);

/// What the planner needs. The collision model must hold the environment (table), the object at
/// its pose and the robot's allowed self-collision pairs (planner/Workspace.h makeCollisionModel
/// does); it is only read, through a CollisionWorld of the planner's own.
struct PathProblem
{
  std::shared_ptr<const RobotModel> robot;
  std::shared_ptr<const HandDescription> hand; ///< resolved against robot
  std::shared_ptr<const CollisionModel> collision;
  Eigen::VectorXd start;        ///< initial posture (every joint; mimic joints are re-derived)
  Eigen::VectorXd finalPosture; ///< final grasping posture (Grasp::q)
  /// Intermediate goal of the palm (Grasp::touchPalmPose), world frame.
  Eigen::Isometry3d touchPalmPose = Eigen::Isometry3d::Identity();
  /// Optional check: the final palm pose (Grasp::palmPose). The translation always ends at the
  /// palm pose of finalPosture (forward kinematics); when given, the two must agree within 1 mm and
  /// 0.01 rad, else InvalidArgument.
  std::optional<Eigen::Isometry3d> finalPalmPose;
  /// Optional: the object the world holds (at object->pose). Its bounding sphere lets the checks
  /// skip the exact-mesh test of links far from it (same verdicts, faster).
  const ObjectModel* object = nullptr;
  /// The hand opened for the grasp's style (HandDescription::openPostureOf), joint name -> value;
  /// empty: the hand's open_posture.
  std::map<std::string, double> openPosture;
  /// Links allowed to touch the object while the fingers close (Grasp::contacts[i].link). Empty:
  /// the default contact links of every finger of the hand description.
  std::vector<int> contactLinks;
};

/// One segment of the path: "approach" (start to intermediate goal), "translate" (palm along the
/// approach), "close" (fingers). Waypoints are full joint vectors, mimic joints derived; the
/// straight line between consecutive waypoints was checked at the request's resolution.
struct PathSegment
{
  std::string name;
  std::vector<Eigen::VectorXd> waypoints;
};

/// A roadmap (PRM, LazyPRM) or search trees (RRTConnect) of segment 1, for display.
struct Roadmap
{
  std::vector<Eigen::VectorXd> vertices;      ///< full joint vectors, mimic derived
  std::vector<Eigen::Vector3d> palmPositions; ///< world palm origin of each vertex
  std::vector<std::pair<int, int>> edges;     ///< vertex indices, each undirected edge once (a < b)
};

enum class PathStatus
{
  Found,
  InvalidStart, ///< start in collision or outside the joint limits
  InvalidGoal,  ///< intermediate goal unreachable or in collision; translation or closing blocked
  Timeout,      ///< segment-1 planner reached the time limit without a path
  Failed        ///< planner gave up otherwise (e.g. roadmap size bound)
};
const char* pathStatusName(PathStatus status);

/// One step of the planner's progress, with the time since planApproach began.
struct PathEvent
{
  double timeMs = 0.0;
  std::string segment; ///< "approach", "translate", "close" or "" for the whole problem
  std::string kind;    ///< e.g. "start", "straight_line", "blocked", "planner", "simplify", "ompl"
  std::string message;
};

struct PathStats
{
  int roadmapVertices = 0;
  int roadmapEdges = 0;
  long collisionChecks = 0;  ///< robot states checked, over all segments
  bool straightLine = false; ///< segment 1 is the straight line (no planner needed)
  double goalMs = 0.0;       ///< intermediate goal and segment 2 (IK sweep, checks)
  double closeMs = 0.0;      ///< segment 3 checks
  double planningMs = 0.0;   ///< segment 1: straight-line check and planner
  double simplifyMs = 0.0;
  double timingMs = 0.0; ///< interpolation and time parameterisation
  double totalMs = 0.0;
};

struct PathResult
{
  PathStatus status = PathStatus::Failed;
  std::string reason; ///< "" when found
  bool found() const
  {
    return status == PathStatus::Found;
  }
  std::string planner; ///< planner used for segment 1 ("straight" when none was needed)
  Eigen::VectorXd intermediateGoal;  ///< arm at touchPalmPose, fingers open ("" when not reached)
  std::vector<PathSegment> segments; ///< approach, translate, close (those computed)
  std::vector<TrajectoryPoint> trajectory; ///< the three segments, timed (empty unless found)
  Roadmap roadmap;
  PathStats stats;
  std::vector<PathEvent> trace;
};

/// Plans the approach path of Sec. V (see the header comment and docs/path.md):
/// - intermediate goal: finalPosture with the hand open (PathProblem::openPosture, the style's;
///   else the hand file's open_posture) and the arm joints from the translation sweep (arm IK of
///   the palm at touchPalmPose);
/// - "translate": palm poses every translationStep on the line from touchPalmPose to the final palm
///   pose, orientation interpolated (constant when the two agree, as they do for a grasp), solved
///   by arm IK from the final end backwards, each seeded by its neighbour; every waypoint and the
///   motion between neighbours collision free with the whole robot kept off the object;
/// - "close": the hand joints linearly from open to finalPosture, arm fixed; contactLinks may touch
///   the object, every other link may not;
/// - "approach": start to intermediate goal: the straight line when free, else the planner, in the
///   space of the arm's and hand's independent joints (mimic joints derived).
/// Joints that are neither arm nor hand joints stay at the start's values (finalPosture must
/// agree). Throws InvalidArgument for a missing robot, hand or world, wrong vector sizes,
/// non-finite values or bad request values; planning outcomes are statuses. Thread safe, and
/// serialised: OMPL seeds its samplers from one process-wide generator, so calls from several
/// threads run one at a time, each giving its seed's path.
PathResult planApproach(const PathProblem& problem, const PathRequest& request);

/// Joint vectors from `a` to `b` (both included) on the straight line, with consecutive ones at
/// most `step` apart in every entry (the fewest equal steps that do). a when a == b.
std::vector<Eigen::VectorXd> interpolateJoints(
  const Eigen::VectorXd& a, const Eigen::VectorXd& b, double step);

} // namespace graspbox
