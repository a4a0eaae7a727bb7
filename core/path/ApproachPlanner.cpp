#include "path/ApproachPlanner.h"

#include "collision/CollisionWorld.h"
#include "collision/SphereBroadPhase.h"
#include "model/InverseKinematics.h"
#include "model/Kinematics.h"
#include "util/Error.h"
#include "util/EventTrace.h"
#include "util/Log.h"
#include "util/Random.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>
#include <mutex>
#include <set>
#include <sstream>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace graspbox
{

namespace
{

using Clock = TraceClock;

std::string fmt(double v, int digits = 3)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string pairsText(const CollisionReport& report)
{
  std::string out;
  for (const auto& [a, b] : report.pairs)
    out += (out.empty() ? "(" : ", (") + a + ", " + b + ")";
  return out;
}

// ---- OMPL's log, forwarded to util/Log.h (and, during a plan, to its trace) ----

// The trace of the path being planned on this thread (planApproach sets it for its run).
thread_local EventTrace<PathEvent>* tlTrace = nullptr;

class OmplLogForwarder : public ompl::msg::OutputHandler
{
public:
  void log(const std::string& text, ompl::msg::LogLevel level, const char*, int) override
  {
    // planApproach reseeds OMPL's global seed generator on purpose before every plan, so that a
    // seed gives the same samples whatever ran before; OMPL reports that as an error.
    const bool reseed = text.find("Random number generation already started") != std::string::npos;
    log::Level out = log::Level::Debug;
    if (!reseed)
    {
      if (level == ompl::msg::LOG_INFO)
        out = log::Level::Info;
      else if (level == ompl::msg::LOG_WARN)
        out = log::Level::Warn;
      else if (level == ompl::msg::LOG_ERROR)
        out = log::Level::Error;
    }
    log::write(out, "ompl: " + text);
    if (tlTrace && !reseed && level >= ompl::msg::LOG_INFO)
      tlTrace->add({ 0.0, "approach", "ompl", text });
  }
};

void installOmplLog()
{
  static OmplLogForwarder handler;
  static std::once_flag once;
  std::call_once(once,
    []
    {
      ompl::msg::useOutputHandler(&handler);
      ompl::msg::setLogLevel(ompl::msg::LOG_INFO);
    });
}

// ---- the robot seen by the planner ----

// The robot seen by the planner: joint vectors of the planned variables, and the collision check
// (collision/SphereBroadPhase: CollisionWorld::checkRobot's verdict with far pairs skipped).
struct Context
{
  const RobotModel& robot;
  CollisionWorld& world;
  std::vector<int> planned; // q indices of the planned (independent arm and hand variables)
  Eigen::VectorXd base;     // values of the variables that are not planned (the start's)
  SphereBroadPhase broadPhase;

  Context(
    const RobotModel& r, CollisionWorld& w, const Eigen::VectorXd& start, const ObjectModel* object)
    : robot(r)
    , world(w)
    , base(start)
    , broadPhase(r, w, object)
  {
  }

  Eigen::VectorXd toFull(const double* x) const
  {
    Eigen::VectorXd q = base;
    for (std::size_t i = 0; i < planned.size(); ++i)
      q[planned[i]] = x[i];
    robot.applyMimic(q);
    return q;
  }
  void toState(const Eigen::VectorXd& q, ob::State* s) const
  {
    auto* x = s->as<ob::RealVectorStateSpace::StateType>()->values;
    for (std::size_t i = 0; i < planned.size(); ++i)
      x[i] = q[planned[i]];
  }
  bool collides(const Eigen::VectorXd& q, const std::vector<int>& excluded = {})
  {
    return broadPhase.collides(q, excluded);
  }
  CollisionReport report(const Eigen::VectorXd& q, const std::vector<int>& excluded = {})
  {
    return broadPhase.report(q, excluded);
  }
  long checks() const
  {
    return broadPhase.checks();
  }
};

class RobotValidityChecker : public ob::StateValidityChecker
{
public:
  RobotValidityChecker(const ob::SpaceInformationPtr& si, Context* ctx)
    : ob::StateValidityChecker(si)
    , ctx_(ctx)
  {
  }
  bool isValid(const ob::State* s) const override
  {
    return !ctx_->collides(ctx_->toFull(s->as<ob::RealVectorStateSpace::StateType>()->values));
  }

private:
  Context* ctx_;
};

// Checks a motion at states no more than `resolution` apart in every planned joint (the L-infinity
// norm, the quantity docs/path.md promises), the end state first, then the interior by bisection
// (as OMPL's DiscreteMotionValidator does, so that a blocked motion is usually rejected early).
class JointStepMotionValidator : public ob::MotionValidator
{
public:
  JointStepMotionValidator(const ob::SpaceInformationPtr& si, double resolution, std::size_t dim)
    : ob::MotionValidator(si)
    , resolution_(resolution)
    , dim_(dim)
  {
  }
  int steps(const ob::State* a, const ob::State* b) const
  {
    const auto* x = a->as<ob::RealVectorStateSpace::StateType>()->values;
    const auto* y = b->as<ob::RealVectorStateSpace::StateType>()->values;
    double m = 0.0;
    for (std::size_t i = 0; i < dim_; ++i)
      m = std::max(m, std::abs(x[i] - y[i]));
    return std::max(1, static_cast<int>(std::ceil(m / resolution_ - 1e-12)));
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override
  {
    if (!si_->isValid(s2))
    {
      ++invalid_;
      return false;
    }
    const int n = steps(s1, s2);
    bool ok = true;
    if (n > 1)
    {
      ob::State* work = si_->allocState();
      std::deque<std::pair<int, int>> q{ { 1, n - 1 } };
      while (!q.empty() && ok)
      {
        const auto [lo, hi] = q.front();
        q.pop_front();
        if (lo > hi)
          continue;
        const int mid = (lo + hi) / 2;
        si_->getStateSpace()->interpolate(s1, s2, static_cast<double>(mid) / n, work);
        if (!si_->isValid(work))
          ok = false;
        q.emplace_back(lo, mid - 1);
        q.emplace_back(mid + 1, hi);
      }
      si_->freeState(work);
    }
    (ok ? valid_ : invalid_)++;
    return ok;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2,
    std::pair<ob::State*, double>& lastValid) const override
  {
    const int n = steps(s1, s2);
    ob::State* work = si_->allocState();
    for (int k = 1; k <= n; ++k)
    {
      si_->getStateSpace()->interpolate(s1, s2, static_cast<double>(k) / n, work);
      if (!si_->isValid(work))
      {
        lastValid.second = static_cast<double>(k - 1) / n;
        if (lastValid.first)
          si_->getStateSpace()->interpolate(s1, s2, lastValid.second, lastValid.first);
        si_->freeState(work);
        ++invalid_;
        return false;
      }
    }
    si_->freeState(work);
    ++valid_;
    return true;
  }

private:
  double resolution_;
  std::size_t dim_;
};

// OMPL 1.5's PRM::solve grows the roadmap in wall-clock slices while a second thread looks for a
// start-goal connection, so its roadmap depends on timing. This variant runs the same steps (grow
// twice, expand once, as PRM::constructRoadmap does) in slices counted in milestones, checking the
// connection after every milestone, all in the calling thread: reproducible for a seed.
class CountedPrm : public og::PRM
{
public:
  CountedPrm(const ob::SpaceInformationPtr& si, unsigned long maxMilestones)
    : og::PRM(si)
    , maxMilestones_(maxMilestones)
  {
  }
  bool reachedBound() const
  {
    return reachedBound_;
  }

  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override
  {
    checkValidity();
    if (!dynamic_cast<ob::GoalSampleableRegion*>(pdef_->getGoal().get()))
      return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
    while (const ob::State* st = pis_.nextStart())
      startM_.push_back(addMilestone(si_->cloneState(st)));
    if (startM_.empty())
      return ob::PlannerStatus::INVALID_START;
    if (goalM_.empty())
      if (const ob::State* st = pis_.nextGoal(ptc))
        goalM_.push_back(addMilestone(si_->cloneState(st)));
    if (goalM_.empty())
      return ob::PlannerStatus::INVALID_GOAL;
    if (!sampler_)
      sampler_ = si_->allocValidStateSampler();
    if (!simpleSampler_)
      simpleSampler_ = si_->allocStateSampler();

    auto connected = [this] { return sameComponent(startM_.front(), goalM_.front()); };
    ob::State* work = si_->allocState();
    std::vector<ob::State*> bounce(kBounceSteps);
    si_->allocStates(bounce);
    bool grow = true;
    while (!ptc() && !connected())
    {
      if (milestoneCount() >= maxMilestones_)
      {
        reachedBound_ = true;
        break;
      }
      const unsigned long target =
        std::min(maxMilestones_, milestoneCount() + (grow ? 2 * kSlice : kSlice));
      const ob::PlannerTerminationCondition slice(
        [&] { return ptc() || milestoneCount() >= target || connected(); });
      if (grow)
        growRoadmap(slice, work);
      else
        expandRoadmap(slice, bounce);
      grow = !grow;
    }
    si_->freeStates(bounce);
    si_->freeState(work);
    if (!connected())
      return reachedBound_ ? ob::PlannerStatus::ABORT : ob::PlannerStatus::TIMEOUT;
    pdef_->addSolutionPath(
      constructSolution(startM_.front(), goalM_.front()), false, 0.0, getName());
    return ob::PlannerStatus::EXACT_SOLUTION;
  }

private:
  static constexpr unsigned long kSlice = 10;     // milestones per expansion slice (growth: 2x)
  static constexpr unsigned int kBounceSteps = 5; // as OMPL's PRM (MAX_RANDOM_BOUNCE_STEPS)
  unsigned long maxMilestones_;
  bool reachedBound_ = false;
};

void checkRequest(const PathRequest& r)
{
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(r.timeLimit))
    throw InvalidArgument("path: timeLimit must be > 0 s");
  if (!positive(r.resolution))
    throw InvalidArgument("path: resolution must be > 0 rad");
  if (!positive(r.translationStep))
    throw InvalidArgument("path: translationStep must be > 0 m");
  if (r.simplify && !positive(r.simplifyTimeLimit))
    throw InvalidArgument("path: simplifyTimeLimit must be > 0 s");
  if (r.maxRoadmapVertices < 2)
    throw InvalidArgument("path: maxRoadmapVertices must be >= 2");
  if (r.prmNeighbours < 1)
    throw InvalidArgument("path: prmNeighbours must be >= 1");
  if (!(r.rrtRange >= 0.0) || !std::isfinite(r.rrtRange))
    throw InvalidArgument("path: rrtRange must be >= 0");
  velocityLimits(RobotModel(), r.timing); // validates the timing options
}

// The first state of the straight motion a -> b (a excluded) that is in collision, at the
// resolution; nullopt when free.
std::optional<std::pair<double, CollisionReport>> firstCollision(Context& ctx,
  const Eigen::VectorXd& a, const Eigen::VectorXd& b, double resolution,
  const std::vector<int>& excluded = {})
{
  const auto states = interpolateJoints(a, b, resolution);
  for (std::size_t k = 1; k < states.size(); ++k)
    if (ctx.collides(states[k], excluded))
      return std::make_pair(
        static_cast<double>(k) / (states.size() - 1), ctx.report(states[k], excluded));
  return std::nullopt;
}

} // namespace

const char* plannerName(PathRequest::Planner planner)
{
  switch (planner)
  {
    case PathRequest::Planner::PRM:
      return "PRM";
    case PathRequest::Planner::LazyPRM:
      return "LazyPRM";
    case PathRequest::Planner::RRTConnect:
      return "RRTConnect";
  }
  return "?";
}

PathRequest::Planner parsePlanner(const std::string& name)
{
  std::string lower;
  for (char c : name)
    lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == "prm")
    return PathRequest::Planner::PRM;
  if (lower == "lazyprm")
    return PathRequest::Planner::LazyPRM;
  if (lower == "rrtconnect")
    return PathRequest::Planner::RRTConnect;
  throw InvalidArgument("unknown path planner '" + name + "' (PRM, LazyPRM, RRTConnect)");
}

const char* pathStatusName(PathStatus status)
{
  switch (status)
  {
    case PathStatus::Found:
      return "found";
    case PathStatus::InvalidStart:
      return "invalid_start";
    case PathStatus::InvalidGoal:
      return "invalid_goal";
    case PathStatus::Timeout:
      return "timeout";
    case PathStatus::Failed:
      return "failed";
  }
  return "?";
}

std::vector<Eigen::VectorXd> interpolateJoints(
  const Eigen::VectorXd& a, const Eigen::VectorXd& b, double step)
{
  if (a.size() != b.size())
    throw InvalidArgument("interpolateJoints: sizes differ");
  if (!(step > 0.0) || !std::isfinite(step))
    throw InvalidArgument("interpolateJoints: step must be > 0");
  const double m = a.size() ? (b - a).cwiseAbs().maxCoeff() : 0.0;
  if (!std::isfinite(m))
    throw InvalidArgument("interpolateJoints: non-finite joint values");
  const int n = m > 0.0 ? std::max(1, static_cast<int>(std::ceil(m / step - 1e-12))) : 0;
  std::vector<Eigen::VectorXd> out;
  out.reserve(n + 1);
  out.push_back(a);
  for (int k = 1; k < n; ++k)
    out.push_back(a + (b - a) * (static_cast<double>(k) / n));
  if (n > 0)
    out.push_back(b);
  return out;
}

namespace
{

// One run of planApproach: the problem and request, the planning context and the result, and the
// stages in the order they run (segment 2 first: it yields the intermediate goal). Each stage
// returns nothing when it succeeded, else the status and reason the path ends with.
class ApproachRun
{
public:
  struct Failure
  {
    PathStatus status;
    std::string reason;
  };
  using Outcome = std::optional<Failure>;

  ApproachRun(const PathProblem& problem, const PathRequest& request, Clock::time_point t0)
    : problem_(problem)
    , request_(request)
    , robot_(*problem.robot)
    , hand_(*problem.hand)
    , t0_(t0)
    , rng_(request.seed)
    , world_(problem.collision)
    , ctx_(robot_, world_, problem.start, problem.object)
  {
    world_.setJointValues(problem.start);
  }

  /// Which variables are planned, the contact links; throws InvalidArgument like planApproach.
  void prepare();

  PathResult operator()()
  {
    if (Outcome f = checkStart())
      return finish(*f);
    const auto tGoal = Clock::now();
    if (Outcome f = translateSegment())
      return finish(*f);
    result_.stats.goalMs = msSince(tGoal);
    if (Outcome f = closeSegment())
      return finish(*f);
    if (Outcome f = approachSegment())
      return finish(*f);
    timeTrajectory();
    return finish({ PathStatus::Found, "" });
  }

  /// The run's trace (the result's), which OMPL's messages join while the run plans.
  EventTrace<PathEvent>& trace()
  {
    return trace_;
  }

private:
  void event(const std::string& segment, const std::string& kind, const std::string& msg)
  {
    trace_.add({ 0.0, segment, kind, msg });
    log::debug("path: [" + segment + "] " + kind + ": " + msg);
  }
  PathResult finish(const Failure& f)
  {
    result_.status = f.status;
    result_.reason = f.reason;
    result_.stats.collisionChecks = ctx_.checks();
    result_.stats.totalMs = msSince(t0_);
    event("", f.status == PathStatus::Found ? "done" : "failed",
      std::string(pathStatusName(f.status)) + (f.reason.empty() ? "" : ": " + f.reason));
    return result_;
  }

  Outcome checkStart();
  Outcome translateSegment();
  /// One hand pre-shape of the translation: the sweep from the touch pose to the final palm pose
  /// by arm IK, or why it is blocked (`blocked`); a hard failure (no IK, a jump) as the Outcome.
  /// The palm's straight motion of segment 2: from the touch pose (p0, r0) to the final palm pose
  /// (p1, r1), n + 1 waypoints.
  struct Sweep
  {
    Eigen::Vector3d p0, p1;
    Eigen::Quaterniond r0, r1;
    double length = 0.0;
    int n = 0;
  };
  Outcome sweepWithPreshape(const Sweep& sweep, double lambda, bool& done, std::string& blocked);
  Outcome closeSegment();
  Outcome approachSegment();
  Outcome planWithOmpl(
    const Eigen::VectorXd& qGoal, Clock::time_point tPlan, std::vector<Eigen::VectorXd>& approach);
  ob::SpaceInformationPtr makeSpaceInformation();
  ob::PlannerPtr makePlanner(
    const ob::SpaceInformationPtr& si, CountedPrm*& counted, og::LazyPRM*& lazy) const;
  Failure plannerFailure(const ob::PlannerStatus& status, bool cancelled, bool reachedBound) const;
  void readRoadmap(const ob::SpaceInformationPtr& si, const ob::Planner& planner);
  void timeTrajectory();

  const PathProblem& problem_;
  const PathRequest& request_;
  const RobotModel& robot_;
  const HandDescription& hand_;
  Clock::time_point t0_;
  Random rng_;
  CollisionWorld world_; // the run's own robot state over the problem's collision model
  Context ctx_;
  PathResult result_;
  EventTrace<PathEvent> trace_{ &result_.trace, t0_ };
  std::vector<int> contactLinks_;
  Eigen::VectorXd qStart_, qFinal_, qFinalOpen_, qPreshape_;
};

void ApproachRun::prepare()
{
  const int dof = robot_.dof();
  // Which variables are planned: the independent arm and hand variables.
  std::set<int> moving(hand_.arm.variables.begin(), hand_.arm.variables.end());
  for (int v : hand_.handVariables())
    moving.insert(v);
  for (int v : robot_.independentVariables())
    if (moving.count(v))
      ctx_.planned.push_back(v);
  robot_.applyMimic(ctx_.base);
  for (int v = 0; v < dof; ++v)
    if (!moving.count(v) && std::abs(problem_.finalPosture[v] - problem_.start[v]) > 1e-9)
      throw InvalidArgument("path: joint '" + robot_.joint(robot_.variableJoint(v)).name +
        "' is neither an arm nor a hand joint and differs between start and final posture");
  contactLinks_ = problem_.contactLinks;
  if (contactLinks_.empty())
    for (const auto& f : hand_.fingers)
      contactLinks_.insert(
        contactLinks_.end(), f.contactLinkIndices.begin(), f.contactLinkIndices.end());
  for (int l : contactLinks_)
    if (l < 0 || l >= static_cast<int>(robot_.links().size()))
      throw InvalidArgument("path: contact link index " + std::to_string(l) + " out of range");
}

ApproachRun::Outcome ApproachRun::checkStart()
{
  qStart_ = ctx_.base;
  qFinal_ = problem_.finalPosture;
  robot_.applyMimic(qFinal_);
  event("", "start",
    std::string("planner ") + plannerName(request_.planner) + ", seed " +
      std::to_string(request_.seed) + ", resolution " + fmt(request_.resolution, 4) + " rad, " +
      std::to_string(ctx_.planned.size()) + " planned joints");
  for (int v = 0; v < robot_.dof(); ++v)
  {
    const Joint& j = robot_.joint(robot_.variableJoint(v));
    if (j.type != JointType::Continuous &&
      (qStart_[v] < j.lower - 1e-9 || qStart_[v] > j.upper + 1e-9))
      return Failure{ PathStatus::InvalidStart,
        "start: joint '" + j.name + "' = " + fmt(qStart_[v], 4) + " outside [" + fmt(j.lower, 4) +
          ", " + fmt(j.upper, 4) + "]" };
  }
  if (ctx_.collides(qStart_))
    return Failure{ PathStatus::InvalidStart,
      "start posture in collision: " + pairsText(ctx_.report(qStart_)) };
  return std::nullopt;
}

// Segment 2: the palm from the touch pose (the intermediate goal) to the final palm pose along
// the approach, the hand open (or, with preshapeFallback, pre-shaped towards the final posture).
ApproachRun::Outcome ApproachRun::translateSegment()
{
  qFinalOpen_ = applyPosture(
    robot_, qFinal_, problem_.openPosture.empty() ? hand_.openPosture : problem_.openPosture);
  const Eigen::Isometry3d finalPalm = linkPose(robot_, qFinalOpen_, hand_.palmLinkIndex);
  if (problem_.finalPalmPose)
  {
    const double dp = (problem_.finalPalmPose->translation() - finalPalm.translation()).norm();
    const double dr =
      Eigen::AngleAxisd(problem_.finalPalmPose->linear().transpose() * finalPalm.linear()).angle();
    if (dp > 1e-3 || dr > 1e-2)
      throw InvalidArgument("path: finalPalmPose is " + fmt(dp * 1e3, 2) + " mm / " + fmt(dr, 4) +
        " rad from the palm pose of the final posture");
  }
  qPreshape_ = qFinalOpen_; // the hand during the translation
  Sweep sweep;
  sweep.p0 = problem_.touchPalmPose.translation();
  sweep.p1 = finalPalm.translation();
  sweep.r0 = Eigen::Quaterniond(problem_.touchPalmPose.linear());
  sweep.r1 = Eigen::Quaterniond(finalPalm.linear());
  sweep.length = (sweep.p1 - sweep.p0).norm();
  const double angle = sweep.r0.angularDistance(sweep.r1);
  sweep.n = std::max(static_cast<int>(std::ceil(sweep.length / request_.translationStep - 1e-12)),
    static_cast<int>(std::ceil(angle / request_.resolution - 1e-12)));
  event("translate", "segment",
    "palm " + fmt(sweep.length * 1e3, 1) + " mm along the approach" +
      (angle > 1e-9 ? ", turning " + fmt(angle, 4) + " rad" : "") + ", " +
      std::to_string(sweep.n + 1) + " waypoints");
  const int preshapes = request_.preshapeFallback ? 10 : 1;
  std::string blocked;
  bool done = false;
  for (int step = 0; step < preshapes && !done; ++step)
    if (Outcome f = sweepWithPreshape(sweep, step / 10.0, done, blocked))
      return f;
  if (!done)
    return Failure{ PathStatus::InvalidGoal, blocked };
  return std::nullopt;
}

ApproachRun::Outcome ApproachRun::sweepWithPreshape(
  const Sweep& sw, double lambda, bool& done, std::string& blocked)
{
  const std::string seg = "translate";
  const Eigen::Vector3d &p0 = sw.p0, &p1 = sw.p1;
  const Eigen::Quaterniond &r0 = sw.r0, &r1 = sw.r1;
  const double length = sw.length;
  const int n = sw.n;
  // Hand posture open + λ (final - open).
  Eigen::VectorXd qEnd = qFinalOpen_;
  for (int v : hand_.handVariables())
    qEnd[v] = qFinalOpen_[v] + lambda * (qFinal_[v] - qFinalOpen_[v]);
  robot_.applyMimic(qEnd);
  const std::string handText =
    lambda == 0.0 ? "fingers open" : "hand pre-shaped at " + fmt(lambda, 1);
  if (ctx_.collides(qEnd))
  {
    blocked =
      "final palm pose with the " + handText + " in collision: " + pairsText(ctx_.report(qEnd));
    event(seg, "blocked", blocked);
    return std::nullopt;
  }
  std::vector<Eigen::VectorXd> sweep(n + 1);
  sweep[n] = qEnd;
  IkRequest ik;
  ik.tipLink = hand_.palmLinkIndex;
  ik.variables = hand_.arm.variables;
  ik.restarts = 0;
  const double maxJump = std::max(0.25, 10.0 * request_.resolution);
  for (int k = n - 1; k >= 0; --k)
  {
    const double s = static_cast<double>(k) / n;
    ik.target = Eigen::Isometry3d::Identity();
    ik.target.translation() = p0 + s * (p1 - p0);
    ik.target.linear() = r0.slerp(s, r1).toRotationMatrix();
    IkResult sol = solveIk(robot_, sweep[k + 1], ik, rng_);
    const std::string where = fmt(s * length * 1e3, 1) + " mm from the touch pose";
    if (!sol.success)
      return Failure{ PathStatus::InvalidGoal,
        (k == 0 ? "intermediate goal" : "translate") + std::string(": arm IK fails ") + where +
          " (error " + fmt(sol.positionError * 1e3, 2) + " mm, " + fmt(sol.orientationError, 4) +
          " rad)" };
    const double jump = (sol.q - sweep[k + 1]).cwiseAbs().maxCoeff();
    if (jump > maxJump)
      return Failure{ PathStatus::InvalidGoal,
        "translate: arm IK jumps by " + fmt(jump, 3) + " rad " + where };
    sweep[k] = sol.q;
    if (ctx_.collides(sweep[k]))
      blocked = (k == 0 ? "intermediate goal" : "translate") + std::string(" with the ") +
        handText + " in collision " + where + ": " + pairsText(ctx_.report(sweep[k]));
    else if (auto hit = firstCollision(ctx_, sweep[k], sweep[k + 1], request_.resolution))
      blocked =
        "translate with the " + handText + " blocked " + where + ": " + pairsText(hit->second);
    else
      continue;
    event(seg, "blocked", blocked);
    return std::nullopt;
  }
  done = true;
  qPreshape_ = qEnd;
  result_.intermediateGoal = sweep[0];
  event(seg, "goal",
    "intermediate goal reached by arm IK with the " + handText + ", palm " + fmt(length * 1e3, 1) +
      " mm before the final palm pose");
  result_.segments.push_back({ seg, sweep });
  return std::nullopt;
}

// Segment 3: the fingers close, the arm fixed; the contact links may touch the object.
ApproachRun::Outcome ApproachRun::closeSegment()
{
  const std::string seg = "close";
  const auto tClose = Clock::now();
  event(seg, "segment",
    "hand joints to the final posture, " + std::to_string(contactLinks_.size()) +
      " contact links may touch the object");
  const auto states = interpolateJoints(qPreshape_, qFinal_, request_.resolution);
  bool reported = false;
  for (std::size_t k = 1; k < states.size(); ++k)
  {
    const double s = static_cast<double>(k) / (states.size() - 1);
    if (ctx_.collides(states[k], contactLinks_))
      return Failure{ PathStatus::InvalidGoal,
        "close: blocked at s = " + fmt(s, 3) + ": " +
          pairsText(ctx_.report(states[k], contactLinks_)) };
    if (!reported && k + 1 < states.size())
      for (int l : contactLinks_)
        if (world_.linkCollidesObject(l))
        {
          event(seg, "contact",
            "contact link '" + robot_.link(l).name +
              "' touches the object before the final posture, at s = " + fmt(s, 3));
          reported = true;
          break;
        }
  }
  result_.segments.push_back({ seg, { qPreshape_, qFinal_ } });
  result_.stats.closeMs = msSince(tClose);
  return std::nullopt;
}

ob::PlannerPtr ApproachRun::makePlanner(
  const ob::SpaceInformationPtr& si, CountedPrm*& counted, og::LazyPRM*& lazy) const
{
  switch (request_.planner)
  {
    case PathRequest::Planner::PRM:
      if (request_.deterministic)
      {
        auto p = std::make_shared<CountedPrm>(si, request_.maxRoadmapVertices);
        counted = p.get();
        p->setMaxNearestNeighbors(request_.prmNeighbours);
        return p;
      }
      else
      {
        auto p = std::make_shared<og::PRM>(si);
        p->setMaxNearestNeighbors(request_.prmNeighbours);
        return p;
      }
    case PathRequest::Planner::LazyPRM:
    {
      auto p = std::make_shared<og::LazyPRM>(si);
      // OMPL's default connection radius (0.2 x the space's extent) leaves a 20-joint roadmap
      // nearly unconnected; the k nearest neighbours within the whole extent are tried instead.
      p->setRange(si->getStateSpace()->getMaximumExtent());
      lazy = p.get();
      return p;
    }
    case PathRequest::Planner::RRTConnect:
      break;
  }
  auto p = std::make_shared<og::RRTConnect>(si);
  if (request_.rrtRange > 0.0)
    p->setRange(request_.rrtRange);
  return p;
}

// The roadmap (or tree) the planner built, as full joint vectors and palm positions.
void ApproachRun::readRoadmap(const ob::SpaceInformationPtr& si, const ob::Planner& planner)
{
  ob::PlannerData data(si);
  planner.getPlannerData(data);
  std::set<std::pair<int, int>> edges;
  std::vector<unsigned int> out;
  for (unsigned int i = 0; i < data.numVertices(); ++i)
  {
    const Eigen::VectorXd q =
      ctx_.toFull(data.getVertex(i).getState()->as<ob::RealVectorStateSpace::StateType>()->values);
    result_.roadmap.vertices.push_back(q);
    result_.roadmap.palmPositions.push_back(linkPose(robot_, q, hand_.palmLinkIndex).translation());
    out.clear();
    data.getEdges(i, out);
    for (unsigned int j : out)
      if (j != i)
        edges.insert({ std::min<int>(i, j), std::max<int>(i, j) });
  }
  result_.roadmap.edges.assign(edges.begin(), edges.end());
  result_.stats.roadmapVertices = static_cast<int>(result_.roadmap.vertices.size());
  result_.stats.roadmapEdges = static_cast<int>(result_.roadmap.edges.size());
}

// Segment 1: start to the intermediate goal, the straight line when free, else OMPL's planner in
// the space of the planned joints, then simplified.
ApproachRun::Outcome ApproachRun::approachSegment()
{
  const Eigen::VectorXd qGoal = result_.intermediateGoal;
  const auto tPlan = Clock::now();
  const std::string seg = "approach";
  std::vector<Eigen::VectorXd> approach;
  if (request_.straightLineFirst)
  {
    if (auto hit = firstCollision(ctx_, qStart_, qGoal, request_.resolution))
      event(seg, "blocked",
        "straight joint-space line blocked at s = " + fmt(hit->first, 3) + " by " +
          pairsText(hit->second));
    else
    {
      approach = { qStart_, qGoal };
      result_.planner = "straight";
      result_.stats.straightLine = true;
      event(seg, "straight_line", "straight joint-space line is collision free");
    }
  }
  if (approach.empty())
  {
    if (Outcome f = planWithOmpl(qGoal, tPlan, approach))
      return f;
  }
  else
    result_.stats.planningMs = msSince(tPlan);
  result_.segments.insert(result_.segments.begin(), PathSegment{ seg, approach });
  return std::nullopt;
}

ob::SpaceInformationPtr ApproachRun::makeSpaceInformation()
{
  const std::size_t dim = ctx_.planned.size();
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned int>(dim));
  ob::RealVectorBounds bounds(static_cast<unsigned int>(dim));
  for (std::size_t i = 0; i < dim; ++i)
  {
    const Joint& j = robot_.joint(robot_.variableJoint(ctx_.planned[i]));
    const bool continuous = j.type == JointType::Continuous;
    bounds.setLow(i, continuous ? -M_PI : j.lower);
    bounds.setHigh(i, continuous ? M_PI : j.upper);
  }
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<RobotValidityChecker>(si, &ctx_));
  si->setMotionValidator(std::make_shared<JointStepMotionValidator>(si, request_.resolution, dim));
  // The fraction OMPL uses where it needs a segment length itself (e.g.
  // PathGeometric::interpolate).
  si->setStateValidityCheckingResolution(
    std::min(1.0, request_.resolution / std::max(1e-12, space->getMaximumExtent())));
  si->setup();
  return si;
}

// Why the planner ended without an exact solution.
ApproachRun::Failure ApproachRun::plannerFailure(
  const ob::PlannerStatus& status, bool cancelled, bool reachedBound) const
{
  if (cancelled)
    return { PathStatus::Timeout, "cancelled" };
  if (reachedBound)
    return { PathStatus::Failed,
      "no path: the roadmap reached its bound of " + std::to_string(request_.maxRoadmapVertices) +
        " vertices" };
  if (status == ob::PlannerStatus::TIMEOUT || status == ob::PlannerStatus::APPROXIMATE_SOLUTION)
    return { PathStatus::Timeout,
      std::string("no path within ") + fmt(request_.timeLimit, 2) + " s (" + result_.planner +
        ", " + std::to_string(result_.stats.roadmapVertices) + " vertices)" };
  return { PathStatus::Failed, std::string(result_.planner) + ": " + status.asString() };
}

ApproachRun::Outcome ApproachRun::planWithOmpl(
  const Eigen::VectorXd& qGoal, Clock::time_point tPlan, std::vector<Eigen::VectorXd>& approach)
{
  const std::string seg = "approach";
  const ob::SpaceInformationPtr si = makeSpaceInformation();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<ob::RealVectorStateSpace> sStart(si->getStateSpace()), sGoal(si->getStateSpace());
  ctx_.toState(qStart_, sStart.get());
  ctx_.toState(qGoal, sGoal.get());
  pdef->setStartAndGoalStates(sStart, sGoal, 1e-9);
  CountedPrm* counted = nullptr;
  og::LazyPRM* lazy = nullptr;
  const ob::PlannerPtr planner = makePlanner(si, counted, lazy);
  planner->setProblemDefinition(pdef);
  planner->setup();
  result_.planner = plannerName(request_.planner);
  event(seg, "planner",
    result_.planner + " in " + std::to_string(ctx_.planned.size()) + " dimensions, time limit " +
      fmt(request_.timeLimit, 2) + " s" + (counted ? ", deterministic roadmap growth" : ""));
  const auto deadline = ob::timedPlannerTerminationCondition(request_.timeLimit);
  bool lazyFull = false;
  bool cancelled = false;
  const unsigned long maxVertices = static_cast<unsigned long>(request_.maxRoadmapVertices);
  const ob::PlannerTerminationCondition ptc(
    [&]
    {
      if (lazy && lazy->milestoneCount() >= maxVertices)
        lazyFull = true;
      if (request_.cancelled && request_.cancelled())
        cancelled = true;
      return lazyFull || cancelled || deadline();
    });
  const ob::PlannerStatus status = planner->solve(ptc);
  result_.stats.planningMs = msSince(tPlan);
  readRoadmap(si, *planner);
  event(seg, "status",
    std::string("OMPL status: ") + status.asString() + ", roadmap " +
      std::to_string(result_.stats.roadmapVertices) + " vertices, " +
      std::to_string(result_.stats.roadmapEdges) + " edges");
  if (status != ob::PlannerStatus::EXACT_SOLUTION)
    return plannerFailure(status, cancelled, (counted && counted->reachedBound()) || lazyFull);
  auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  event(seg, "path",
    std::to_string(path->getStateCount()) + " states, length " + fmt(path->length(), 3) + " rad");
  if (request_.simplify)
  {
    const auto tSimplify = Clock::now();
    og::PathSimplifier simplifier(si);
    simplifier.simplify(*path, ob::timedPlannerTerminationCondition(request_.simplifyTimeLimit));
    result_.stats.simplifyMs = msSince(tSimplify);
    event(seg, "simplify",
      std::to_string(path->getStateCount()) + " states, length " + fmt(path->length(), 3) + " rad");
  }
  for (std::size_t i = 0; i < path->getStateCount(); ++i)
    approach.push_back(
      ctx_.toFull(path->getState(i)->as<ob::RealVectorStateSpace::StateType>()->values));
  // The planner's ends are the exact start and goal (up to the state copy).
  approach.front() = qStart_;
  approach.back() = qGoal;
  return std::nullopt;
}

// The segments densified at the resolution and time-parameterised (path/TimeParameterization).
void ApproachRun::timeTrajectory()
{
  const auto tTiming = Clock::now();
  std::vector<std::vector<Eigen::VectorXd>> dense;
  for (const auto& segment : result_.segments)
  {
    std::vector<Eigen::VectorXd> pts;
    for (std::size_t k = 0; k < segment.waypoints.size(); ++k)
    {
      if (k == 0 || !request_.interpolate)
      {
        pts.push_back(segment.waypoints[k]);
        continue;
      }
      auto piece =
        interpolateJoints(segment.waypoints[k - 1], segment.waypoints[k], request_.resolution);
      pts.insert(pts.end(), piece.begin() + 1, piece.end());
    }
    dense.push_back(std::move(pts));
  }
  result_.trajectory = timeParameterize(robot_, dense, request_.timing);
  result_.stats.timingMs = msSince(tTiming);
  event("", "timing",
    std::to_string(result_.trajectory.size()) + " trajectory points, " +
      fmt(result_.trajectory.empty() ? 0.0 : result_.trajectory.back().t, 3) + " s");
}

// Throws InvalidArgument for a problem or request planApproach cannot start from.
void validateProblem(const PathProblem& problem, const PathRequest& request)
{
  if (!problem.robot || !problem.hand || !problem.collision)
    throw InvalidArgument("path: the problem needs a robot, a hand and a collision model");
  checkRequest(request);
  const RobotModel& robot = *problem.robot;
  const HandDescription& hand = *problem.hand;
  const int dof = robot.dof();
  if (problem.start.size() != dof || problem.finalPosture.size() != dof)
    throw InvalidArgument("path: start and final posture need " + std::to_string(dof) + " values");
  if (!problem.start.allFinite() || !problem.finalPosture.allFinite() ||
    !problem.touchPalmPose.matrix().allFinite())
    throw InvalidArgument("path: non-finite start, final posture or touch pose");
  if (hand.palmLinkIndex < 0 || hand.palmLinkIndex >= static_cast<int>(robot.links().size()) ||
    hand.arm.variables.empty())
    throw InvalidArgument("path: the hand description is not resolved against the robot");
  if (&problem.collision->robot() != &robot)
    log::debug("path: the collision model's robot is another RobotModel object");
  if (problem.collision->linkCount() != static_cast<int>(robot.links().size()))
    throw InvalidArgument("path: the collision model's robot has another number of links");
}

} // namespace

PathResult planApproach(const PathProblem& problem, const PathRequest& request)
{
  const auto t0 = Clock::now();
  validateProblem(problem, request);
  // OMPL's RNG instances draw their seeds from one global generator, and its log handler is
  // process-wide: one path is planned at a time, so that concurrent calls stay each their seed's.
  static std::mutex omplMutex;
  const std::lock_guard<std::mutex> omplLock(omplMutex);
  installOmplLog();
  // Reseed OMPL's generator before any OMPL object that samples exists, so that this plan's
  // samples depend on the seed alone.
  std::uint32_t seed32 = static_cast<std::uint32_t>(request.seed ^ (request.seed >> 32));
  ompl::RNG::setSeed(seed32 == 0 ? 1u : seed32);
  ApproachRun run(problem, request, t0);
  tlTrace = &run.trace(); // OMPL's messages join this run's trace
  struct TraceGuard
  {
    ~TraceGuard()
    {
      tlTrace = nullptr;
    }
  } traceGuard;
  run.prepare();
  return run();
}

} // namespace graspbox
