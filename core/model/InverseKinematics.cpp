// Damped least squares IK with adaptive damping, clamping and random restarts.
#include "model/InverseKinematics.h"

#include "model/Kinematics.h"
#include "util/Error.h"
#include "util/Format.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace graspbox
{

namespace
{

struct Eval
{
  Eigen::VectorXd error; // 6 (or 3): position error then rotation-vector error, world frame
  double position = 0.0;
  double orientation = 0.0;
  double cost = 0.0;                    // squared norm of the error
  std::vector<Eigen::Isometry3d> poses; // of the tip's chain (chainKinematics)
};

/// One movable joint of the tip's chain as the Jacobian over the solver's variables sees it: its
/// column (jointJacobianColumn) times `multiplier` goes to the column of its leader.
struct JacobianTerm
{
  int chainIndex = 0; // into Eval::poses
  int column = -1;    // of the leader among the solver's variables; -1: not one of them
  double multiplier = 1.0;
};

class Solver
{
public:
  Solver(const RobotModel& model, const IkRequest& req, std::vector<int> vars)
    : model_(model)
    , req_(req)
    , vars_(std::move(vars))
    , chain_(chainJoints(model, req.tipLink))
  {
    // The terms in linkJacobian's order (root to tip), so that each column sums the same
    // products in the same order as the full Jacobian's did.
    for (int i = 0; i < static_cast<int>(chain_.size()); ++i)
    {
      const Joint& j = model_.joint(chain_[i]);
      if (!j.movable())
        continue;
      const MimicSource src = resolveMimic(model_, j.variable);
      const auto it = std::find(vars_.begin(), vars_.end(), src.leader);
      terms_.push_back(
        { i, it == vars_.end() ? -1 : static_cast<int>(it - vars_.begin()), src.multiplier });
    }
  }

  Eval evaluate(const Eigen::VectorXd& q) const
  {
    Eval e;
    evaluate(q, e);
    return e;
  }

  /// The error at q, into e (its buffers reused).
  void evaluate(const Eigen::VectorXd& q, Eval& e) const
  {
    // Only the tip's chain: the error and the Jacobian read no other link.
    chainKinematics(model_, q, chain_, e.poses);
    const Eigen::Isometry3d tip = tipPose(e);
    const Eigen::Vector3d dp = req_.target.translation() - tip * req_.pointInTip;
    e.position = dp.norm();
    if (req_.positionOnly)
    {
      e.error = dp;
    }
    else
    {
      const Eigen::AngleAxisd aa(req_.target.linear() * tip.linear().transpose());
      e.orientation = std::abs(aa.angle());
      e.error.resize(6);
      e.error << dp, aa.angle() * aa.axis();
    }
    e.cost = e.error.squaredNorm();
  }

  /// linkJacobian's columns of the solver's variables (rows: position, then rotation), into J.
  void jacobian(const Eval& e, int rows, Eigen::MatrixXd& J) const
  {
    J.setZero(rows, static_cast<Eigen::Index>(vars_.size()));
    const Eigen::Vector3d p = tipPose(e) * req_.pointInTip;
    for (const JacobianTerm& t : terms_)
      if (t.column >= 0)
        J.col(t.column) += (t.multiplier *
          jointJacobianColumn(model_.joint(chain_[t.chainIndex]), e.poses[t.chainIndex], p))
                             .head(rows);
  }

  bool converged(const Eval& e) const
  {
    return e.position <= req_.positionTolerance &&
      (req_.positionOnly || e.orientation <= req_.orientationTolerance);
  }

  /// One attempt from q; returns the best point reached and adds the iterations used.
  Eigen::VectorXd run(Eigen::VectorXd q, Eval& best, int& iterations)
  {
    const int rows = req_.positionOnly ? 3 : 6;
    const int n = static_cast<int>(vars_.size());
    Eval cur = evaluate(q);
    Eval next;
    double lambda = req_.damping;
    int stalls = 0;
    for (int it = 0; it < req_.maxIterations && !converged(cur); ++it)
    {
      ++iterations;
      step(q, cur, rows, lambda);
      // Bound the step so a near-singular configuration cannot throw the arm far away.
      Eigen::VectorXd& dq = scratch_.dq;
      const double maxStep = 0.5;
      const double biggest = dq.cwiseAbs().maxCoeff();
      if (biggest > maxStep)
        dq *= maxStep / biggest;
      Eigen::VectorXd& cand = scratch_.cand;
      cand = q;
      for (int c = 0; c < n; ++c)
        cand[vars_[c]] += dq[c];
      cand = model_.clamp(cand);
      model_.applyMimic(cand);
      evaluate(cand, next);
      if (next.cost < cur.cost)
      {
        const bool small = cur.cost - next.cost < 1e-12 * (1.0 + cur.cost);
        q = cand;
        std::swap(cur, next);
        lambda = std::max(lambda * 0.5, 1e-6);
        stalls = small ? stalls + 1 : 0;
      }
      else
      {
        lambda = std::min(lambda * 4.0, 1e3);
        ++stalls;
      }
      if (stalls >= 10)
        break; // stuck (local minimum or at a limit): let the next restart try
    }
    best = std::move(cur);
    return q;
  }

  /// The damped least-squares step from q into scratch_.dq: dq = J^T (J J^T + lambda^2 I)^-1 e,
  /// over the variables not pinned at a limit: a variable at a bound that the step would push
  /// further out is frozen and the step solved again, so the others can still slide along the
  /// limit instead of the clamp swallowing the step. The buffers are reused from step to step
  /// (the same operations as with fresh matrices, so the same steps to the bit).
  void step(const Eigen::VectorXd& q, const Eval& cur, int rows, double lambda)
  {
    const int n = static_cast<int>(vars_.size());
    Scratch& s = scratch_;
    jacobian(cur, rows, s.J);
    s.frozen.assign(n, 0);
    for (int pass = 0; pass <= n; ++pass)
    {
      s.Ja = s.J;
      for (int c = 0; c < n; ++c)
        if (s.frozen[c])
          s.Ja.col(c).setZero();
      s.A.noalias() = s.Ja * s.Ja.transpose();
      s.A.diagonal().array() += lambda * lambda;
      s.ldlt.compute(s.A);
      s.rhs = s.ldlt.solve(cur.error);
      s.dq.noalias() = s.Ja.transpose() * s.rhs;
      bool changed = false;
      for (int c = 0; c < n; ++c)
      {
        const Joint& j = model_.joint(model_.variableJoint(vars_[c]));
        if (s.frozen[c] || j.type == JointType::Continuous)
          continue;
        const double x = q[vars_[c]];
        if ((x <= j.lower + 1e-12 && s.dq[c] < 0.0) || (x >= j.upper - 1e-12 && s.dq[c] > 0.0))
        {
          s.frozen[c] = 1;
          changed = true;
        }
      }
      if (!changed)
        break;
    }
  }

private:
  Eigen::Isometry3d tipPose(const Eval& e) const
  {
    return e.poses.empty() ? Eigen::Isometry3d::Identity() : e.poses.back();
  }

  const RobotModel& model_;
  const IkRequest& req_;
  std::vector<int> vars_;
  std::vector<int> chain_;
  std::vector<JacobianTerm> terms_;
  /// Per-call buffers of the step (the solver serves one solveIk call).
  struct Scratch
  {
    Eigen::MatrixXd J, Ja, A;
    Eigen::LDLT<Eigen::MatrixXd> ldlt;
    Eigen::VectorXd rhs, dq, cand;
    std::vector<char> frozen;
  } scratch_;
};

double wrapAngle(double a)
{
  a = std::fmod(a + M_PI, 2.0 * M_PI);
  if (a < 0.0)
    a += 2.0 * M_PI;
  return a - M_PI;
}

} // namespace

IkResult solveIk(
  const RobotModel& model, const Eigen::VectorXd& seed, const IkRequest& request, Random& rng)
{
  if (seed.size() != model.dof())
    throw InvalidArgument("solveIk: seed of size " + std::to_string(seed.size()) + ", expected " +
      std::to_string(model.dof()));
  if (!seed.allFinite())
    throw InvalidArgument("solveIk: non-finite seed");
  if (request.tipLink < 0 || request.tipLink >= static_cast<int>(model.links().size()))
    throw InvalidArgument("solveIk: tip link " + std::to_string(request.tipLink) + " out of range");
  if (request.maxIterations < 1 || request.restarts < 0)
    throw InvalidArgument("solveIk: maxIterations must be >= 1 and restarts >= 0");
  if (!(request.damping > 0.0) || !std::isfinite(request.damping))
    throw InvalidArgument("solveIk: damping must be positive");
  if (!request.target.matrix().allFinite() || !request.pointInTip.allFinite())
    throw InvalidArgument("solveIk: non-finite target or point");
  if (!(request.positionTolerance >= 0.0) || !(request.orientationTolerance >= 0.0))
    throw InvalidArgument("solveIk: negative tolerance");

  std::vector<int> vars = request.variables;
  if (vars.empty())
  {
    for (int ji : model.jointsBetween(model.rootLink(), request.tipLink))
      if (!model.joint(ji).isMimic())
        vars.push_back(model.joint(ji).variable);
  }
  for (int v : vars)
  {
    if (v < 0 || v >= model.dof())
      throw InvalidArgument("solveIk: variable " + std::to_string(v) + " out of range");
    if (model.joint(model.variableJoint(v)).isMimic())
      throw InvalidArgument("solveIk: variable " + std::to_string(v) + " (joint '" +
        model.joint(model.variableJoint(v)).name +
        "') is a mimic variable; list its leader instead");
  }
  std::sort(vars.begin(), vars.end());
  vars.erase(std::unique(vars.begin(), vars.end()), vars.end());

  Solver solver(model, request, vars);
  IkResult result;
  Eigen::VectorXd start = model.clamp(seed);
  model.applyMimic(start);
  double bestCost = std::numeric_limits<double>::infinity();
  Eval bestEval;
  int iterations = 0;
  for (int attempt = 0; attempt <= request.restarts; ++attempt)
  {
    Eigen::VectorXd q0 = start;
    if (attempt > 0)
    {
      for (int v : vars)
      {
        const Joint& j = model.joint(model.variableJoint(v));
        q0[v] = j.lower < j.upper ? rng.uniform(j.lower, j.upper) : j.lower;
      }
      model.applyMimic(q0);
    }
    Eval e;
    Eigen::VectorXd q = solver.run(q0, e, iterations);
    const bool ok = solver.converged(e);
    // Keep the converged answer first, else the smallest error.
    if (ok || e.cost < bestCost)
    {
      bestCost = e.cost;
      result.q = q;
      bestEval = e;
    }
    if (ok)
    {
      result.success = true;
      break;
    }
  }
  // Wrap continuous joints (their poses are unchanged by a full turn); not those that lead
  // mimic joints, whose followers would turn by multiplier x 2 pi.
  std::vector<char> leads(model.dof(), 0);
  for (int v = 0; v < model.dof(); ++v)
    if (model.joint(model.variableJoint(v)).isMimic())
      leads[resolveMimic(model, v).leader] = 1;
  for (int v = 0; v < model.dof(); ++v)
  {
    const Joint& j = model.joint(model.variableJoint(v));
    if (j.type == JointType::Continuous && !j.isMimic() && !leads[v])
      result.q[v] = wrapAngle(result.q[v]);
  }
  model.applyMimic(result.q);
  result.positionError = bestEval.position;
  result.orientationError = request.positionOnly ? 0.0 : bestEval.orientation;
  result.iterations = iterations;
  if (!result.success)
    result.reason = "no converged solution in " + std::to_string(1 + request.restarts) +
      " attempt(s), " + std::to_string(iterations) + " iterations: the best is " +
      formatNumber(result.positionError, 4) + " m" +
      (request.positionOnly ? std::string()
                            : " and " + formatNumber(result.orientationError, 4) + " rad") +
      " from the target";
  return result;
}

} // namespace graspbox
