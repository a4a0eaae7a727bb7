#include "search/StyleSearch.h"

#include "closure/EllipsoidTest.h"
#include "collision/CollisionWorld.h"
#include "model/Kinematics.h"
#include "search/FingerPlacer.h"
#include "search/PalmSampler.h"
#include "util/Format.h"

#include <algorithm>

namespace graspbox
{

struct StyleSearch::Sampling
{
  const GraspStyle& style;
  PalmSampler palm;
  FingerPlacer fingers;
  std::vector<int> objectExcluded; ///< links that may touch the object (palm, contact links)
  ClosureParameters params;        ///< with the object's mass, centre of mass and rho
  ClosureParameters finalParams;
  Wrench holding;
};

StyleSearch::StyleSearch(const SearchProblem& problem,
  std::shared_ptr<const CollisionModel> collision, const SearchRequest& request,
  SearchTracer& tracer, SearchClock::time_point start)
  : problem_(problem)
  , world_(std::move(collision))
  , request_(request)
  , tracer_(tracer)
  , start_(start)
{
  world_.setJointValues(problem.start);
}

int StyleSearch::placeCandidates(
  const GraspStyle& style, int ocpIndex, bool atEnd, Random& rng, SearchResult& res)
{
  const RobotModel& robot = *problem_.robot;
  const Eigen::VectorXd seed = applyPosture(robot, problem_.start, style.referencePosture);
  std::vector<PalmCandidate> cands;
  int usable = 0;
  {
    StageTimer timer(res.timing.palmPoseMs);
    cands = nominalPalmCandidates(robot, *problem_.hand, style, *problem_.object,
      res.ocps[ocpIndex], ocpIndex, seed, rng, request_.ik.nominal);
    if (request_.palmCandidates == SearchRequest::PalmCandidates::Extended)
    {
      // Their own generator, so that the paper's candidates and the samples after them draw
      // exactly what they draw without the variants.
      Random variantRng(
        request_.seed ^ (0xD1B54A32D192ED03ull * static_cast<std::uint64_t>(style.id)));
      const std::vector<PalmCandidate> more =
        palmCandidateVariants(robot, *problem_.hand, style, *problem_.object, res.ocps[ocpIndex],
          cands, seed, variantRng, request_.ik.nominal, request_.tiltAngle);
      cands.insert(cands.end(), more.begin(), more.end());
    }
    scorePalmCandidates(
      robot, *problem_.hand, style, *problem_.object, cands, request_.palmScoring);
    // A style kept by the end rule is not the paper's: its centred poses, which put the palm into
    // an OCP deeper than the GRC, are checked for the palm as the variants are.
    usable = rankPalmCandidates(world_, cands, problem_.hand->palmLinkIndex,
      request_.palmRanking == SearchRequest::PalmRanking::Score, atEnd);
  }
  const int first = static_cast<int>(res.palmCandidates.size());
  for (int i = 0; i < static_cast<int>(cands.size()); ++i)
  {
    const PalmCandidate& c = cands[i];
    if (!c.ikSolved)
      ++res.rejections.palmPose;
    auto e = tracer_.emit(SearchStage::PalmPose, c.ikSolved,
      c.ikSolved ? "wrist norm " + formatNumber(c.wristNorm) : c.reason,
      EventSite{ -1, first + i, -1 });
    e.value(c.wristNorm);
    if (c.ikSolved)
      e.posture(c.q);
  }
  res.palmCandidates.insert(res.palmCandidates.end(), cands.begin(), cands.end());
  return usable;
}

namespace
{
/// The hand file's defaults into `p`, for every field the request did not set on purpose.
void applyClosureDefaults(
  const ClosureDefaults& d, const SearchRequest::ClosureGiven& given, ClosureParameters& p)
{
  if (d.mu && !given.mu)
    p.mu = *d.mu;
  if (d.fMax && !given.fMax)
    p.f_max = *d.fMax;
  if (d.k && !given.k)
    p.k = *d.k;
  if (d.alpha && !given.alpha)
    p.alpha = *d.alpha;
  if (d.deltaF && !given.deltaF)
    p.delta_f = *d.deltaF;
}
} // namespace

ClosureParameters styleClosureParameters(
  const HandDescription& hand, const GraspStyle& style, const SearchRequest& request)
{
  ClosureParameters params = request.closure;
  const ContactModel fallback = params.contactModel == ClosureParameters::ContactModel::SoftFinger
    ? ContactModel::SoftFinger
    : ContactModel::Point;
  const bool soft = request.contactModel
    ? *request.contactModel == ClosureParameters::ContactModel::SoftFinger
    : hand.contactModelOf(style, fallback) == ContactModel::SoftFinger;
  params.contactModel =
    soft ? ClosureParameters::ContactModel::SoftFinger : ClosureParameters::ContactModel::Point;
  params.torsionalFriction = request.torsionalFriction
    ? *request.torsionalFriction
    : hand.torsionalFrictionOf(style, params.torsionalFriction);
  applyClosureDefaults(hand.closureOf(style), request.closureGiven, params);
  return params;
}

StyleAttempt StyleSearch::prepare(const StyleVerdict& verdict, Random& rng, SearchResult& res)
{
  StyleAttempt a;
  a.styleId = verdict.styleId;
  a.ocp = verdict.bestOcp;
  tracer_.setStyle(a.styleId);
  tracer_
    .emit(SearchStage::Style, true,
      "style " + std::to_string(a.styleId) + " on OCP " + std::to_string(a.ocp))
    .value(verdict.score);
  a.firstCandidate = static_cast<int>(res.palmCandidates.size());
  a.usableCandidates =
    placeCandidates(*problem_.hand->style(a.styleId), a.ocp, verdict.atEnd, rng, res);
  a.status = SearchStatus::NoPalmPose;
  a.reason = "no nominal palm pose is usable";
  return a;
}

void StyleSearch::sample(StyleAttempt& a, const StyleShare& share, Random& rng, SearchResult& res)
{
  const HandDescription& hand = *problem_.hand;
  const GraspStyle& style = *hand.style(a.styleId);
  tracer_.setStyle(a.styleId);
  a.sampleBudget += share.samples;
  Sampling s{ style, PalmSampler(*problem_.robot, hand, style, world_, request_),
    FingerPlacer(*problem_.robot, hand, style, world_, request_,
      applyPosture(*problem_.robot, problem_.start, hand.openPostureOf(style))),
    {}, request_.closure, {}, {} };
  if (s.palm.usesPalmContact())
    s.objectExcluded.push_back(hand.palmLinkIndex);
  for (const StyleFinger& sf : style.fingers)
    s.objectExcluded.insert(
      s.objectExcluded.end(), sf.contactLinkIndices.begin(), sf.contactLinkIndices.end());
  s.params = styleClosureParameters(hand, style, request_);
  s.params.mass = problem_.object->mass;
  s.params.centerOfMass = res.centerOfMass;
  s.params.rho = res.rho;
  s.holding = holdingWrench(s.params);
  // The final test stops at its first failing stage (the hold LP before force closure): same
  // verdicts, and a rejected sample's epsilon is not needed. The benchmark baseline
  // (finalTestEveryCandidate) evaluates everything on every candidate.
  s.finalParams = s.params;
  s.finalParams.stopAtFirstFailure = !request_.finalTestEveryCandidate;
  a.status = samplingLoop(s, a, share, rng, res);
}

SearchStatus StyleSearch::samplingLoop(
  Sampling& s, StyleAttempt& a, const StyleShare& share, Random& rng, SearchResult& res)
{
  const ObjectConvexPolygon& ocp = res.ocps[a.ocp];
  const Eigen::Matrix3d ocpAxes = problem_.object->pose.linear() * ocp.R_o;
  SearchStatus status = a.grasps > 0 ? SearchStatus::Found : SearchStatus::BudgetExhausted;
  a.cutByShare = false;
  int drawn = 0;
  const int end = a.firstCandidate + a.usableCandidates;
  for (int ci = std::max(a.firstCandidate, a.nextCandidate); ci < end; ++ci, a.nextSample = 0)
  {
    a.nextCandidate = ci;
    const Eigen::Vector3d half = s.palm.offsetRange(res.palmCandidates[ci], ocpAxes, ocp.e_o);
    for (; a.nextSample < request_.samplesPerCandidate; ++a.nextSample)
    {
      if (drawn >= share.samples)
      {
        a.cutByShare = true;
        if (a.grasps == 0)
          a.reason = "its " + std::to_string(a.sampleBudget) + " palm samples gave no grasp";
        return status;
      }
      const bool cancelled = request_.cancelled && request_.cancelled();
      if (cancelled || msSince(start_) > share.deadlineMs)
      {
        a.cancelled = cancelled;
        a.reason = cancelled ? "cancelled" : "its share of the time budget ran out";
        return a.grasps > 0 ? SearchStatus::Found : SearchStatus::Timeout;
      }
      ++drawn;
      ++a.samples;
      if (!trySample(s, ci, half, rng, res))
        continue;
      ++a.grasps;
      status = SearchStatus::Found;
      a.reason =
        std::to_string(a.grasps) + " grasp(s) in " + std::to_string(a.samples) + " palm samples";
      if (static_cast<int>(res.grasps.size()) >= request_.count)
      {
        ++a.nextSample;
        return status;
      }
    }
  }
  a.nextCandidate = end;
  if (a.grasps == 0)
    a.reason = "every usable palm pose was sampled without a grasp";
  return status;
}

bool StyleSearch::trySample(
  Sampling& s, int ci, const Eigen::Vector3d& half, Random& rng, SearchResult& res)
{
  const PalmCandidate& cand = res.palmCandidates[ci];
  const EventSite site{ res.samples++, ci, -1 };
  const PalmSample ps = s.palm.sample(cand, half, rng, res.timing);
  if (!ps.ok)
  {
    ++res.rejections.ik;
    auto e = tracer_.emit(SearchStage::PalmSample, false, ps.reason, site).delta(ps.deltaPalm);
    if (ps.q.size() > 0)
      e.posture(ps.q);
    return false;
  }
  tracer_
    .emit(SearchStage::PalmSample, true,
      ps.palmContact ? "arm IK solved, palm on the object" : "arm IK solved", site)
    .delta(ps.deltaPalm)
    .posture(ps.q);
  FingerPlacement fp;
  {
    StageTimer timer(res.timing.fingerMs);
    fp = s.fingers.place(ps.q, rng, tracer_, site);
  }
  if (!fp.ok)
  {
    ++res.rejections.finger;
    return false;
  }
  std::vector<Contact> contacts = fp.contacts;
  if (ps.palmContact)
    contacts.push_back(*ps.palmContact);
  ClosureReport closure;
  if (!collisionFree(s, fp.q, contacts, ps.deltaPalm, site, res) ||
    !closureHolds(s, fp.q, contacts, ps.deltaPalm, site, closure, res))
    return false;
  Grasp g;
  g.styleId = s.style.id;
  g.candidate = ci;
  g.ocp = cand.ocp;
  g.face = cand.face;
  g.rotation = cand.rotation;
  g.sample = site.sample;
  g.deltaPalm = ps.deltaPalm;
  g.deltaFingers = fp.deltaFingers;
  g.palmPose = ps.palmPose;
  // The intermediate goal moves with the sampled palm offset: same face contact, same Δp_p.
  g.touchPalmPose = cand.touchPalmPose;
  g.touchPalmPose.translation() += ps.palmPose.translation() - cand.palmPose.translation();
  g.q = fp.q;
  g.contacts = contacts;
  g.closure = closure;
  g.mu = s.params.mu;
  g.fMax = s.params.f_max;
  g.k = s.params.k;
  g.alpha = s.params.alpha;
  g.deltaF = s.params.delta_f;
  g.contactModel = s.params.contactModel;
  g.torsionalFriction = g.contactModel == ClosureParameters::ContactModel::SoftFinger
    ? s.params.torsionalFriction
    : 0.0;
  res.grasps.push_back(std::move(g));
  tracer_.emit(SearchStage::Found, true, "grasp " + std::to_string(res.grasps.size()), site)
    .delta(ps.deltaPalm)
    .posture(fp.q)
    .contacts(contacts)
    .value(closure.epsilon);
  return true;
}

bool StyleSearch::collisionFree(Sampling& s, const Eigen::VectorXd& q,
  const std::vector<Contact>& contacts, const Eigen::Vector3d& dpp, EventSite site,
  SearchResult& res)
{
  CollisionReport rep;
  {
    StageTimer timer(res.timing.collisionMs);
    world_.setJointValues(q);
    CollisionCheckRequest creq;
    creq.objectExcludedLinks = s.objectExcluded;
    creq.stopAtFirst = true;
    rep = world_.checkRobot(creq);
  }
  if (rep.inCollision)
    ++res.rejections.collision;
  tracer_
    .emit(SearchStage::Collision, !rep.inCollision,
      !rep.inCollision      ? "collision free"
        : rep.pairs.empty() ? "collision"
                            : rep.pairs[0].first + " hits " + rep.pairs[0].second,
      site)
    .delta(dpp)
    .posture(q)
    .contacts(contacts);
  return !rep.inCollision;
}

bool StyleSearch::closureHolds(Sampling& s, const Eigen::VectorXd& q,
  const std::vector<Contact>& contacts, const Eigen::Vector3d& dpp, EventSite site,
  ClosureReport& closure, SearchResult& res)
{
  EllipsoidResult ell;
  {
    StageTimer timer(res.timing.ellipsoidMs);
    ell = ellipsoidTest(contacts, s.params, s.holding, res.rho);
  }
  tracer_.emit(SearchStage::Ellipsoid, ell.ok, ell.ok ? "n - f >= δ_f" : ell.reason, site)
    .delta(dpp)
    .posture(q)
    .contacts(contacts)
    .value(ell.value);
  if (!ell.ok)
    ++res.rejections.ellipsoid;
  if (!ell.ok && request_.prefilter == SearchRequest::Prefilter::Ellipsoid &&
    !request_.finalTestEveryCandidate)
    return false;
  {
    StageTimer timer(res.timing.finalMs);
    closure = evaluateClosure(contacts, s.finalParams);
  }
  const bool ok = closure.forceClosure && closure.holds;
  tracer_.emit(SearchStage::FinalTest, ok, closure.reason, site)
    .delta(dpp)
    .posture(q)
    .contacts(contacts)
    .value(closure.epsilon);
  if (!ok)
    ++res.rejections.qhull;
  return ok;
}

} // namespace graspbox
