// Palm candidates beyond the paper's (search/PalmCandidates.h, docs/search.md "Palm candidates"):
// slid, tilted and raised variants of the nominal poses, checked with the OCP's corners put into
// the GRC's frame by hand, and the paper's candidates kept first so that the paper's grasps stay
// the same.
#include "../bench/MeshDistance.h"
#include "BoundedRequests.h"
#include "TestSupport.h"
#include "collision/CollisionWorld.h"
#include "model/Kinematics.h"
#include "planner/GraspPlanner.h"
#include "planner/Workspace.h"
#include "search/MissReport.h"
#include "search/PalmCandidates.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

using namespace graspbox;

namespace
{

Workspace phone()
{
  return test::builtInSceneWith("cellular_phone.object.yaml");
}

/// The OCP's eight corners in the world.
std::vector<Eigen::Vector3d> corners(const ObjectModel& object, const ObjectConvexPolygon& o)
{
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < 8; ++i)
  {
    Eigen::Vector3d local;
    for (int a = 0; a < 3; ++a)
      local[a] = ((i >> a) & 1 ? 0.5 : -0.5) * o.e_o[a];
    out.push_back(object.pose * (o.p_o + o.R_o * local));
  }
  return out;
}

} // namespace

TEST(PalmCandidates, VariantsContainTheOcpSlideUpAndTiltTheApproachDown)
{
  const Workspace ws = phone();
  const GraspStyle& style = *ws.hand->style(221);
  const std::vector<ObjectConvexPolygon> ocps = objectOcps(*ws.object);
  Random rng(1);
  const std::vector<PalmCandidate> centred = nominalPalmCandidates(
    *ws.robot, *ws.hand, style, *ws.object, ocps[0], 0, ws.initialPosture, rng);
  Random vrng(2);
  const double tilt = 0.35;
  const std::vector<PalmCandidate> variants = palmCandidateVariants(*ws.robot, *ws.hand, style,
    *ws.object, ocps[0], centred, ws.initialPosture, vrng, { 150, 4 }, tilt);
  ASSERT_FALSE(variants.empty());
  const int ga = style.grc.approachAxis();
  int slid = 0, tilted = 0;
  for (const PalmCandidate& v : variants)
  {
    // Its centred original: same face and rotation.
    const PalmCandidate* c = nullptr;
    for (const PalmCandidate& k : centred)
      if (k.face == v.face && k.rotation == v.rotation)
        c = &k;
    ASSERT_NE(c, nullptr);
    // Containment by hand: every corner inside the GRC box across d_r (a fingertip style).
    bool inside = true;
    for (const Eigen::Vector3d& p : corners(*ws.object, ocps[0]))
    {
      const Eigen::Vector3d g = v.grcPose.inverse() * p;
      for (int a = 0; a < 3; ++a)
        if (a != ga && std::abs(g[a]) > 0.5 * style.grc.edges[a] + 1e-12)
          inside = false;
    }
    EXPECT_EQ(v.contains, inside) << "face " << v.face << " rotation " << v.rotation;
    const Eigen::Vector3d dv = v.grcPose.linear().col(ga) * style.grc.approachSign();
    const Eigen::Vector3d dc = c->grcPose.linear().col(ga) * style.grc.approachSign();
    if (v.variant == PalmCandidate::Variant::Slid)
    {
      ++slid;
      // Same orientation, moved straight up the face by half the room left above the OCP.
      EXPECT_TRUE(v.grcPose.linear().isApprox(c->grcPose.linear(), 1e-12));
      const Eigen::Vector3d shift = v.grcPose.translation() - c->grcPose.translation();
      EXPECT_GT(shift.z(), 0.0);
      EXPECT_NEAR(shift.dot(dc), 0.0, 1e-12);
    }
    else
    {
      ASSERT_EQ(v.variant, PalmCandidate::Variant::Tilted);
      ++tilted;
      EXPECT_NEAR(std::acos(std::clamp(dv.dot(dc), -1.0, 1.0)), tilt, 1e-9);
      EXPECT_LT(dv.z(), dc.z()); // the palm comes more from above
      EXPECT_TRUE(v.grcPose.translation().isApprox(c->grcPose.translation(), 1e-12));
    }
    if (v.ikSolved)
      EXPECT_LT(
        (linkPose(*ws.robot, v.q, ws.hand->palmLinkIndex).translation() - v.palmPose.translation())
          .norm(),
        1e-3);
  }
  EXPECT_GT(slid, 0);
  EXPECT_GT(tilted, 0);
}

TEST(PalmCandidates, ThePapersCandidatesComeFirstAndItsGraspsStayTheSame)
{
  const Workspace ws = phone();
  for (std::uint64_t seed = 1; seed <= 3; ++seed)
  {
    PlanRequest paper = test::testPlanRequest(), extended = test::testPlanRequest();
    paper.search.seed = extended.search.seed = seed;
    paper.search.palmCandidates = SearchRequest::PalmCandidates::Paper;
    const PlanResult a = test::planGraspBounded(ws, paper);
    const PlanResult b = test::planGraspBounded(ws, extended);
    for (const PalmCandidate& c : a.search.palmCandidates)
      EXPECT_EQ(c.variant, PalmCandidate::Variant::Centred);
    EXPECT_GT(b.search.palmCandidates.size(), a.search.palmCandidates.size());
    ASSERT_TRUE(a.search.found() && b.search.found());
    EXPECT_EQ(a.search.grasps.front().q, b.search.grasps.front().q) << "seed " << seed;
    EXPECT_EQ(a.search.grasps.front().sample, b.search.grasps.front().sample);
    // The usable centred candidates lead the extended list, in the paper's order.
    std::size_t k = 0;
    for (const PalmCandidate& c : a.search.palmCandidates)
      if (c.ikSolved)
      {
        ASSERT_LT(k, b.search.palmCandidates.size());
        EXPECT_EQ(b.search.palmCandidates[k].variant, PalmCandidate::Variant::Centred);
        EXPECT_TRUE(b.search.palmCandidates[k].palmPose.isApprox(c.palmPose, 1e-12));
        ++k;
      }
  }
}

TEST(PalmCandidates, AContainmentMissNamesTheGrcEdgeThatFallsShortest)
{
  // Every nominal candidate of every built-in style on the phone, checked against the OCP's
  // corners put into the GRC's frame by hand: the extent each GRC edge must exceed, and for a
  // containment miss the edge with the largest shortfall.
  const Workspace ws = phone();
  const std::vector<ObjectConvexPolygon> ocps = objectOcps(*ws.object);
  int misses = 0, held = 0;
  for (const GraspStyle& style : ws.hand->styles)
  {
    Random rng(1);
    const std::vector<PalmCandidate> cands = nominalPalmCandidates(
      *ws.robot, *ws.hand, style, *ws.object, ocps[0], 0, ws.initialPosture, rng);
    const int ga = style.grc.approachAxis();
    for (const PalmCandidate& c : cands)
    {
      if (c.rejection == PalmCandidate::Rejection::TouchingFace)
        continue;
      double worst = -1e9, worstEdge = 0.0, worstExtent = 0.0;
      bool fits = true;
      for (int i = 0; i < 3; ++i)
      {
        if (i == ga && style.type == GraspType::Fingertip)
          continue; // a fingertip GRC need not hold the OCP's depth
        double lo = 1e9, hi = -1e9;
        for (const Eigen::Vector3d& p : corners(*ws.object, ocps[0]))
        {
          const double q = c.grcPose.linear().col(i).dot(p - c.grcPose.translation());
          lo = std::min(lo, q);
          hi = std::max(hi, q);
        }
        const double need = hi - lo;
        fits = fits && style.grc.edges[i] > need + 1e-12;
        if (need - style.grc.edges[i] > worst)
        {
          worst = need - style.grc.edges[i];
          worstEdge = style.grc.edges[i];
          worstExtent = need;
        }
      }
      EXPECT_EQ(c.contains, fits) << "style " << style.id;
      if (c.rejection != PalmCandidate::Rejection::Containment)
      {
        held += fits ? 1 : 0;
        continue;
      }
      ++misses;
      EXPECT_EQ(c.grcEdge, worstEdge) << "style " << style.id;
      EXPECT_NEAR(c.ocpExtent, worstExtent, 1e-12) << "style " << style.id;
    }
  }
  // The phone (0.1 x 0.045 x 0.0125 m) fits some styles' GRCs in some rotations only.
  EXPECT_GT(misses, 0);
  EXPECT_GT(held, 0);
}

namespace
{

/// A reachable candidate at the workspace's initial posture whose GRC frame turns the approach
/// axis onto `approach` (world), with wrist norm `wrist`.
PalmCandidate candidateApproaching(
  const Workspace& ws, const GraspStyle& style, const Eigen::Vector3d& approach, double wrist)
{
  PalmCandidate c;
  c.styleId = style.id;
  c.ikSolved = true;
  c.q = ws.initialPosture;
  c.wristNorm = wrist;
  const Eigen::Vector3d axis =
    Eigen::Vector3d::Unit(style.grc.approachAxis()) * style.grc.approachSign();
  c.grcPose.linear() =
    Eigen::Quaterniond::FromTwoVectors(axis, approach.normalized()).toRotationMatrix();
  return c;
}

} // namespace

TEST(PalmCandidates, TheScoreAddsClearanceAndApproachTermsWorkedByHand)
{
  const Workspace ws = phone();
  const GraspStyle& style = ws.hand->styles.front();
  const RobotModel& robot = *ws.robot;
  // Independent of the scoring code: the hand's lowest link frame by linkPose, the object's
  // lowest vertex, the base link at the neutral posture, the object's bounds centre.
  double lowest = 1e9;
  for (int l : ws.hand->handLinks(robot))
    lowest = std::min(lowest, linkPose(robot, ws.initialPosture, l).translation().z());
  double bottom = 1e9;
  for (const Eigen::Vector3d& v : ws.object->mesh.vertices)
    bottom = std::min(bottom, (ws.object->pose * v).z());
  const double clearance = lowest - bottom;
  const double clearanceTerm = 2.0 * std::max(0.0, 1.0 - clearance / 0.05);
  Eigen::Vector3d u = ws.object->pose * ws.object->mesh.bounds().center() -
    linkPose(robot, robot.neutral(), ws.hand->arm.baseLinkIndex).translation();
  u.z() = 0.0;
  u.normalize();
  const Eigen::Vector3d side = Eigen::Vector3d::UnitZ().cross(u);
  std::vector<PalmCandidate> c = { candidateApproaching(ws, style, u, 0.3),
    candidateApproaching(ws, style, -u, 0.3), candidateApproaching(ws, style, side, 0.3),
    candidateApproaching(ws, style, -Eigen::Vector3d::UnitZ(), 0.3),
    candidateApproaching(ws, style, u + Eigen::Vector3d(0, 0, -1), 0.3) };
  c.push_back(c.front());
  c.back().ikSolved = false; // not reachable: not scored
  PalmScoring scoring;
  scorePalmCandidates(robot, *ws.hand, style, *ws.object, c, scoring);
  for (int i = 0; i < 5; ++i)
  {
    EXPECT_NEAR(c[i].clearance, clearance, 1e-12);
    EXPECT_NEAR(c[i].score, 0.3 + clearanceTerm, 1e-12) << i; // no approach term unless asked
  }
  EXPECT_EQ(c[5].score, 0.0);
  scoring.approachFromBase = true;
  scorePalmCandidates(robot, *ws.hand, style, *ws.object, c, scoring);
  // 1 - a_h . u: from the base side 0, from the far side 2, from beside 1, from above 1 (no
  // horizontal part), tilted down from the base side 0 (its horizontal part is u).
  const double expected[] = { 0.0, 2.0, 1.0, 1.0, 0.0 };
  for (int i = 0; i < 5; ++i)
    EXPECT_NEAR(c[i].score, 0.3 + clearanceTerm + expected[i], 1e-9) << i;
  // A larger margin raises the clearance term by the formula.
  scoring.clearanceMargin = 10.0;
  scoring.approachFromBase = false;
  scorePalmCandidates(robot, *ws.hand, style, *ws.object, c, scoring);
  EXPECT_NEAR(c[0].score, 0.3 + 2.0 * std::max(0.0, 1.0 - clearance / 10.0), 1e-12);
}

TEST(PalmCandidates, RankingByScoreOrdersEveryUsableCandidateByItsScore)
{
  const Workspace ws = phone();
  const GraspStyle& style = ws.hand->styles.front();
  auto world = makeCollisionWorld(ws, false);
  std::vector<PalmCandidate> c;
  const double scores[] = { 0.9, 0.2, 0.5, 0.2 };
  for (double s : scores)
  {
    c.push_back(candidateApproaching(ws, style, Eigen::Vector3d::UnitX(), 1.0 - s));
    c.back().score = s;
    c.back().variant =
      c.size() % 2 ? PalmCandidate::Variant::Tilted : PalmCandidate::Variant::Centred;
  }
  c.push_back(c.front());
  c.back().ikSolved = false;
  for (std::size_t i = 0; i < c.size(); ++i)
    c[i].ocp = static_cast<int>(i); // a marker
  std::vector<PalmCandidate> byWrist = c, byScore = c;
  auto order = [](const std::vector<PalmCandidate>& v)
  {
    std::vector<int> o;
    for (const PalmCandidate& x : v)
      o.push_back(x.ocp);
    return o;
  };
  ASSERT_EQ(rankPalmCandidates(*world, byScore, -1, true), 4);
  // Lowest score first (0.2, 0.2, 0.5, 0.9), equal scores in their order, the unreachable last.
  EXPECT_EQ(order(byScore), (std::vector<int>{ 1, 3, 2, 0, 4 }));
  // The paper's rule: the centred candidates (1, 3: wrist norm 0.8 each) first, then the tilted
  // ones by wrist norm (0: 0.1, 2: 0.5).
  ASSERT_EQ(rankPalmCandidates(*world, byWrist, -1, false), 4);
  EXPECT_EQ(order(byWrist), (std::vector<int>{ 1, 3, 0, 2, 4 }));
}

TEST(PalmCandidates, AFlatObjectOnTheTableIsGraspedFromAboveByARaisedGrc)
{
  // The YCB gelatin box (0.089 x 0.073 x 0.030 m, a 16k-triangle scan without a pose) put at rest
  // on the table (top at z = 0.75, resources/scenes/table.urdf) under the free-floating Allegro.
  // The tripod's GRC is 0.07 m deep: centred on the box, its far face lies 2 cm inside the table
  // and so do the fingertips of every approach from above. The raised twin of each such pose has
  // its far face on the table top and is usable; a grasp from one of them passes both tests.
  WorkspaceRequest wr;
  wr.sceneFile = test::resources() + "/scenes/allegro_floating.scene.yaml";
  wr.objectFile = test::sourceDir() + "/tests/data/ycb/ycb/gelatin_box.urdf";
  const Workspace ws = loadWorkspace(wr);
  PlanRequest request = test::testPlanRequest();
  request.search.maxSamples = 100;
  request.search.style = 221;
  const PlanResult r = test::planGraspBounded(ws, request);
  const GraspStyle& style = *ws.hand->style(221);
  const int ga = style.grc.approachAxis();
  int fromAbove = 0;
  for (const PalmCandidate& c : r.search.palmCandidates)
  {
    const Eigen::Vector3d dr = c.grcPose.linear().col(ga) * style.grc.approachSign();
    if (c.variant != PalmCandidate::Variant::Centred || !c.contains || dr.z() > -0.9)
      continue;
    ++fromAbove;
    EXPECT_EQ(c.rejection, PalmCandidate::Rejection::Collision);
    EXPECT_EQ(c.collisionPair.second, "table/table") << c.collisionPair.first;
    const PalmCandidate* twin = nullptr;
    for (const PalmCandidate& v : r.search.palmCandidates)
      if (v.variant == PalmCandidate::Variant::Raised && v.face == c.face &&
        v.rotation == c.rotation)
        twin = &v;
    ASSERT_NE(twin, nullptr) << "face " << c.face << " rotation " << c.rotation;
    EXPECT_EQ(twin->rejection, PalmCandidate::Rejection::None) << twin->reason;
    // Same orientation, backed off along d_r until the GRC's far face is level with the OCP's
    // farthest corner along d_r (the corners by hand), which the rest put on the table top.
    EXPECT_TRUE(twin->grcPose.linear().isApprox(c.grcPose.linear(), 1e-12));
    double farthest = -1e9;
    for (const Eigen::Vector3d& p : corners(*ws.object, r.search.ocps[c.ocp]))
      farthest = std::max(farthest, dr.dot(p));
    const double farFace = dr.dot(twin->grcPose.translation()) + 0.5 * style.grc.edges[ga];
    EXPECT_NEAR(farFace, farthest, 1e-12);
    EXPECT_NEAR(twin->grcPose.translation().z() - 0.5 * style.grc.edges[ga], 0.75, 3e-3);
    EXPECT_LT(dr.dot(twin->grcPose.translation() - c.grcPose.translation()), -0.015);
  }
  EXPECT_EQ(fromAbove, 4); // the top face: the box fits the GRC's face in every rotation
  ASSERT_TRUE(r.search.found()) << whyNoGrasp(r.search);
  const Grasp& g = r.search.grasps.front();
  EXPECT_EQ(r.search.palmCandidates[g.candidate].variant, PalmCandidate::Variant::Raised);
  EXPECT_TRUE(g.closure.forceClosure && g.closure.holds);
  for (const Contact& c : g.contacts)
    EXPECT_LT(bench::distanceToMesh(*ws.object, c.position), 2e-3) << ws.robot->link(c.link).name;
}

TEST(PalmCandidates, TheYcbCrackerBoxIsHeldAcrossItsThicknessByAStyleAtItsEnd)
{
  // The YCB cracker box (0.214 x 0.164 x 0.072 m, 0.411 kg, a 16k-triangle scan without a pose,
  // put at rest standing on the table by core) under the free-floating Allegro: no style fits it by
  // eq. (1), the tripod 221 holds its end (StyleSelection). Its centred poses from above put the
  // palm into the box (a 0.214 m deep OCP, the GRC 0.07 m deep): rejected, as variants are, when
  // the palm touches the object. A grasp within 200 samples holds the box across its 0.072 m.
  GRASPBOX_REQUIRE_SHARED(shared);
  WorkspaceRequest wr;
  wr.sceneFile = test::resources() + "/scenes/allegro_floating.scene.yaml";
  wr.objectFile = shared + "/models/objects/ycb/ycb/cracker_box.urdf";
  const Workspace ws = loadWorkspace(wr);
  const PlanResult r = test::planWithSamples(ws, 200);
  const StyleSelection& sel = r.search.selection;
  ASSERT_GE(sel.selected, 0);
  EXPECT_EQ(sel.verdicts[sel.selected].styleId, 221);
  EXPECT_TRUE(sel.verdicts[sel.selected].atEnd);
  const ObjectConvexPolygon& ocp = r.search.ocps.at(0);
  int smallest = 0;
  for (int a = 1; a < 3; ++a)
    if (ocp.e_o[a] < ocp.e_o[smallest])
      smallest = a;
  const Eigen::Vector3d thin = ws.object->pose.linear() * ocp.R_o.col(smallest);
  const Eigen::Vector3d tall = ws.object->pose.linear() * ocp.R_o.col(0);
  EXPECT_GT(std::abs(tall.z()), 0.99); // standing: its 0.214 m edge vertical
  int palmInside = 0;
  for (const PalmCandidate& c : r.search.palmCandidates)
  {
    const GraspStyle& style = *ws.hand->style(c.styleId);
    const Eigen::Vector3d dr =
      c.grcPose.linear().col(style.grc.approachAxis()) * style.grc.approachSign();
    if (c.variant == PalmCandidate::Variant::Centred && c.contains && dr.z() < -0.9)
    {
      ++palmInside;
      EXPECT_EQ(c.collisionPair, std::make_pair(std::string("palm"), std::string("object")));
    }
  }
  EXPECT_GT(palmInside, 0);
  ASSERT_TRUE(r.search.found()) << whyNoGrasp(r.search);
  const Grasp& g = r.search.grasps.front();
  EXPECT_TRUE(g.closure.forceClosure && g.closure.holds);
  int front = 0, back = 0;
  for (const Contact& c : g.contacts)
  {
    EXPECT_LT(bench::distanceToMesh(*ws.object, c.position), 2e-3) << ws.robot->link(c.link).name;
    // On the two large faces (normals along the box's thin axis), both sides held.
    const double along = c.normal.dot(thin);
    EXPECT_GT(std::abs(along), 0.9) << ws.robot->link(c.link).name;
    (along > 0 ? front : back) += 1;
  }
  EXPECT_GT(front, 0);
  EXPECT_GT(back, 0);
}
