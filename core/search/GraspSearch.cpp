#include "search/GraspSearch.h"

#include "closure/EllipsoidTest.h"
#include "collision/CollisionWorld.h"
#include "geometry/ConvexHull.h"
#include "geometry/ObjectSplitter.h"
#include "hand/FingerCloser.h"
#include "model/InverseKinematics.h"
#include "model/Kinematics.h"
#include "util/Error.h"
#include "util/Format.h"
#include "util/Log.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace graspbox
{

namespace
{

using Clock = std::chrono::steady_clock;

double msBetween(Clock::time_point a, Clock::time_point b)
{
  return std::chrono::duration<double, std::milli>(b - a).count();
}

/// Adds the elapsed time since `start` to `acc` when destroyed.
struct StageTimer
{
  double& acc;
  Clock::time_point start = Clock::now();
  ~StageTimer()
  {
    acc += msBetween(start, Clock::now());
  }
};

std::vector<int> independentOf(const RobotModel& robot, const std::vector<int>& variables)
{
  std::vector<int> out;
  for (int v : variables)
    if (!robot.joint(robot.variableJoint(v)).isMimic())
      out.push_back(v);
  return out;
}

/// The arm IK request that puts the palm at `target`, moving the arm's independent joints.
IkRequest palmIkRequest(const HandDescription& hand, const std::vector<int>& armVars,
  const Eigen::Isometry3d& target, int maxIterations, int restarts)
{
  IkRequest req;
  req.tipLink = hand.palmLinkIndex;
  req.target = target;
  req.variables = armVars;
  req.maxIterations = maxIterations;
  req.restarts = restarts;
  return req;
}

/// Extent of an oriented box (axes R, edges e) along unit direction u.
double extentAlong(const Eigen::Matrix3d& R, const Eigen::Vector3d& e, const Eigen::Vector3d& u)
{
  double s = 0.0;
  for (int j = 0; j < 3; ++j)
    s += std::abs(u.dot(R.col(j))) * e[j];
  return s;
}

} // namespace

const char* stageName(SearchStage stage)
{
  switch (stage)
  {
    case SearchStage::Style:
      return "style";
    case SearchStage::PalmPose:
      return "palm_pose";
    case SearchStage::PalmSample:
      return "palm_sample";
    case SearchStage::Finger:
      return "finger";
    case SearchStage::Collision:
      return "collision";
    case SearchStage::Ellipsoid:
      return "ellipsoid";
    case SearchStage::FinalTest:
      return "final_test";
    case SearchStage::Found:
      return "found";
  }
  return "?";
}

const char* statusName(SearchStatus status)
{
  switch (status)
  {
    case SearchStatus::Found:
      return "found";
    case SearchStatus::NoStyle:
      return "no_style";
    case SearchStatus::NoPalmPose:
      return "no_palm_pose";
    case SearchStatus::BudgetExhausted:
      return "budget_exhausted";
    case SearchStatus::Timeout:
      return "timeout";
  }
  return "?";
}

std::vector<PalmCandidate> nominalPalmCandidates(const RobotModel& robot,
  const HandDescription& hand, const GraspStyle& style, const ObjectModel& object,
  const ObjectConvexPolygon& ocp, int ocpIndex, const Eigen::VectorXd& seed, Random& rng)
{
  const Eigen::Matrix3d Rw = object.pose.linear() * ocp.R_o; // OCP axes in the world
  const Eigen::Vector3d pw = object.pose * ocp.p_o;          // OCP centre in the world
  const GraspRectangularConvex& grc = style.grc;
  const int ga = grc.approachAxis();
  const double gs = grc.approachSign();
  const int gb = (ga + 1) % 3, gc = (ga + 2) % 3;
  const Eigen::Isometry3d palmToGrc = grc.pose();
  const Eigen::Isometry3d grcToPalm = palmToGrc.inverse();
  const std::vector<int> armVars = independentOf(robot, hand.arm.variables);

  std::vector<PalmCandidate> out;
  for (int f = 0; f < 6; ++f)
  {
    const int a = f / 2;
    const double s = (f % 2 == 0) ? 1.0 : -1.0;
    const Eigen::Vector3d nf = s * Rw.col(a); // outward normal of the OCP face
    const Eigen::Vector3d faceCenter = pw + nf * (0.5 * ocp.e_o[a]);
    const int ob = (a + 1) % 3, oc = (a + 2) % 3;
    for (int k = 0; k < 4; ++k)
    {
      PalmCandidate c;
      c.ocp = ocpIndex;
      c.face = f;
      c.rotation = k;
      if (ocp.faceTouchesOther[f])
      {
        c.reason = "face touches another OCP";
        c.rejection = PalmCandidate::Rejection::TouchingFace;
        out.push_back(c);
        continue;
      }
      // GRC axes in the world: d_r (approach, ga) goes into the face; gb turns in quarter steps
      // over the face's two axes.
      const Eigen::Vector3d axisB = Rw.col(ob), axisC = Rw.col(oc);
      const Eigen::Vector3d dirB = k == 0 ? axisB
        : k == 1                          ? axisC
        : k == 2                          ? Eigen::Vector3d(-axisB)
                                          : Eigen::Vector3d(-axisC);
      Eigen::Matrix3d R;
      R.col(ga) = -nf * gs;
      R.col(gb) = dirB;
      R.col(gc) = R.col(ga).cross(R.col(gb));
      const double eB = (k % 2 == 0) ? ocp.e_o[ob] : ocp.e_o[oc];
      const double eC = (k % 2 == 0) ? ocp.e_o[oc] : ocp.e_o[ob];
      c.contains = grc.edges[gb] > eB && grc.edges[gc] > eC &&
        (style.type == GraspType::Fingertip || grc.edges[ga] > ocp.e_o[a]);
      c.grcPose.linear() = R;
      c.grcPose.translation() = pw;
      c.palmPose = c.grcPose * grcToPalm;
      Eigen::Isometry3d touch = c.grcPose;
      touch.translation() = faceCenter + nf * (0.5 * grc.edges[ga]);
      c.touchPalmPose = touch * grcToPalm;
      if (!c.contains)
      {
        c.reason = "GRC cannot contain the OCP in this rotation";
        c.rejection = PalmCandidate::Rejection::Containment;
        out.push_back(c);
        continue;
      }
      const IkRequest req = palmIkRequest(hand, armVars, c.palmPose, 150, 4);
      const IkResult ik = solveIk(robot, seed, req, rng);
      c.ikSolved = ik.success;
      c.q = ik.q;
      if (!ik.success)
      {
        c.reason =
          "arm IK has no solution (position error " + formatNumber(ik.positionError) + " m)";
        c.rejection = PalmCandidate::Rejection::ArmIk;
        c.ikError = ik.positionError;
      }
      else
      {
        double w = 0.0;
        for (int v : hand.arm.wristVariables)
          w += c.q[v] * c.q[v];
        c.wristNorm = std::sqrt(w);
      }
      out.push_back(c);
    }
  }
  return out;
}

std::vector<ObjectConvexPolygon> objectOcps(const ObjectModel& object)
{
  return object.splitPlanes.empty() ? splitAutomatically(object.mesh)
                                    : splitByPlanes(object.mesh, object.splitPlanes);
}

std::vector<Mesh> objectConvexPieces(
  const ObjectModel& object, const std::vector<ObjectConvexPolygon>& ocps)
{
  std::vector<Mesh> pieces;
  for (const ObjectConvexPolygon& o : ocps)
  {
    std::vector<Eigen::Vector3d> pts;
    for (int t : o.triangles)
      for (int i = 0; i < 3; ++i)
        pts.push_back(object.mesh.vertices[object.mesh.triangles[t][i]]);
    try
    {
      pieces.push_back(convexHull(pts));
    }
    catch (const Error& e)
    {
      log::info(std::string("convex piece skipped: ") + e.what());
    }
  }
  return pieces;
}

SearchResult searchGrasp(const SearchProblem& problem, const SearchRequest& request)
{
  const auto t0 = Clock::now();
  if (!problem.robot || !problem.hand || !problem.object || !problem.world)
    throw InvalidArgument(
      "grasp search: robot, hand description, object and collision world are required");
  if (request.maxSamples < 1 || request.samplesPerCandidate < 1 || request.count < 1 ||
    request.fingerTries < 1)
    throw InvalidArgument("grasp search: sample budgets and count must be >= 1");
  if (!(request.contactTolerance > 0.0) || !(request.fingerOffsetRange >= 0.0))
    throw InvalidArgument("grasp search: contact tolerance must be > 0 and offset ranges >= 0");
  const RobotModel& robot = *problem.robot;
  const HandDescription& hand = *problem.hand;
  const ObjectModel& object = *problem.object;
  CollisionWorld& world = *problem.world;
  if (problem.start.size() != robot.dof())
    throw InvalidArgument("grasp search: start posture has the wrong size");
  if (!(object.mass > 0.0))
    throw InvalidArgument("grasp search: the object's mass must be > 0 kg");

  SearchResult res;
  SearchTrace* trace = request.trace;
  Random rng(request.seed);
  auto emit = [&](SearchStage stage, bool ok, std::string reason, int sample, int candidate,
                int finger, const Eigen::Vector3d& delta, const Eigen::VectorXd* q,
                const std::vector<Contact>* contacts, double value)
  {
    if (!trace)
      return;
    SearchEvent e;
    e.stage = stage;
    e.ok = ok;
    e.reason = std::move(reason);
    e.sample = sample;
    e.candidate = candidate;
    e.finger = finger;
    e.delta = delta;
    if (q)
      e.q = *q;
    if (contacts)
      e.contacts = *contacts;
    e.value = value;
    e.timeMs = msBetween(t0, Clock::now());
    trace->push_back(std::move(e));
  };

  // OCPs, solid properties.
  {
    StageTimer timer{ res.timing.ocpMs };
    if (problem.worldHasObject && problem.ocps.empty())
      throw InvalidArgument("grasp search: worldHasObject needs the OCPs it was prepared with");
    res.ocps = problem.ocps.empty() ? objectOcps(object) : problem.ocps;
    const Mesh worldMesh = object.mesh.transformed(object.pose);
    res.centerOfMass = computeMassProperties(worldMesh).centerOfMass;
    for (const auto& v : worldMesh.vertices)
      res.rho = std::max(res.rho, (v - res.centerOfMass).norm());
  }

  // Style selection (eq. 1).
  {
    StageTimer timer{ res.timing.styleMs };
    res.selection = selectStyle(hand, res.ocps, object.mass, request.style);
    for (const StyleVerdict& v : res.selection.verdicts)
      if (!v.kept)
        ++res.rejections.style;
  }
  if (res.selection.selected < 0)
  {
    res.status = SearchStatus::NoStyle;
    emit(SearchStage::Style, false, "no grasp style fits the object", -1, -1, -1,
      Eigen::Vector3d::Zero(), nullptr, nullptr, 0.0);
    res.timing.totalMs = msBetween(t0, Clock::now());
    return res;
  }
  const StyleVerdict& chosen = res.selection.verdicts[res.selection.selected];
  const GraspStyle& style = *hand.style(chosen.styleId);
  res.styleId = style.id;
  const int ocpIndex = chosen.bestOcp;
  const ObjectConvexPolygon& ocp = res.ocps[ocpIndex];
  emit(SearchStage::Style, true,
    "style " + std::to_string(style.id) + " on OCP " + std::to_string(ocpIndex), -1, -1, -1,
    Eigen::Vector3d::Zero(), nullptr, nullptr, chosen.score);

  // The convex model of the object for the search's distance queries: the convex hull of each
  // OCP region's surface (the real mesh is used once a finger reaches a hull).
  if (!problem.worldHasObject)
  {
    StageTimer timer{ res.timing.ocpMs };
    world.setObject(object.mesh,
      request.useConvexPieces ? objectConvexPieces(object, res.ocps) : std::vector<Mesh>{},
      object.pose);
  }

  // Nominal palm poses (Fig. 5), smallest wrist norm first.
  Eigen::VectorXd seed = applyPosture(robot, problem.start, style.referencePosture);
  {
    StageTimer timer{ res.timing.palmPoseMs };
    std::vector<PalmCandidate> cands =
      nominalPalmCandidates(robot, hand, style, object, ocp, ocpIndex, seed, rng);
    CollisionCheckRequest envOnly;
    envOnly.object = false;
    envOnly.stopAtFirst = true;
    for (PalmCandidate& c : cands)
    {
      if (!c.ikSolved)
        continue;
      world.setJointValues(c.q);
      const CollisionReport rep = world.checkRobot(envOnly);
      if (rep.inCollision)
      {
        c.ikSolved = false;
        c.rejection = PalmCandidate::Rejection::Collision;
        if (!rep.pairs.empty())
          c.collisionPair = rep.pairs[0];
        c.reason = "robot hits " +
          (rep.pairs.empty() ? std::string("the environment")
                             : rep.pairs[0].first + " - " + rep.pairs[0].second) +
          " at the nominal pose";
      }
    }
    std::stable_sort(cands.begin(), cands.end(),
      [](const PalmCandidate& a, const PalmCandidate& b)
      {
        if (a.ikSolved != b.ikSolved)
          return a.ikSolved;
        return a.ikSolved && a.wristNorm < b.wristNorm;
      });
    res.palmCandidates = std::move(cands);
  }
  int usable = 0;
  for (int i = 0; i < static_cast<int>(res.palmCandidates.size()); ++i)
  {
    const PalmCandidate& c = res.palmCandidates[i];
    if (c.ikSolved)
      ++usable;
    else
      ++res.rejections.palmPose;
    emit(SearchStage::PalmPose, c.ikSolved,
      c.ikSolved ? "wrist norm " + formatNumber(c.wristNorm) : c.reason, -1, i, -1,
      Eigen::Vector3d::Zero(), c.ikSolved ? &c.q : nullptr, nullptr, c.wristNorm);
  }
  if (usable == 0)
  {
    res.status = SearchStatus::NoPalmPose;
    res.timing.totalMs = msBetween(t0, Clock::now());
    return res;
  }

  const std::vector<int> armVars = independentOf(robot, hand.arm.variables);
  const bool usePalm = request.palmContact && style.type == GraspType::Enveloping;
  std::vector<int> excluded;
  if (usePalm)
    excluded.push_back(hand.palmLinkIndex);
  for (const StyleFinger& sf : style.fingers)
    excluded.insert(excluded.end(), sf.contactLinkIndices.begin(), sf.contactLinkIndices.end());
  const Eigen::Isometry3d grcToPalm = style.grc.pose().inverse();
  const Eigen::VectorXd openQ = applyPosture(robot, problem.start, hand.openPostureOf(style));
  ClosureParameters params = request.closure;
  params.mass = object.mass;
  params.centerOfMass = res.centerOfMass;
  params.rho = res.rho;
  const Wrench wHold = holdingWrench(params);
  // The final test stops at its first failing stage (the hold LP before force closure): same
  // verdicts, and a rejected sample's epsilon is not needed. The benchmark baseline
  // (finalTestEveryCandidate) evaluates everything on every candidate.
  ClosureParameters finalParams = params;
  finalParams.stopAtFirstFailure = !request.finalTestEveryCandidate;

  res.status = SearchStatus::BudgetExhausted;
  bool stop = false;
  for (int ci = 0; ci < usable && !stop; ++ci)
  {
    const PalmCandidate& cand = res.palmCandidates[ci];
    // Half ranges of Δp_p per GRC axis: the room the OCP has inside the GRC, but no more than a
    // quarter of the OCP's own extent (so the palm stays over the middle of its region and does
    // not slide onto the neighbouring ones), and at least minPalmRange.
    Eigen::Vector3d half;
    const Eigen::Matrix3d Rw = object.pose.linear() * ocp.R_o;
    for (int i = 0; i < 3; ++i)
    {
      const double extent = extentAlong(Rw, ocp.e_o, cand.grcPose.linear().col(i));
      half[i] = std::max(
        request.minPalmRange, std::min(0.5 * (style.grc.edges[i] - extent), 0.25 * extent));
    }
    for (int s = 0; s < request.samplesPerCandidate && !stop; ++s)
    {
      if (res.samples >= request.maxSamples)
      {
        stop = true;
        break;
      }
      if (msBetween(t0, Clock::now()) > request.timeBudgetMs ||
        (request.cancelled && request.cancelled()))
      {
        res.status = SearchStatus::Timeout;
        stop = true;
        break;
      }
      const int sample = res.samples++;
      // Δp_p: the OCP's position w.r.t. its nominal one, in the GRC frame.
      const Eigen::Vector3d dpp = rng.uniformInBox(half);
      Eigen::Isometry3d grcPose = cand.grcPose;
      grcPose.translation() -= grcPose.linear() * dpp;
      Eigen::Isometry3d palmPose = grcPose * grcToPalm;
      Eigen::VectorXd q;
      {
        StageTimer timer{ res.timing.ikMs };
        const IkResult ik =
          solveIk(robot, cand.q, palmIkRequest(hand, armVars, palmPose, 60, 1), rng);
        if (!ik.success)
        {
          ++res.rejections.ik;
          emit(SearchStage::PalmSample, false, "arm IK failed", sample, ci, -1, dpp, nullptr,
            nullptr, 0.0);
          continue;
        }
        q = ik.q;
      }
      // Enveloping styles: bring the palm onto the object along the approach (a palm contact).
      std::optional<Contact> palmContact;
      if (usePalm)
      {
        StageTimer timer{ res.timing.ikMs };
        const Eigen::Vector3d dWorld = (grcPose.linear() * style.grc.approach).normalized();
        DistanceRequest exactReq;
        exactReq.useConvexPieces = false;
        bool ok = true;
        for (int it = 0; it < 4 && ok; ++it)
        {
          world.setJointValues(q);
          const DistanceResult d = world.linkObjectDistance(hand.palmLinkIndex, exactReq);
          if (!d.valid() || !(d.distance > 0.0))
          {
            ok = false;
            break;
          }
          if (d.distance <= request.contactTolerance)
          {
            Contact c;
            c.position = d.pointOnObject;
            c.normal = -d.objectNormal;
            c.link = hand.palmLinkIndex;
            palmContact = c;
            break;
          }
          // Move by the gap along d_r, less half the tolerance (the gap is measured along the
          // nearest direction, which is no longer than the gap along d_r).
          palmPose.translation() += dWorld * (d.distance - 0.5 * request.contactTolerance);
          const IkResult ik = solveIk(robot, q, palmIkRequest(hand, armVars, palmPose, 40, 0), rng);
          if (!ik.success)
            ok = false;
          else
            q = ik.q;
        }
        if (!palmContact)
        {
          ++res.rejections.ik;
          emit(SearchStage::PalmSample, false, "palm could not be brought onto the object", sample,
            ci, -1, dpp, &q, nullptr, 0.0);
          continue;
        }
      }
      emit(SearchStage::PalmSample, true,
        palmContact ? "arm IK solved, palm on the object" : "arm IK solved", sample, ci, -1, dpp,
        &q, nullptr, 0.0);

      // Fingers: sample Δp_i, finger IK, close until contact.
      std::vector<Contact> contacts;
      std::vector<Eigen::Vector3d> dpis;
      bool fingersOk = true;
      {
        StageTimer timer{ res.timing.fingerMs };
        const std::vector<Eigen::Isometry3d> poses = forwardKinematics(robot, q);
        const Eigen::Matrix3d palmR = poses[hand.palmLinkIndex].linear();
        for (int fi = 0; fi < static_cast<int>(style.fingers.size()) && fingersOk; ++fi)
        {
          const StyleFinger& sf = style.fingers[fi];
          const FingerDescription& fd = hand.fingers[sf.fingerIndex];
          const int tip = sf.contactLinkIndices.front();
          const Eigen::Vector3d nominalTip = forwardKinematics(robot, q)[tip].translation();
          const std::vector<int> fingerVars = independentOf(robot, fd.variables);
          bool found = false;
          std::string why = "no Δp_i gave a contact";
          for (int t = 0; t < request.fingerTries && !found; ++t)
          {
            const Eigen::Vector3d dpi =
              rng.uniformInBox(Eigen::Vector3d::Constant(request.fingerOffsetRange));
            IkRequest req;
            req.tipLink = tip;
            req.target = Eigen::Isometry3d::Identity();
            req.target.translation() = nominalTip + palmR * dpi;
            req.variables = fingerVars;
            req.positionOnly = true;
            req.maxIterations = 60;
            req.restarts = 0;
            req.positionTolerance = 2e-3;
            const IkResult ik = solveIk(robot, q, req, rng);
            if (!ik.success)
            {
              why = "finger IK failed";
              emit(SearchStage::Finger, false, why, sample, ci, fi, dpi, nullptr, &contacts, 0.0);
              continue;
            }
            CloseRequest close;
            close.closingVariable = sf.closingVariable;
            close.closingSign = sf.closingSign;
            close.contactLinks = sf.contactLinkIndices;
            close.contactTolerance = request.contactTolerance;
            close.useConvexPieces = request.useConvexPieces && world.objectPieceCount() > 0;
            close.openPosture = openQ;
            close.fingerVariables = fingerVars;
            for (int j : fd.jointIndices)
            {
              const int l = robot.joint(j).childLink;
              if (std::find(sf.contactLinkIndices.begin(), sf.contactLinkIndices.end(), l) ==
                sf.contactLinkIndices.end())
                close.fingerLinks.push_back(l);
            }
            const CloseResult cr = closeFinger(robot, world, ik.q, close);
            if (!cr.contact)
            {
              why = cr.reason;
              emit(
                SearchStage::Finger, false, cr.reason, sample, ci, fi, dpi, &cr.q, &contacts, 0.0);
              continue;
            }
            // The finger's other links must stay clear of the object (only the contact links
            // are taken as contacts); try the next Δp_i otherwise.
            std::string hit;
            for (int j : fd.jointIndices)
            {
              const int l = robot.joint(j).childLink;
              if (std::find(sf.contactLinkIndices.begin(), sf.contactLinkIndices.end(), l) ==
                  sf.contactLinkIndices.end() &&
                world.linkCollidesObject(l))
              {
                hit = robot.link(l).name;
                break;
              }
            }
            if (!hit.empty())
            {
              why = hit + " hits the object";
              emit(SearchStage::Finger, false, why, sample, ci, fi, dpi, &cr.q, &contacts, 0.0);
              continue;
            }
            q = cr.q;
            Contact c;
            c.position = cr.distance.pointOnObject;
            c.normal = -cr.distance.objectNormal;
            c.link = cr.link;
            contacts.push_back(c);
            dpis.push_back(dpi);
            found = true;
            emit(SearchStage::Finger, true, "contact on " + robot.link(cr.link).name, sample, ci,
              fi, dpi, &q, &contacts, cr.distance.distance);
          }
          if (!found)
            fingersOk = false;
        }
      }
      if (!fingersOk)
      {
        ++res.rejections.finger;
        continue;
      }
      if (palmContact)
        contacts.push_back(*palmContact);

      // Collision of the whole robot (contact links may touch the object).
      {
        StageTimer timer{ res.timing.collisionMs };
        world.setJointValues(q);
        CollisionCheckRequest creq;
        creq.objectExcludedLinks = excluded;
        creq.stopAtFirst = true;
        const CollisionReport rep = world.checkRobot(creq);
        if (rep.inCollision)
        {
          ++res.rejections.collision;
          emit(SearchStage::Collision, false,
            rep.pairs.empty() ? "collision" : rep.pairs[0].first + " hits " + rep.pairs[0].second,
            sample, ci, -1, dpp, &q, &contacts, 0.0);
          continue;
        }
      }
      emit(SearchStage::Collision, true, "collision free", sample, ci, -1, dpp, &q, &contacts, 0.0);

      // Quick test (eq. 3), then the final test (eq. 4-5).
      EllipsoidResult ell;
      {
        StageTimer timer{ res.timing.ellipsoidMs };
        ell = ellipsoidTest(contacts, params, wHold, res.rho);
      }
      emit(SearchStage::Ellipsoid, ell.ok, ell.ok ? "n - f >= δ_f" : ell.reason, sample, ci, -1,
        dpp, &q, &contacts, ell.value);
      if (!ell.ok)
        ++res.rejections.ellipsoid;
      if (!ell.ok && request.prefilter == SearchRequest::Prefilter::Ellipsoid &&
        !request.finalTestEveryCandidate)
        continue;
      ClosureReport closure;
      {
        StageTimer timer{ res.timing.finalMs };
        closure = evaluateClosure(contacts, finalParams);
      }
      const bool ok = closure.forceClosure && closure.holds;
      emit(SearchStage::FinalTest, ok, closure.reason, sample, ci, -1, dpp, &q, &contacts,
        closure.epsilon);
      if (!ok)
      {
        ++res.rejections.qhull;
        continue;
      }
      Grasp g;
      g.styleId = style.id;
      g.candidate = ci;
      g.ocp = cand.ocp;
      g.face = cand.face;
      g.rotation = cand.rotation;
      g.sample = sample;
      g.deltaPalm = dpp;
      g.deltaFingers = dpis;
      g.palmPose = palmPose;
      Eigen::Isometry3d touch = cand.touchPalmPose;
      // The intermediate goal moves with the sampled palm offset: same face contact, same Δp_p.
      touch.translation() += palmPose.translation() - cand.palmPose.translation();
      g.touchPalmPose = touch;
      g.q = q;
      g.contacts = contacts;
      g.closure = closure;
      res.grasps.push_back(std::move(g));
      emit(SearchStage::Found, true, "grasp " + std::to_string(res.grasps.size()), sample, ci, -1,
        dpp, &q, &contacts, closure.epsilon);
      if (static_cast<int>(res.grasps.size()) >= request.count)
        stop = true;
    }
  }
  std::stable_sort(res.grasps.begin(), res.grasps.end(),
    [](const Grasp& a, const Grasp& b) { return a.closure.epsilon > b.closure.epsilon; });
  if (!res.grasps.empty())
    res.status = SearchStatus::Found;
  res.timing.totalMs = msBetween(t0, Clock::now());
  return res;
}

} // namespace graspbox
